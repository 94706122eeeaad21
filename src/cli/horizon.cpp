// `hillshadow horizon INPUT OUTPUT (--azimuth A... | --grid-azimuth A... | --directions N)`: the
// horizon elevation angle per pixel, one Float32 band per direction, exact and consistent with
// `mask` (horizon > altitude exactly where the mask says shadow); or, with --points, the horizon
// profile of each point as a table (id,azimuth,elevation), or PVsyst's horizon file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/horizon_options.hpp"
#include "cli/point_placement.hpp"
#include "cli/progress.hpp"
#include "cli/table_output.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/points_io.hpp"

namespace hillshadow::cli {

namespace {

struct HorizonCommandOptions {
    TerrainCommandOptions terrain;
    std::vector<double> azimuths, grid_azimuths;
    int directions = 0;
    double above_ground = 0.0;
    std::string points_path, table_path, format = "csv";
};

std::string number_text(double v) {
    if (!std::isfinite(v)) return "";
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.9g", v);  // a float32 value round-trips
    return buf;
}

int run_raster(const HorizonCommandOptions& o) {
    const TerrainCommandOptions& t = o.terrain;
    if (t.output.path.empty()) throw UsageError("OUTPUT is required (or --points for profiles)");
    check_output(t.output);
    // Per pixel read: the heights, their canonical copy and pyramid (about 16 bytes), and
    // every band of the output.
    const std::size_t bands = o.azimuths.size() + o.grid_azimuths.size() + std::size_t(o.directions);
    HorizonRun run(t, 0, 24.0 + 4.0 * double(bands));
    const std::vector<Direction> dirs = resolve_directions(run.dem(), t, o.azimuths, o.grid_azimuths, o.directions);
    if (dirs.empty()) throw UsageError("give --azimuth, --grid-azimuth or --directions");
    run.read_for(dirs);
    Progress progress(t.engine.quiet);
    HorizonOptions options = run.options(dirs.size());
    options.above_ground = o.above_ground;
    OutputRaster raster = OutputRaster::float_bands(run.window().width, run.window().height);
    const auto report = progress.callback();
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        if (report) options.progress = [&](double x) { report((double(i) + x) / double(dirs.size())); };
        raster.bands_f32.push_back(run.horizons(dirs[i], options));
        raster.band_descriptions.push_back(dirs[i].description);
    }
    progress.finish();
    write_raster(t.output.path, raster, run.target_georef(), write_options(t.output));
    return 0;
}

/// PVsyst's horizon file for one point: azimuth from south (east negative, west positive) and
/// height in degrees, the terrain below the horizontal written as 0 (PVsyst's horizon is a
/// height above it).
std::string pvsyst_profile(const PointRecord& point, const PlacedPoint& placed, const std::vector<Direction>& dirs,
                           const std::vector<std::vector<float>>& angles) {
    std::vector<std::pair<double, double>> rows;
    for (std::size_t d = 0; d < dirs.size(); ++d) {
        const double from_south = std::remainder(dirs[d].true_azimuth_deg - 180.0, 360.0);
        rows.push_back({from_south, std::max(0.0, double(angles[d][0]))});
    }
    std::sort(rows.begin(), rows.end());
    char head[256];
    std::snprintf(head, sizeof head,
                  "# hillshadow horizon profile of point %s at latitude %.6f, longitude %.6f\n"
                  "# Azimuth: degrees from south, east negative, west positive; Height: degrees above the horizontal\n",
                  point.id.c_str(), placed.lat, placed.lon);
    std::string text = head;
    text += "Azimuth,Height\n";
    for (const auto& [az, h] : rows) text += number_text(az) + "," + number_text(h) + "\n";
    return text;
}

int run_points(const HorizonCommandOptions& o) {
    const TerrainCommandOptions& t = o.terrain;
    if (!t.output.path.empty()) throw UsageError("--points writes a table (-o FILE or standard output), not OUTPUT");
    if (!t.tiles.context.empty() || !t.tiles.srcwin.empty() || !t.tiles.projwin.empty())
        throw UsageError("--points reads the whole input: --context, --srcwin and --projwin are for rasters");
    if (!o.table_path.empty() && o.table_path != "-") check_output_writable(o.table_path);
    const PointFile file = read_points(o.points_path);
    HorizonRun run(t, 0, 24.0);
    const Dem& dem = run.dem();
    const int count = o.azimuths.empty() && o.grid_azimuths.empty() && o.directions == 0 ? 48 : o.directions;
    const std::vector<Direction> dirs = resolve_directions(dem, t, o.azimuths, o.grid_azimuths, count);
    const std::vector<PlacedPoint> placed = place_points(dem, file, o.above_ground);
    if (o.format == "pvsyst" && placed.size() != 1)
        throw UsageError("--format pvsyst writes one point's profile: " + o.points_path + " has " +
                         std::to_string(placed.size()) + " points");
    std::vector<GroundPoint> ground;
    for (const PlacedPoint& p : placed) ground.push_back(p.ground);
    HorizonOptions options = run.options(dirs.size());
    std::vector<std::vector<float>> angles;
    for (const Direction& d : dirs) angles.push_back(run.point_horizons(d, ground, options));
    if (o.format == "pvsyst") {
        write_table(pvsyst_profile(file.points[0], placed[0], dirs, angles), o.table_path);
        return 0;
    }
    std::string text = o.format == "csv" ? "id,azimuth,elevation\n" : "";
    for (std::size_t i = 0; i < placed.size(); ++i)
        for (std::size_t d = 0; d < dirs.size(); ++d) {
            const std::string az = number_text(dirs[d].true_azimuth_deg), e = number_text(angles[d][i]);
            if (o.format == "csv")
                text += csv_quoted(file.points[i].id) + "," + az + "," + e + "\n";
            else
                text += "{\"id\": " + json_quoted(file.points[i].id) + ", \"azimuth\": " + az +
                        ", \"elevation\": " + (e.empty() ? "null" : e) + "}\n";
        }
    write_table(text, o.table_path);
    return 0;
}

}  // namespace

Command setup_horizon(CLI::App& parent) {
    auto o = std::make_shared<HorizonCommandOptions>();
    CLI::App* app = parent.add_subcommand(
        "horizon", "Horizon elevation angle per pixel and direction (exact: above the altitude where mask says shadow), "
                   "or horizon profiles at points");
    add_terrain_command_options(app, o->terrain);
    app->add_option("OUTPUT", o->terrain.output.path, "Output raster, one Float32 band per direction (written atomically)");
    auto* az = app->add_option("--azimuth", o->azimuths,
                               "A direction, degrees clockwise from true north (grid north for DEMs without CRS); repeatable")
                   ->allow_extra_args(false);
    auto* grid = app->add_option("--grid-azimuth", o->grid_azimuths,
                                 "A direction, degrees clockwise from grid north; repeatable")
                     ->allow_extra_args(false);
    auto* n = app->add_option("--directions", o->directions,
                              "N directions equally spaced clockwise from true north, the first at 0 (--points: 48)")
                  ->check(CLI::Range(1, 3600));
    az->excludes(grid)->excludes(n);
    grid->excludes(n);
    add_above_ground_option(app, o->above_ground);
    auto* points = app->add_option("--points", o->points_path,
                                   "Horizon profiles at the points of a CSV or GeoJSON (as `points` reads them)");
    app->add_option("-o,--output", o->table_path, "--points: write the table to FILE (atomically) instead of standard output")
        ->needs(points);
    app->add_option("--format", o->format, "--points: csv, jsonl (JSON lines) or pvsyst (one point's PVsyst horizon file)")
        ->check(CLI::IsMember({"csv", "jsonl", "pvsyst"}))
        ->capture_default_str()
        ->needs(points);
    return {app, [o] { return o->points_path.empty() ? run_raster(*o) : run_points(*o); }};
}

}  // namespace hillshadow::cli
