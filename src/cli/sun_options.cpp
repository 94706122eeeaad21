#include "cli/sun_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/time.hpp"

namespace hillshadow::cli {

namespace {

constexpr double kCornerWarningDeg = 0.5;

std::optional<DemGeodesy> try_geodesy(const Dem& dem) {
    if (!dem.georef.geotransform || !crs_info(dem.georef).declared) return std::nullopt;
    try {
        return dem_geodesy(dem);
    } catch (const Error&) {
        return std::nullopt;
    }
}

std::string fixed(double v, int digits = 4) {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(digits);
    os << v;
    return os.str();
}

double angle_difference(double a, double b) {
    double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
    return std::abs(d);
}

/// Warns when the sun's direction varies over the DEM by more than kCornerWarningDeg.
void check_sun_variation(const Dem& dem, double unix_seconds, const SunOptions& sun, const EngineOptions& engine) {
    const SunSpread d = sun_spread(dem, unix_seconds, sun);
    if (sun.verbose)
        std::fprintf(stderr, "hillshadow: sun over the DEM's corners: azimuth varies by %.3f deg, elevation by %.3f deg\n",
                     d.azimuth_deg, d.elevation_deg);
    const double worst = std::max(d.azimuth_deg, d.elevation_deg);
    if (worst > kCornerWarningDeg)
        warn(engine, "the sun's direction varies across this DEM by up to " + fixed(worst, 2) + " deg (azimuth " +
                         fixed(d.azimuth_deg, 2) + ", elevation " + fixed(d.elevation_deg, 2) +
                         "); one sun vector is used for the whole DEM");
}

ResolvedSun sun_from_time(const Dem& dem, const std::string& path, const SunOptions& sun,
                          const EngineOptions& engine) {
    const Instant when = parse_time(sun.time, sun.tz);
    const std::optional<DemGeodesy> geo = try_geodesy(dem);
    if (!sun.lat && !geo) {
        // A CRS that PROJ cannot locate is an input error, reported as the geodesy words it.
        if (dem.georef.geotransform && crs_info(dem.georef).declared) {
            try {
                dem_geodesy(dem);
            } catch (const Error& e) {
                throw Error(path + ": " + e.what());
            }
        }
        throw UsageError("cannot locate the centre of '" + path +
                         "' on the Earth (no usable CRS): give --lat/--lon (and --convergence)");
    }
    const double lat = sun.lat ? *sun.lat : geo->center.lat_deg;
    const double lon = sun.lon ? *sun.lon : geo->center.lon_deg;
    const SolarPosition p = solar_position_at(when.unix_seconds, lat, lon, center_height(dem), sun);
    ResolvedSun r;
    r.unix_seconds = when.unix_seconds;
    r.true_azimuth_deg = p.azimuth_deg;
    r.altitude_deg = p.elevation_deg;
    r.convergence_deg = sun.convergence ? sun.convergence : geo ? std::optional<double>(geo->convergence_deg) : std::nullopt;
    if (!r.convergence_deg) warn(engine, "no CRS: assuming grid north is true north (give --convergence)");
    r.grid_azimuth_deg = grid_azimuth_from_true(p.azimuth_deg, r.convergence_deg.value_or(0.0));
    if (geo) check_sun_variation(dem, when.unix_seconds, sun, engine);
    return r;
}

ResolvedSun sun_from_true_azimuth(const Dem& dem, const std::string& path, const SunOptions& sun,
                                  const EngineOptions& engine) {
    ResolvedSun r;
    r.altitude_deg = *sun.altitude;
    std::optional<double> convergence = sun.convergence;
    if (!convergence)
        if (const auto geo = try_geodesy(dem)) convergence = geo->convergence_deg;
    if (!convergence) {
        warn(engine, "'" + path + "' has no usable CRS: --azimuth is taken as a grid azimuth");
        r.grid_azimuth_deg = *sun.azimuth;
        return r;
    }
    r.true_azimuth_deg = *sun.azimuth;
    r.convergence_deg = convergence;
    r.grid_azimuth_deg = grid_azimuth_from_true(*sun.azimuth, *convergence);
    return r;
}

}  // namespace

void add_place_options(CLI::App* app, SunOptions& sun) {
    auto* lat = app->add_option("--lat", sun.lat, "Latitude of the observer (default: the centre of the DEM or window)")
                    ->check(CLI::Range(-90.0, 90.0));
    auto* lon = app->add_option("--lon", sun.lon, "Longitude of the observer (default: the centre of the DEM or window)")
                    ->check(CLI::Range(-180.0, 180.0));
    app->add_option("--convergence", sun.convergence,
                    "Meridian convergence at the DEM centre, degrees (default: from the CRS)");
    app->add_option("--pressure", sun.pressure_mbar, "Air pressure for refraction, mbar")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 5000.0));
    app->add_option("--temperature", sun.temperature_c, "Air temperature for refraction, Celsius")
        ->capture_default_str()
        ->check(CLI::Range(-273.0, 6000.0));
    app->add_option("--delta-t", sun.delta_t_s, "TT - UT in seconds (default: the Espenak-Meeus model for the year)");
    app->add_flag("-v,--verbose", sun.verbose, "Report the sun, the light vector and the context read on stderr");
    lat->needs(lon);
    lon->needs(lat);
}

void add_sun_options(CLI::App* app, SunOptions& sun) {
    // One meaning per spelling: --azimuth is the only true azimuth, gdaldem's -az is --grid-azimuth
    // (src/cli/legacy_spellings.cpp); there is no --az or --alt.
    auto* az = app->add_option("--azimuth", sun.azimuth,
                               "Sun azimuth, degrees clockwise from true north (grid north for DEMs without CRS)");
    auto* grid = app->add_option("--grid-azimuth", sun.grid_azimuth,
                                 "Sun azimuth, degrees clockwise from grid north (gdaldem's -az)");
    auto* alt = app->add_option("--altitude", sun.altitude, "Sun altitude above the horizon, degrees (gdaldem's -alt)")
                    ->check(CLI::Range(-90.0, 90.0));
    auto* time = app->add_option("--time", sun.time,
                                 "Instant, ISO 8601: 2026-06-21T08:30[:ss][Z|+hh:mm], or local with --tz");
    auto* tz = app->add_option("--tz", sun.tz, "IANA time zone of a local --time, e.g. Europe/Vilnius");
    add_place_options(app, sun);
    az->excludes(grid);
    time->excludes(az)->excludes(grid)->excludes(alt);
    tz->needs(time);
}

SunSpread sun_spread(const Dem& dem, double unix_seconds, const SunOptions& sun) {
    const auto at = [&](double col, double row) {
        const GeoPoint p = pixel_to_geographic(dem, col, row);
        return solar_position_at(unix_seconds, p.lat_deg, p.lon_deg, center_height(dem), sun);
    };
    const SolarPosition centre = at(dem.width / 2.0, dem.height / 2.0);
    SunSpread d;
    for (double col : {0.0, double(dem.width)})
        for (double row : {0.0, double(dem.height)}) {
            const SolarPosition c = at(col, row);
            d.azimuth_deg = std::max(d.azimuth_deg, angle_difference(c.azimuth_deg, centre.azimuth_deg));
            d.elevation_deg = std::max(d.elevation_deg, std::abs(c.elevation_deg - centre.elevation_deg));
        }
    return d;
}

void add_above_ground_option(CLI::App* app, double& metres) {
    app->add_option("--above-ground", metres,
                    "Test each pixel this many metres (vertical units) above the terrain: a panel, an observer's eyes")
        ->check(CLI::Range(0.0, 100000.0))
        ->capture_default_str();
}

void add_shading_command_options(CLI::App* app, ShadingCommandOptions& o) {
    add_input_options(app, o.input);
    add_output_options(app, o.output);
    add_sun_options(app, o.sun);
    add_light_options(app, o.light);
    add_engine_options(app, o.engine);
    add_tile_options(app, o.tiles);
}

ShadingInput prepare_shading(const ShadingCommandOptions& o, bool default_light,
                             std::optional<double> peak_bytes_per_pixel) {
    check_output(o.output);
    ShadingInput in{open_target(o.input, o.tiles, peak_bytes_per_pixel), {}, {}};
    const Dem& dem = in.target.dem;
    in.sun = resolve_sun(dem, o.input.path, o.sun, o.engine, default_light);
    in.light = resolve_light(dem, o.input, o.light, o.engine, in.sun.grid_azimuth_deg, in.sun.altitude_deg);
    return in;
}

double center_height(const Dem& dem) {
    double h = dem.heights[std::size_t(dem.height / 2) * dem.width + dem.width / 2];
    if (std::isnan(h)) {
        // A void at the centre: the mean valid height, not sea level (which would change the
        // ESRA beam of every pixel by percents on a mountain DEM).
        double sum = 0.0;
        std::size_t valid = 0;
        for (float c : dem.heights)
            if (!std::isnan(c)) {
                sum += c;
                ++valid;
            }
        h = valid ? sum / double(valid) : 0.0;
    }
    return h / height_units_per_metre(dem.georef);  // metres
}

SolarPosition solar_position_at(double unix_seconds, double lat, double lon, double elevation_m,
                                const SunOptions& sun) {
    SolarInput in;
    in.unix_seconds = unix_seconds;
    in.latitude_deg = lat;
    in.longitude_deg = lon;
    in.elevation_m = elevation_m;
    in.pressure_mbar = sun.pressure_mbar;
    in.temperature_c = sun.temperature_c;
    in.delta_t_s = sun.delta_t_s;
    return solar_position(in);
}

ResolvedSun resolve_sun(const Dem& dem, const std::string& path, const SunOptions& sun,
                        const EngineOptions& engine, bool with_default) {
    ResolvedSun r;
    if (!sun.time.empty()) {
        r = sun_from_time(dem, path, sun, engine);
    } else if (sun.azimuth || sun.grid_azimuth) {
        // gdaldem's default altitude (45) where a default light exists, else it is required.
        if (!sun.altitude && !with_default) throw UsageError("--altitude is required with --azimuth or --grid-azimuth");
        SunOptions given = sun;
        given.altitude = sun.altitude.value_or(r.altitude_deg);
        if (sun.azimuth) {
            r = sun_from_true_azimuth(dem, path, given, engine);
        } else {
            r.grid_azimuth_deg = *sun.grid_azimuth;
            r.altitude_deg = *given.altitude;
        }
    } else if (sun.altitude && with_default) {
        r.altitude_deg = *sun.altitude;
    } else if (!with_default) {
        throw UsageError("give the sun as --azimuth (or --grid-azimuth) and --altitude, or as --time");
    }
    if (r.altitude_deg <= 0.0)
        warn(engine, "the sun is at or below the horizon (altitude " + fixed(r.altitude_deg, 2) +
                         " deg): every pixel is in shadow");
    if (sun.verbose) {
        std::fprintf(stderr, "hillshadow: sun altitude %.6f deg, grid azimuth %.6f deg", r.altitude_deg, r.grid_azimuth_deg);
        if (r.true_azimuth_deg)
            std::fprintf(stderr, " (true azimuth %.6f deg, convergence %.6f deg)", *r.true_azimuth_deg,
                         r.convergence_deg.value_or(0.0));
        std::fprintf(stderr, "\n");
    }
    return r;
}

}  // namespace hillshadow::cli
