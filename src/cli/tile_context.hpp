// The options every shading command shares for seamless tiles (--context, --srcwin,
// --projwin, --max-distance) and what they resolve to: the target (the input, or a window of
// it) and the grid around it that the lights can reach. See include/hillshadow/tiles.hpp.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/common_options.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/tiles.hpp"

namespace hillshadow::cli {

struct TileOptions {
    std::vector<std::string> context;
    std::vector<int> srcwin;      ///< XOFF YOFF XSIZE YSIZE, or empty
    std::vector<double> projwin;  ///< ULX ULY LRX LRY, or empty
    std::optional<double> max_distance;
    bool dry_run = false;  ///< --dry-run: report the window and memory, compute nothing
};

/// Thrown once --dry-run has printed its report: the command ends there, successfully, with
/// nothing computed or written.
struct DryRunFinished {};
void add_tile_options(CLI::App* app, TileOptions& tiles);

/// The input's mosaic and the target cut from it.
struct Target {
    DemMosaic mosaic;
    PixelWindow window;  ///< in the input's grid
    Dem dem;             ///< the target's heights; its georef is the target's (written to outputs)
};
/// peak_bytes_per_pixel: what the run holds per pixel read, for the memory check of every
/// read (DemMosaic::set_peak_bytes_per_pixel; default a mask's).
/// @exception Error  unreadable or mismatched rasters, a window not inside the input, a window
///                   too large for the memory available.
Target open_target(const InputOptions& in, const TileOptions& tiles,
                   std::optional<double> peak_bytes_per_pixel = std::nullopt);

/// What the engine works on: the heights of a window around the target, and where the target
/// lies in it.
struct ContextGrid {
    Dem grid;
    PixelWindow target;  ///< relative to grid
    int x0 = 0, y0 = 0;  ///< the grid's pixel (0, 0) in the input grid
};

/// The window (input grid) that a target needs read for terrain between a lowest target
/// height and a highest terrain height: the union of the lights' reaches, or the real Earth's
/// frames' regions.
using ReachWindow = std::function<PixelWindow(double lowest, double highest)>;

/// The union of the windows (input grid) every light needs from `target`, for terrain between
/// lowest and highest (--max-distance caps each).
PixelWindow reach_window(const PixelWindow& target, const std::vector<LightParams>& lights, const TileOptions& t,
                         double lowest, double highest);

/// The grid for these lights (every above-horizon light of a series, the four of a
/// multidirectional relief), `margin` pixels of neighbours around the target as well (the
/// 3x3 shading window). Without context and window it is the input itself, moved out of
/// target.dem (target.dem.heights is then empty). -v reports the windows.
ContextGrid context_grid(Target& target, const std::vector<LightParams>& lights, const TileOptions& tiles, int margin,
                         bool verbose);
/// What a run holds besides the grid, in bytes, for a grid read at `read` (input grid) and
/// terrain between lowest and highest: --dry-run adds it to its estimate (the real Earth's
/// blocks over a series).
using HeldBesides = std::function<double(const PixelWindow& read, double lowest, double highest)>;
/// The same for any reach (the real Earth's frames).
ContextGrid context_grid(Target& target, const ReachWindow& reach, const TileOptions& tiles, int margin, bool verbose,
                         const HeldBesides& besides = {});

/// The lowest and highest valid (non-NaN) heights; +inf / -inf when there is none.
double lowest_valid(const std::vector<float>& h);
double highest_valid(const std::vector<float>& h);

}  // namespace hillshadow::cli
