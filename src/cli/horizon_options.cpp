// What `horizon` and `skyview` share (cli/horizon_options.hpp).
#include "cli/horizon_options.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/sun_resolution.hpp"
#include "hillshadow/tiles.hpp"

namespace hillshadow::cli {

namespace {

std::string degrees_text(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

/// The ray steps of a direction's reach: --max-distance, else every line of the grid.
int reach_steps(const LightParams& light, const CanonicalLight& canonical, const std::optional<double>& max_distance) {
    return max_distance ? steps_for_distance(light, canonical, *max_distance) + 1 : std::numeric_limits<int>::max() / 4;
}

}  // namespace

void add_terrain_command_options(CLI::App* app, TerrainCommandOptions& o) {
    add_input_options(app, o.input);
    add_format_options(app, o.output);
    add_light_options(app, o.light);
    add_threads_option(app, o.engine.threads);
    app->add_flag("-q,--quiet", o.engine.quiet, "No progress and no warnings on stderr");
    app->add_option("--backend", o.backend,
                    "Horizon engine: sweep (skips what cannot reach the horizon), brute (reference) or vulkan "
                    "(the sweep's walk on a GPU; --points stay on the CPU)")
        ->check(CLI::IsMember({"sweep", "brute", "vulkan"}))
        ->capture_default_str();
    app->add_option("--device", o.engine.device, "Vulkan device index (see hillshadow devices; default: the best)")
        ->check(CLI::NonNegativeNumber);
    add_tile_options(app, o.tiles);
    add_earth_model_options(app, o.sun);
    app->add_option("--convergence", o.sun.convergence,
                    "Meridian convergence at the DEM centre, degrees (default: from the CRS)");
}

std::vector<Direction> resolve_directions(const Dem& dem, const TerrainCommandOptions& o,
                                          const std::vector<double>& true_azimuths,
                                          const std::vector<double>& grid_azimuths, int count) {
    std::vector<std::string> warnings;
    const auto resolved = [&](std::optional<double> az, std::optional<double> grid) {
        SunRequest r;
        r.azimuth_deg = az;
        r.grid_azimuth_deg = grid;
        r.altitude_deg = 45.0;
        r.convergence_deg = o.sun.convergence;
        r.warn_of_spread = false;
        return hillshadow::resolve_sun(dem, o.input.path, r, false, warnings);
    };
    std::vector<Direction> out;
    const auto add_true = [&](double a, const char* north) {
        const ResolvedSun r = resolved(a, std::nullopt);
        out.push_back({a, r.grid_azimuth_deg, "horizon azimuth " + degrees_text(a) + " deg (" + north + ")"});
    };
    const bool located = dem.georef.geotransform && crs_info(dem.georef).located;
    const char* north = located || o.sun.convergence ? "true north" : "grid north: no CRS";
    for (double a : true_azimuths) add_true(a, north);
    for (double g : grid_azimuths) {
        const ResolvedSun r = resolved(std::nullopt, g);
        out.push_back({g + r.convergence_deg.value_or(0.0), g, "horizon grid azimuth " + degrees_text(g) + " deg"});
    }
    for (int i = 0; i < count; ++i) add_true(360.0 * i / count, north);
    // resolve_sun's warning speaks of --azimuth; one line for all the directions instead.
    if (!warnings.empty())
        warn(o.engine, located ? warnings.front()
                               : "'" + o.input.path + "' has no usable CRS: directions are measured from grid north");
    return out;
}

HorizonRun::HorizonRun(const TerrainCommandOptions& o, int margin, double peak_bytes_per_pixel)
    : o_(o), margin_(margin), target_(open_target(o.input, o.tiles, peak_bytes_per_pixel)) {
    earth_ = earth_clock_sun(target_.dem, o.sun, o.input, o.light).has_value();
    ground_ = resolve_light(target_.dem, o.input, o.light, o.engine, 0.0, 45.0);
}

LightParams HorizonRun::light_for(double grid_azimuth_deg) const {
    LightParams l = ground_;
    l.azimuth_deg = grid_azimuth_deg;
    return l;
}

std::vector<Direction> sky_directions(int n, double convergence_deg) {
    std::vector<Direction> out;
    for (int i = 0; i < n; ++i) {
        const double a = 360.0 * i / n;
        out.push_back({a, a - convergence_deg, "horizon azimuth " + degrees_text(a) + " deg (true north)"});
    }
    return out;
}

PixelWindow horizons_reach(const PixelWindow& window, const std::vector<Direction>& directions, const Georef* earth,
                           const EarthModel& model, const LightParams& ground, std::optional<double> max_distance) {
    PixelWindow w = window;
    for (const Direction& d : directions) {
        if (earth) {
            w = window_union(w, earth_frames_region(earth_horizon_frames(*earth, window, d.true_azimuth_deg, model, ground,
                                                                         max_distance.value_or(0.0))));
            continue;
        }
        LightParams l = ground;
        l.azimuth_deg = d.grid_azimuth_deg;
        const CanonicalLight c = canonical_light(l);
        w = window_union(w, shadow_context_window(window, c, reach_steps(l, c, max_distance)));
    }
    return w;
}

void HorizonRun::read_for(const std::vector<Direction>& directions) {
    if (!directions.empty()) convergence_ = directions.front().true_azimuth_deg - directions.front().grid_azimuth_deg;
    const Georef georef = target_.mosaic.input().georef;
    const ReachWindow reach = [&](double, double) {
        return horizons_reach(target_.window, directions, earth_ ? &georef : nullptr, earth_model(o_.sun), ground_,
                              o_.tiles.max_distance);
    };
    grid_ = context_grid(target_, reach, o_.tiles, margin_, o_.sun.verbose);
}

HorizonOptions HorizonRun::options(std::size_t directions) const {
    HorizonOptions h;
    h.engine = o_.backend == "brute" ? HorizonEngine::Brute
               : o_.backend == "vulkan" ? HorizonEngine::Vulkan
                                        : HorizonEngine::Sweep;
    h.device = o_.engine.device;
    h.threads = o_.engine.threads;
    if (directions > 1 || h.engine == HorizonEngine::Vulkan) h.workspace = make_horizon_workspace();
    return h;
}

std::vector<float> HorizonRun::horizons(const Direction& d, const HorizonOptions& options) const {
    const Dem& g = grid_.grid;
    std::vector<float> out;
    if (!earth_) {
        horizon_angles(g.heights, g.width, g.height, light_for(d.grid_azimuth_deg), grid_.target, options, out);
        return out;
    }
    const PixelWindow window = target_.window;
    const std::vector<EarthFrame> frames =
        earth_horizon_frames(target_.mosaic.input().georef, window, d.true_azimuth_deg, earth_model(o_.sun), ground_,
                             o_.tiles.max_distance.value_or(0.0));
    if (o_.sun.verbose) report_frames(frames);
    earth_horizon_angles(g.heights, g.width, g.height, grid_.x0, grid_.y0, grid_.target, frames, options, out);
    return out;
}

std::vector<float> HorizonRun::point_horizons(const Direction& d, const std::vector<GroundPoint>& points,
                                              const HorizonOptions& options) const {
    const Dem& dem = target_.dem;
    if (!earth_) return horizon_at_points(dem.heights, dem.width, dem.height, points, light_for(d.grid_azimuth_deg), options);
    const std::vector<EarthFrame> frames = earth_horizon_frames(dem.georef, {0, 0, dem.width, dem.height},
                                                                d.true_azimuth_deg, earth_model(o_.sun), ground_);
    return earth_horizon_at_points(dem.heights, dem.width, dem.height, 0, 0, points, frames, options);
}

SkyView HorizonRun::sky_view(int directions, SkySums sums, const HorizonOptions& options) const {
    SkyViewRequest r;
    r.directions = directions;
    r.sums = sums;
    r.ground = ground_;
    const Georef georef = target_.mosaic.input().georef;
    if (earth_) r.georef = &georef;
    r.model = earth_model(o_.sun);
    r.max_distance_m = o_.tiles.max_distance.value_or(0.0);
    r.convergence_deg = convergence_;
    const Dem& g = grid_.grid;
    return hillshadow::sky_view(g.heights, g.width, g.height, grid_.x0, grid_.y0, grid_.target, r, options);
}

}  // namespace hillshadow::cli
