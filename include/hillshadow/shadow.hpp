// hillshadow — exact cast-shadow masks.
//
// The definition of "exact" (the brute-force ray cast of Sakalauskas, "Hybrid Terrain Shadow
// Ray Casting", WSCG, section 3, made precise; every backend returns exactly its result):
//   In the canonical frame (light.hpp), a query point P = (u, v, w) is tested against the
//   samples on the integral lines v' = floor(P.v), floor(P.v) - 1, ... toward the light, with
//     u' = P.u - Lu * (P.v - v'),   w' = P.w + s * (P.v - v'),
//   and terrain height h' linearly interpolated along u between the grid points floor(u') and
//   floor(u') + 1 of line v' (only floor(u') when u' is integral). P is in shadow iff some
//   sample has h' > w' (strict). The first sample outside the map (u' < 0, u' > W - 1 or
//   v' < 0) ends the ray: lit. A sample touching a nodata cell (NaN; read_dem makes every
//   non-finite height, +-Inf included, nodata) never occludes. The grid query tests every
//   pixel centre at its own height plus ShadowOptions::above_ground (P.w = h + offset, in
//   double; offset 0 gives P.w = h exactly); nodata pixels are output as nodata.
//   Only relative offsets are rounded (see core/ray.hpp, SamplePos): the same terrain placed
//   anywhere in a larger grid gives bit-identical samples, so a tile computed with its
//   surroundings as context equals the same pixels of the whole mosaic's run.
//
// The real Earth (include/hillshadow/earth.hpp, the command line's default for located DEMs)
// is this same definition run in frames: per block of a lattice anchored to the CRS, the
// heights lowered by the Earth's curvature below the block's tangent plane and the light of the
// sun's local direction at the block's anchor. --flat-earth is this definition on the raw
// heights under one light.
//
// Conventions: masks are row-major in the original raster's layout; threads = 0 uses the
// default (set_default_threads: every core unless changed); progress callbacks receive a
// fraction in [0, 1] from the calling thread.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow {

inline constexpr std::uint8_t kMaskLit = 0;
inline constexpr std::uint8_t kMaskShadow = 1;
inline constexpr std::uint8_t kMaskNodata = 255;

enum class Backend {
    SMap,       ///< the SMap with the improved NextV links of the paper's section 9 (default)
    SMapPaper,  ///< the SMap with the paper's plain NextV links (nearest Black line)
    Brute,      ///< the reference ray cast, with an early exit above the highest cell
    Vulkan,     ///< the SMap on a Vulkan device (include/hillshadow/vulkan.hpp); an error without one
    Auto,       ///< Vulkan on a discrete or integrated GPU when there is one, else SMap on the CPU
};

struct ShadowOptions {
    Backend backend = Backend::SMap;
    int threads = 0;
    int device = -1;  ///< Vulkan device index (hillshadow devices); -1 = the best one
    std::function<void(double)> progress;  ///< optional
    /// Height above the terrain of every grid query point, in the DEM's vertical units (taken
    /// as metres by the CLI): a panel, an observer's eyes. Finite and >= 0 (Error otherwise);
    /// 0 = on the ground. A positive offset never adds shadow.
    double above_ground = 0.0;
};

/// The number of worker threads of every parallel step that is given no count of its own
/// (reading and writing rasters, the canonical copies, shading, a series' sums), which is
/// also what threads = 0 means everywhere: threads > 0 of them (at most 4 per core), or 0 for
/// the initial default (every core, or OMP_NUM_THREADS when set). Process-wide: it sets
/// OpenMP's default team size. A program that runs one job per core calls it with 1, so that
/// no step of a job takes a second core.
void set_default_threads(int threads);

/// Computes the cast-shadow mask of a DEM (nodata as NaN): kMaskShadow, kMaskLit or
/// kMaskNodata per pixel. With light.below_horizon every valid pixel is kMaskShadow.
std::vector<std::uint8_t> shadow_mask(const std::vector<float>& heights, int width, int height,
                                      const CanonicalLight& light, const ShadowOptions& options);

/// Shadow masks of one DEM for many lights (a day series, several shading directions): keeps
/// the canonical copy of the grid for the current octant and the SMap buffers between calls.
/// The heights must outlive the engine. Same results as shadow_mask.
class ShadowEngine {
public:
    ShadowEngine(const std::vector<float>& heights, int width, int height, const ShadowOptions& options);
    ~ShadowEngine();
    ShadowEngine(const ShadowEngine&) = delete;
    ShadowEngine& operator=(const ShadowEngine&) = delete;

    /// Replaces the progress callback of the computations that follow (may be empty).
    void set_progress(std::function<void(double)> progress);

    /// The mask for one light, written into mask (resized to width*height).
    void compute(const CanonicalLight& light, std::vector<std::uint8_t>& mask);

    /// The mask of the pixels of `target` only (a window inside the grid, row-major,
    /// target.width * target.height): exactly those pixels of compute()'s mask. The rest of the
    /// grid is context: it casts shadows into the target, and the work outside the target's
    /// beams is skipped. @exception Error when target is empty or not inside the grid.
    void compute(const CanonicalLight& light, const PixelWindow& target, std::vector<std::uint8_t>& mask);

private:
    struct State;
    State* state_;
};

}  // namespace hillshadow
