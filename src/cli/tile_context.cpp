#include "cli/tile_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/extremes.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"

namespace hillshadow::cli {

namespace {

std::string describe(const PixelWindow& w) {
    return std::to_string(w.x0) + " " + std::to_string(w.y0) + " " + std::to_string(w.width) + " " +
           std::to_string(w.height);
}

PixelWindow requested_window(const Dem& input, const std::string& path, const TileOptions& t) {
    const PixelWindow whole{0, 0, input.width, input.height};
    if (t.srcwin.empty() && t.projwin.empty()) return whole;
    const PixelWindow w = !t.srcwin.empty() ? PixelWindow{t.srcwin[0], t.srcwin[1], t.srcwin[2], t.srcwin[3]}
                                            : window_from_projwin(input.georef, t.projwin[0], t.projwin[1],
                                                                  t.projwin[2], t.projwin[3]);
    const char* option = !t.srcwin.empty() ? "--srcwin" : "--projwin";
    if (w.empty()) throw UsageError(std::string(option) + " gives an empty window (" + describe(w) + ")");
    if (!whole.contains(w))
        throw Error(std::string(option) + " window " + describe(w) + " (XOFF YOFF XSIZE YSIZE) is not inside '" + path +
                    "' (" + std::to_string(input.width) + " x " + std::to_string(input.height) + " pixels)");
    return w;
}

}  // namespace

PixelWindow reach_window(const PixelWindow& target, const std::vector<LightParams>& lights, const TileOptions& t,
                         double lowest, double highest) {
    PixelWindow w = target;
    for (const LightParams& lp : lights) {
        const CanonicalLight light = canonical_light(lp);
        const int cap = t.max_distance ? steps_for_distance(lp, light, *t.max_distance) : std::numeric_limits<int>::max() / 4;
        w = window_union(w, shadow_context_window(target, light, shadow_reach_steps(light, lowest, highest, cap)));
    }
    return w;
}

double lowest_valid(const std::vector<float>& h) { return double(core::lowest_valid(h.data(), h.size())); }

double highest_valid(const std::vector<float>& h) { return double(core::highest_valid(h.data(), h.size())); }

void add_tile_options(CLI::App* app, TileOptions& t) {
    app->add_option("--context", t.context,
                    "Terrain around the input that casts shadows into it: GeoTIFF tiles (a glob of the tile "
                    "folder; the input may be among them) or a VRT of them, on the input's CRS and pixel grid")
        ->expected(1, -1);
    auto* srcwin = app->add_option("--srcwin", t.srcwin,
                                   "Compute only this window of the input, in pixels (as gdal_translate); the rest of "
                                   "the input is context")
                       ->expected(4)
                       ->type_name("XOFF YOFF XSIZE YSIZE");
    auto* projwin = app->add_option("--projwin", t.projwin,
                                    "Compute only this window of the input, in CRS units (as gdal_translate)")
                        ->expected(4)
                        ->type_name("ULX ULY LRX LRY");
    srcwin->excludes(projwin);
    app->add_option("--max-distance", t.max_distance,
                    "Ignore terrain farther than this toward the sun beyond the target (an approximation; "
                    "default: none)")
        ->check(positive_number());
    app->add_flag("--dry-run", t.dry_run,
                  "Print the window this job would read and its peak memory estimate (one JSON object on "
                  "stdout), and exit without computing or writing: the figures for a batch job's --mem");
}

Target open_target(const InputOptions& in, const TileOptions& tiles, std::optional<double> peak_bytes_per_pixel) {
    DemMosaic mosaic(in.path, in.band, tiles.context);
    check_on_earth(mosaic.input(), in.path);
    if (peak_bytes_per_pixel) mosaic.set_peak_bytes_per_pixel(*peak_bytes_per_pixel);
    const PixelWindow window = requested_window(mosaic.input(), in.path, tiles);
    Dem dem = mosaic.read(window);
    return {std::move(mosaic), window, std::move(dem)};
}

namespace {

std::string json_window(const PixelWindow& w) {
    return "[" + std::to_string(w.x0) + ", " + std::to_string(w.y0) + ", " + std::to_string(w.width) + ", " +
           std::to_string(w.height) + "]";
}

/// --dry-run's report: the most this job reads (the window of the terrain bound, before the
/// heights read refine it) and the memory it needs at most (its own check's, the program
/// itself and what it holds besides the grid), then the end.
/// The program and its libraries (PROJ, OpenMP, libtiff): 27 MiB resident at `info` on a small
/// DEM, measured; a job's own memory check leaves it out, a scheduler's limit does not.
constexpr double kProgramBytes = 32.0 * 1024 * 1024;

[[noreturn]] void finish_dry_run(const Target& t, const PixelWindow& read, double besides = 0) {
    const double bytes = kProgramBytes + double(read.pixel_count()) * t.mosaic.peak_bytes_per_pixel() + besides;
    std::printf("{\"target\": %s, \"read\": %s, \"read_mpx\": %.3f, \"rasters_read\": %zu, \"rasters\": %zu, "
                "\"peak_memory_bytes\": %.0f, \"peak_memory_mib\": %.1f}\n",
                json_window(t.window).c_str(), json_window(read).c_str(), double(read.pixel_count()) / 1e6,
                t.mosaic.sources_meeting(read), t.mosaic.sources().size(), bytes, bytes / (1024.0 * 1024.0));
    std::fflush(stdout);
    throw DryRunFinished{};
}

}  // namespace

ContextGrid context_grid(Target& t, const std::vector<LightParams>& lights, const TileOptions& tiles, int margin,
                         bool verbose) {
    const PixelWindow target = t.window;
    return context_grid(
        t, [&](double lowest, double highest) { return reach_window(target, lights, tiles, lowest, highest); }, tiles,
        margin, verbose);
}

ContextGrid context_grid(Target& t, const ReachWindow& reach, const TileOptions& tiles, int margin, bool verbose,
                         const HeldBesides& besides) {
    const PixelWindow extent = t.mosaic.extent();
    const bool whole_input = t.window == PixelWindow{0, 0, t.mosaic.input().width, t.mosaic.input().height};
    if (tiles.dry_run && tiles.context.empty() && whole_input)  // the input is the grid, its heights read
        finish_dry_run(t, t.window, besides ? besides(t.window, lowest_valid(t.dem.heights), highest_valid(t.dem.heights)) : 0.0);
    if (tiles.context.empty() && whole_input) {
        // Nothing around the input: the input is the grid.
        ContextGrid g{std::move(t.dem), {0, 0, t.window.width, t.window.height}};
        t.dem.heights.clear();
        t.dem.georef = g.grid.georef;
        return g;
    }
    const double lowest = lowest_valid(t.dem.heights);
    // The cheap bound first; the context's own maximum when it does not apply or fails.
    // In the heights' own unit (feet for a DEM whose vertical CRS says so).
    const double earth_bound = kHighestTerrainM * height_units_per_metre(t.mosaic.input().georef);
    double bound = t.mosaic.earth_bound_applies() ? earth_bound : t.mosaic.highest_height();
    PixelWindow read = window_intersection(window_union(reach(lowest, bound),
                                                        window_grown(t.window, margin)), extent);
    if (tiles.dry_run) finish_dry_run(t, read, besides ? besides(read, lowest, bound) : 0.0);
    Dem region = t.mosaic.read(read);
    double highest = highest_valid(region.heights);
    if (highest > bound) {
        bound = t.mosaic.highest_height();
        if (verbose)
            std::fprintf(stderr, "hillshadow: context: a height of %.2f exceeds the %.0f bound: bounding by the whole context's maximum %.2f\n",
                         highest, earth_bound, bound);
        read = window_intersection(window_union(reach(lowest, bound),
                                                window_grown(t.window, margin)), extent);
        region = t.mosaic.read(read);
        highest = highest_valid(region.heights);
    }
    // Terrain read but lower than the bound reaches less far: compute on what the real
    // maximum of the window read needs (the terrain beyond the window is under the bound,
    // which the window read already accounts for).
    const PixelWindow need = window_intersection(
        window_union(reach(lowest, highest), window_grown(t.window, margin)), read);
    if (verbose)
        std::fprintf(stderr,
                     "hillshadow: context: target %s, read %s (%.1f Mpx, from %zu of %zu rasters), computed on %s "
                     "(input pixels: XOFF YOFF XSIZE YSIZE); highest terrain bound %.1f, highest read %.1f, lowest "
                     "target %.1f\n",
                     describe(t.window).c_str(), describe(read).c_str(), double(read.pixel_count()) / 1e6,
                     t.mosaic.sources_meeting(read), t.mosaic.sources().size(), describe(need).c_str(), bound,
                     highest, lowest);
    ContextGrid g;
    std::vector<float> heights = std::move(region.heights);
    g.grid = std::move(region);  // size, nodata, sample type; the heights are set below
    if (need == read) {
        g.grid.heights = std::move(heights);
    } else {
        g.grid.heights = crop_grid(heights, read.width, {need.x0 - read.x0, need.y0 - read.y0, need.width, need.height});
        g.grid.width = need.width;
        g.grid.height = need.height;
        g.grid.georef = georef_of_window(t.mosaic.input().georef, need);
    }
    g.target = {t.window.x0 - need.x0, t.window.y0 - need.y0, t.window.width, t.window.height};
    g.x0 = need.x0;
    g.y0 = need.y0;
    return g;
}

}  // namespace hillshadow::cli
