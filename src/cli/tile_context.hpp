// The options every shading command shares for seamless tiles (--context, --srcwin,
// --projwin, --max-distance) and what they resolve to: the target (the input, or a window of
// it) and the grid around it that the lights can reach. See include/hillshadow/tiles.hpp.
#pragma once

#include <CLI/CLI.hpp>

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
};

/// The grid for these lights (every above-horizon light of a series, the four of a
/// multidirectional relief), `margin` pixels of neighbours around the target as well (the
/// 3x3 shading window). Without context and window it is the input itself, moved out of
/// target.dem (target.dem.heights is then empty). -v reports the windows.
ContextGrid context_grid(Target& target, const std::vector<LightParams>& lights, const TileOptions& tiles, int margin,
                         bool verbose);

}  // namespace hillshadow::cli
