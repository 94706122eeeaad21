// What `horizon` and `skyview` share: their options, the directions asked for (true or grid
// azimuths, or n equally spaced from true north) resolved against the DEM, the Earth model, and
// the grid read around the target for them (the whole context unless --max-distance).
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "cli/common_options.hpp"
#include "cli/sun_options.hpp"
#include "cli/tile_context.hpp"
#include "hillshadow/horizon.hpp"

namespace hillshadow::cli {

struct TerrainCommandOptions {
    InputOptions input;
    OutputOptions output;
    SunOptions sun;  ///< -v, --flat-earth, --refraction-coefficient, --convergence
    LightOptions light;
    EngineOptions engine;
    TileOptions tiles;
    std::string backend = "sweep";
};

/// INPUT, --of/--co, -z/-s, --threads, -q, --backend sweep|brute|vulkan, --device, the tile
/// options, the Earth model's options and --convergence. OUTPUT is each command's own.
void add_terrain_command_options(CLI::App* app, TerrainCommandOptions& o);

/// One direction of a run: its true azimuth (grid for a DEM without CRS) and its grid azimuth
/// at the target's centre (the flat frame's; the real Earth takes the true one at each anchor).
struct Direction {
    double true_azimuth_deg = 0, grid_azimuth_deg = 0;
    std::string description;  ///< the band's: "horizon azimuth 45 (true north)"
};

/// --azimuth list, --grid-azimuth list, or n directions from true north, for the target.
std::vector<Direction> resolve_directions(const Dem& dem, const TerrainCommandOptions& o,
                                          const std::vector<double>& true_azimuths,
                                          const std::vector<double>& grid_azimuths, int count);

/// n directions equally spaced clockwise from true north, the first at 0 (skyview's), with
/// grid azimuths the true ones minus convergence_deg.
std::vector<Direction> sky_directions(int n, double convergence_deg);

/// The window of the input grid that the horizons of `directions` from `window` (input grid)
/// read: each flat direction's reach (--max-distance, else the grid), or the real Earth's
/// frames' regions (earth: the input's georeferencing; null for one flat frame).
PixelWindow horizons_reach(const PixelWindow& window, const std::vector<Direction>& directions, const Georef* earth,
                           const EarthModel& model, const LightParams& ground, std::optional<double> max_distance);

/// The horizons of each direction over a target, and what they were computed on.
class HorizonRun {
public:
    /// Opens the input (and context) and decides the Earth model; margin: pixels of neighbours
    /// around the target (for normals), peak_bytes_per_pixel what the run holds per pixel read
    /// (the memory check of every read, tiles.hpp).
    HorizonRun(const TerrainCommandOptions& o, int margin, double peak_bytes_per_pixel);
    const Dem& dem() const { return target_.dem; }
    /// Fixes the directions and reads the grid for them.
    void read_for(const std::vector<Direction>& directions);
    /// The target's horizons in a direction, row-major.
    std::vector<float> horizons(const Direction& d, const HorizonOptions& options) const;
    /// The horizons of points (the input's pixel coordinates) in a direction, on the whole
    /// input: for a run that does not read_for (profiles read no context).
    std::vector<float> point_horizons(const Direction& d, const std::vector<GroundPoint>& points,
                                      const HorizonOptions& options) const;
    /// The target's sky view (read_for's directions must be these, from true north).
    SkyView sky_view(int directions, SkySums sums, const HorizonOptions& options) const;
    /// The engine, threads and, for more than one direction, a workspace they share (the
    /// lowered terrain, the memory of the canonical copy and the pyramids).
    HorizonOptions options(std::size_t directions) const;
    const Georef& target_georef() const { return target_.dem.georef; }
    const PixelWindow& window() const { return grid_.target; }

private:
    LightParams light_for(double grid_azimuth_deg) const;
    const TerrainCommandOptions& o_;
    int margin_;
    Target target_;
    bool earth_ = false;  ///< the real Earth's frames apply (a located CRS, not --flat-earth, -s or a forced size)
    LightParams ground_;  ///< -z, -s and the ground pixel sizes at the target's centre
    double convergence_ = 0;  ///< true - grid azimuth at the target's centre (read_for's directions)
    ContextGrid grid_;
};

}  // namespace hillshadow::cli
