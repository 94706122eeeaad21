#include "cli/sun_options.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "hillshadow/geodesy.hpp"
#include "hillshadow/time.hpp"

namespace hillshadow::cli {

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
    add_earth_model_options(app, sun);
    lat->needs(lon);
    lon->needs(lat);
}

void add_earth_model_options(CLI::App* app, SunOptions& sun) {
    app->add_flag("-v,--verbose", sun.verbose, "Report the sun, the light vector and the context read on stderr");
    app->add_flag("--flat-earth", sun.flat_earth,
                  "A flat Earth under one sun, the DEM centre's (the previous model; gdaldem's geometry)");
    app->add_option("--refraction-coefficient", sun.refraction_coefficient,
                    "Terrestrial refraction coefficient K of the sun's ray near the ground (0 = a straight ray)")
        ->capture_default_str()
        ->check(CLI::Range(-1.0, 0.99));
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

SunRequest sun_request(const SunOptions& sun) {
    SunRequest r;
    r.azimuth_deg = sun.azimuth;
    r.grid_azimuth_deg = sun.grid_azimuth;
    r.altitude_deg = sun.altitude;
    if (!sun.time.empty()) r.unix_seconds = parse_time(sun.time, sun.tz).unix_seconds;
    r.lat_deg = sun.lat;
    r.lon_deg = sun.lon;
    r.convergence_deg = sun.convergence;
    r.atmosphere = atmosphere_of(sun);
    r.warn_of_spread = sun.flat_earth;
    return r;
}

EarthShadows earth_cast_shadows(const ShadingCommandOptions& o, ShadingInput& in, const EarthSun& sun,
                                const ShadowOptions& options, int margin, Heights heights) {
    const EarthModel model = earth_model(o.sun);
    const double max_distance = o.tiles.max_distance.value_or(0.0);
    const Georef georef = in.target.mosaic.input().georef;
    const PixelWindow target = in.target.window;
    const double lowest = lowest_valid(in.target.dem.heights);
    const auto frames_for = [&](double highest) {
        return earth_frames(georef, target, sun, model, in.light, lowest, highest, max_distance);
    };
    EarthShadows r;
    r.grid = context_grid(
        in.target, [&](double, double highest) { return earth_frames_region(frames_for(highest)); }, o.tiles, margin,
        o.sun.verbose);
    r.frames = frames_for(highest_valid(r.grid.grid.heights));
    if (o.sun.verbose) report_frames(r.frames);
    ContextGrid& g = r.grid;
    if (heights == Heights::Spent)
        earth_shadow_mask(std::move(g.grid.heights), g.grid.width, g.grid.height, g.x0, g.y0, g.target, r.frames, options, r.mask);
    else
        earth_shadow_mask(g.grid.heights, g.grid.width, g.grid.height, g.x0, g.y0, g.target, r.frames, options, r.mask);
    return r;
}

void report_frames(const std::vector<EarthFrame>& frames) {
    double lo = 90, hi = -90, az_lo = 360, az_hi = 0;
    for (const EarthFrame& f : frames) {
        lo = std::min(lo, f.light.altitude_deg);
        hi = std::max(hi, f.light.altitude_deg);
        az_lo = std::min(az_lo, f.light.azimuth_deg);
        az_hi = std::max(az_hi, f.light.azimuth_deg);
    }
    std::fprintf(stderr,
                 "hillshadow: real Earth: %zu frames; local sun altitude %.6f .. %.6f deg, grid azimuth %.6f .. %.6f deg\n",
                 frames.size(), lo, hi, az_lo, az_hi);
}

EarthModel earth_model(const SunOptions& sun) { return {sun.flat_earth, sun.refraction_coefficient}; }

std::optional<EarthSun> earth_clock_sun(const Dem& dem, const SunOptions& sun, const InputOptions& input,
                                        const LightOptions& light) {
    if (sun.flat_earth || light.scale || input.force_pixel_size || !dem.georef.geotransform ||
        !crs_info(dem.georef).located)
        return std::nullopt;
    EarthSun e;
    e.atmosphere = atmosphere_of(sun);
    e.unix_seconds = 0.0;
    return e;
}

std::optional<EarthSun> earth_sun(const Dem& dem, const ResolvedSun& resolved, const SunOptions& sun,
                                  const InputOptions& input, const LightOptions& light) {
    std::optional<EarthSun> clock = earth_clock_sun(dem, sun, input, light);
    if (!clock) return std::nullopt;
    EarthSun e = *clock;
    e.unix_seconds = resolved.unix_seconds;
    if (e.unix_seconds) return e;
    const DemGeodesy centre = dem_geodesy(dem);
    e.place = sun.lat && sun.lon ? GeoPoint{*sun.lat, *sun.lon} : centre.center;
    e.true_azimuth_deg = resolved.true_azimuth_deg
                             ? *resolved.true_azimuth_deg
                             : resolved.grid_azimuth_deg + resolved.convergence_deg.value_or(centre.convergence_deg);
    e.altitude_deg = resolved.altitude_deg;
    return e;
}

Atmosphere atmosphere_of(const SunOptions& sun) { return {sun.pressure_mbar, sun.temperature_c, sun.delta_t_s}; }

ResolvedSun resolve_sun(const Dem& dem, const std::string& path, const SunOptions& sun,
                        const EngineOptions& engine, bool with_default) {
    std::vector<std::string> warnings;
    const ResolvedSun r = hillshadow::resolve_sun(dem, path, sun_request(sun), with_default, warnings);
    if (sun.verbose && r.spread)
        std::fprintf(stderr, "hillshadow: sun over the DEM's corners: azimuth varies by %.3f deg, elevation by %.3f deg\n",
                     r.spread->azimuth_deg, r.spread->elevation_deg);
    for (const std::string& w : warnings) warn(engine, w);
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
