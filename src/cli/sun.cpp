// `hillshadow sun (--lat DEG --lon DEG | --dem FILE) --time ... [--tz ...] [--json]`: the solar
// position (NREL SPA) and the day's sunrise, transit and sunset; with --dem also the grid
// azimuth, the meridian convergence and the canonical light vector.
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/json.hpp"
#include "cli/sun_options.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/sun.hpp"
#include "hillshadow/time.hpp"

namespace hillshadow::cli {

namespace {

struct SunCommandOptions {
    std::string dem;
    std::string time, tz;
    std::optional<double> lat, lon, elevation_m, delta_t_s;
    double pressure_mbar = 1013.25, temperature_c = 15.0;
    bool json = false;
};

struct Report {
    Instant when;
    SolarPosition position;
    SunEvents events;
    std::optional<double> grid_azimuth, convergence;
    std::optional<CanonicalLight> light;
};

std::optional<std::string> iso(const std::optional<double>& t, const Instant& when) {
    if (!t) return std::nullopt;
    const int offset = when.zone.empty() ? when.utc_offset_minutes : utc_offset_minutes_at(*t, when.zone);
    return format_iso(*t, offset);
}

void add_dem_light(Report& r, const Dem& dem) {
    const DemGeodesy geo = dem_geodesy(dem);
    r.convergence = geo.convergence_deg;
    r.grid_azimuth = grid_azimuth_from_true(r.position.azimuth_deg, geo.convergence_deg);
    LightParams lp;
    lp.azimuth_deg = *r.grid_azimuth;
    lp.altitude_deg = r.position.elevation_deg;
    lp.pixel_size_x = geo.pixel.x;
    lp.pixel_size_y = geo.pixel.y;
    lp.scale = height_units_per_pixel_unit(dem);  // heights in feet: s in feet per step, as mask's
    r.light = canonical_light(lp);
}

Report compute(const SunCommandOptions& o) {
    Report r;
    r.when = parse_time(o.time, o.tz);
    SolarInput place;
    place.unix_seconds = r.when.unix_seconds;
    place.pressure_mbar = o.pressure_mbar;
    place.temperature_c = o.temperature_c;
    place.delta_t_s = o.delta_t_s;
    std::optional<Dem> dem;
    if (!o.dem.empty()) {
        dem = read_dem(o.dem);
        check_on_earth(*dem, o.dem);
        const GeoPoint c = dem_geodesy(*dem).center;
        place.latitude_deg = c.lat_deg;
        place.longitude_deg = c.lon_deg;
        place.elevation_m = centre_height_m(*dem);
    }
    if (o.lat) place.latitude_deg = *o.lat;
    if (o.lon) place.longitude_deg = *o.lon;
    if (o.elevation_m) place.elevation_m = *o.elevation_m;
    r.position = solar_position(place);
    const CivilDate day = local_date(r.when.unix_seconds, r.when.utc_offset_minutes);
    r.events = sun_events(day.year, day.month, day.day, r.when.utc_offset_minutes / 60.0, place);
    if (dem) add_dem_light(r, *dem);
    return r;
}

const char* event_kind(const SunEvents& e) {
    switch (e.kind) {
        case SunEvents::Kind::PolarDay: return "polar day (the sun does not set)";
        case SunEvents::Kind::PolarNight: return "polar night (the sun does not rise)";
        default: return nullptr;
    }
}

void print_text(const Report& r) {
    const auto& p = r.position;
    std::printf("time        %s\n", format_iso(r.when.unix_seconds, r.when.utc_offset_minutes).c_str());
    std::printf("azimuth     %.6f deg (clockwise from true north)\n", p.azimuth_deg);
    std::printf("elevation   %.6f deg (refraction included)\n", p.elevation_deg);
    std::printf("zenith      %.6f deg\n", p.zenith_deg);
    const auto show = [&](const char* name, const std::optional<double>& t) {
        const auto s = iso(t, r.when);
        std::printf("%-11s %s\n", name, s ? s->c_str() : "-");
    };
    show("sunrise", r.events.sunrise_unix);
    show("transit", r.events.transit_unix);
    show("sunset", r.events.sunset_unix);
    if (const char* k = event_kind(r.events)) std::printf("day         %s\n", k);
    if (r.light) {
        std::printf("convergence %.9f deg\n", *r.convergence);
        std::printf("grid_azimuth %.6f deg\n", *r.grid_azimuth);
        std::printf("light       Lu %.9f, s %.9f per step, octant%s%s%s\n", r.light->Lu, r.light->s,
                    r.light->octant.transpose ? " transpose" : "", r.light->octant.flip_u ? " flip-u" : "",
                    r.light->octant.flip_v ? " flip-v" : "");
    }
}

void print_json(const Report& r) {
    JsonObject j;
    j.string("time", format_iso(r.when.unix_seconds, r.when.utc_offset_minutes))
        .number("azimuth", r.position.azimuth_deg)
        .number("elevation", r.position.elevation_deg)
        .number("zenith", r.position.zenith_deg)
        .string("sunrise", iso(r.events.sunrise_unix, r.when))
        .string("transit", iso(r.events.transit_unix, r.when))
        .string("sunset", iso(r.events.sunset_unix, r.when));
    if (r.light)
        j.number("grid_azimuth", *r.grid_azimuth).number("convergence", *r.convergence)
            .number("Lu", r.light->Lu, 15).number("s", r.light->s, 15);
    std::printf("%s\n", j.str().c_str());
}

int run_sun(const SunCommandOptions& o) {
    if (o.dem.empty() && !(o.lat && o.lon)) throw UsageError("give --lat and --lon, or --dem FILE");
    const Report r = compute(o);
    if (o.json) print_json(r);
    else print_text(r);
    return 0;
}

}  // namespace

Command setup_sun(CLI::App& parent) {
    auto o = std::make_shared<SunCommandOptions>();
    CLI::App* app = parent.add_subcommand("sun", "Solar position (NREL SPA), sunrise, transit and sunset");
    auto* dem = app->add_option("--dem", o->dem, "DEM whose centre is the place; also prints its light vector");
    auto* lat = app->add_option("--lat", o->lat, "Latitude, degrees north")->check(CLI::Range(-90.0, 90.0));
    auto* lon = app->add_option("--lon", o->lon, "Longitude, degrees east")->check(CLI::Range(-180.0, 180.0));
    lat->needs(lon);
    lon->needs(lat);
    (void)dem;
    app->add_option("--time", o->time, "Instant, ISO 8601: 2026-06-21T08:30[:ss][Z|+hh:mm], or local with --tz")
        ->required();
    app->add_option("--tz", o->tz, "IANA time zone of a local --time, e.g. Europe/Vilnius");
    app->add_option("--elevation-m", o->elevation_m, "Observer height above sea level, metres (default: 0, or the DEM centre's)");
    app->add_option("--pressure", o->pressure_mbar, "Air pressure for refraction, mbar")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 5000.0));
    app->add_option("--temperature", o->temperature_c, "Air temperature for refraction, Celsius")
        ->capture_default_str()
        ->check(CLI::Range(-273.0, 6000.0));
    app->add_option("--delta-t", o->delta_t_s, "TT - UT in seconds (default: the Espenak-Meeus model for the year)");
    app->add_flag("--json", o->json, "One JSON object on stdout");
    return {app, [o] { return run_sun(*o); }};
}

}  // namespace hillshadow::cli
