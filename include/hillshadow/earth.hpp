// hillshadow — cast shadows on the real Earth: a curved, located DEM under the sun's one direction,
// each pixel seeing the sun at its own local elevation and azimuth.
//
// The definition (the reference every backend computes exactly; shadow.hpp gives the flat one):
//   The DEM is cut into the blocks of a lattice anchored to the CRS (EarthLattice: B x B pixels,
//   B a power of two near 50 km of ground, block edges at fixed multiples of B pixels of the
//   CRS's coordinates, so a pixel's block does not depend on the file, tile or window it is
//   read from). Each block has a frame: the tangent plane at an anchor pixel A (the block's
//   centre, or its pixel nearest the sun when the sun is within the block's curvature of the
//   horizon there), the ground vectors of one column and one row step at A (PROJ), the sun's
//   local elevation alpha_A and grid azimuth at A, and every height of the DEM lowered by the
//   drop of the Earth's surface below that plane:
//       h~(c, r) = h(c, r) - (1 - K) / 2 * (E^2 / N + Nn^2 / M) * (height units per metre) / z,
//   (E, Nn) = (c - cA) * g_col + (r - rA) * g_row the ground offset east and north of A, M and N
//   the ellipsoid's meridian and prime-vertical radii at A (Euler: the normal section's
//   curvature), K the refraction coefficient, z the exaggeration. A pixel of the block is in
//   shadow when the reference ray cast of shadow.hpp, with the light of alpha_A and the grid
//   azimuth at A, on the lowered heights h~, says so, or when the sun is below the pixel's own
//   horizon (core::sun_above_horizon: the flat model's altitude <= 0, per pixel). A ray that leaves the block keeps its
//   block's frame: rays are parallel in it, as the sun's are in Earth-centred coordinates.
//
// Why this is the real Earth (derivation, core/earth_frame.cpp): on a sphere of radius R the
// surface at ground distance D from A lies D^2 / (2R) below A's tangent plane, and a straight
// ray along the sun's one direction from a point P at distance x toward the sun from A meets
// the lowered terrain exactly where the real ray meets the real terrain: the lowering turns
// P's own elevation alpha_A + x / R into the plane's alpha_A (h~ is quadratic, so the ray's
// height over P's own horizon, w + d tan(alpha_P) + d^2 / 2R, becomes w~ + d tan(alpha_A)).
// A refracted ray bends toward the ground with curvature K / R, i.e. an Earth of radius
// R / (1 - K). What the frame approximates, and its worst error in metres of height along a
// ray of the longest reach, is stated in man/hillshadow.1 (EXACTNESS): the parabola for the
// sphere, the grid for the tangent plane, and the refraction's change across a block.
//
// Conventions: angles in degrees; pixel windows in the input's grid (tiles.hpp); heights in the
// DEM's vertical units, taken above the CRS's ellipsoid (heights above the geoid differ from
// them by a nearly constant offset over a block, which shifts h and the ray alike).
// Errors: hillshadow::Error when the DEM's CRS cannot be located or a frame's anchor lies
// outside the projection's domain.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "hillshadow/geodesy.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/points_types.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"
#include "hillshadow/sun_resolution.hpp"

namespace hillshadow {

/// How the Earth is modelled.
struct EarthModel {
    bool flat = false;                  ///< --flat-earth: one flat frame and one sun (the old model)
    double refraction_coefficient = 0;  ///< K, in [-1, 1): the ray's curvature is K / R
};

/// The sun for the real Earth: an instant (the SPA at each frame's anchor), or a fixed
/// direction: a true azimuth and altitude as seen from one place, the same Earth-centred
/// direction for every pixel.
struct EarthSun {
    std::optional<double> unix_seconds;
    Atmosphere atmosphere;
    double true_azimuth_deg = 0, altitude_deg = 0;  ///< a fixed direction (no instant)
    GeoPoint place;                                   ///< where it is seen so
    /// The fixed direction's true azimuth and altitude hold at every frame's anchor (a
    /// horizon's direction, horizon.hpp), instead of one Earth-centred direction.
    bool local_direction = false;
};

/// The lattice of frame blocks of a DEM's pixel grid.
struct EarthLattice {
    int block = 512;              ///< B, pixels
    std::int64_t col0 = 0, row0 = 0;  ///< lattice index of the input's pixel (0, 0)
};
/// @exception Error  no geotransform.
EarthLattice earth_lattice(const Georef& georef);

/// One block's frame: the engine's light and the lowering of the heights.
struct EarthFrame {
    PixelWindow block;     ///< the block's pixels of the target (input grid)
    PixelWindow region;    ///< the terrain its rays can meet (input grid, not clipped)
    int anchor_col = 0, anchor_row = 0;  ///< A, input grid (may lie outside the raster)
    double drop_cc = 0, drop_cr = 0, drop_rr = 0;  ///< drop = cc dc^2 + 2 cr dc dr + rr dr^2 (raw height units)
    LightParams light;     ///< the local sun at A, ground pixel sizes at A
    /// Ground pixel sizes at the block's centre, whatever the sun: the surface normals of the
    /// block's pixels (beam, incidence) use them.
    double block_pixel_x = 1, block_pixel_y = 1;
    CanonicalLight canonical;
};

/// The frames of `target` (input grid) of a DEM of `width` x `height` pixels under `sun`:
/// `base` gives -z (the scale is the heights' units per metre). lowest / highest: the lowest
/// height of the target and the highest terrain (raw units) that bound each frame's region;
/// max_distance_m caps it (0 = none).
std::vector<EarthFrame> earth_frames(const Georef& georef, const PixelWindow& target, const EarthSun& sun,
                                     const EarthModel& model, const LightParams& base, double lowest, double highest,
                                     double max_distance_m = 0);

/// The union of the frames' regions (what a tile job must read).
PixelWindow earth_frames_region(const std::vector<EarthFrame>& frames);

/// The shadow mask of `target` under its frames (earth_frames of that target), computed on a
/// grid of heights whose pixel (0, 0) is pixel (grid_x0, grid_y0) of the input grid and which
/// holds every frame's region that lies in the input's mosaic; target is in the grid's
/// coordinates. Row-major, target.width * target.height, as ShadowEngine::compute; every
/// backend gives the same. @exception Error  a frame's block is not inside the target.
void earth_shadow_mask(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                       const PixelWindow& target, const std::vector<EarthFrame>& frames, const ShadowOptions& options,
                       std::vector<std::uint8_t>& mask);
/// The same, spending the heights (their values afterwards unspecified): where one frame's
/// region is the whole grid (a DEM within one lattice block) they are lowered in place rather
/// than into a copy (on 2048² a fresh 16 MB and 6 ms saved).
void earth_shadow_mask(std::vector<float>&& heights, int width, int height, int grid_x0, int grid_y0,
                       const PixelWindow& target, const std::vector<EarthFrame>& frames, const ShadowOptions& options,
                       std::vector<std::uint8_t>& mask);

/// earth_shadow_mask for many instants on one grid (a day series): keeps each block's lowered
/// heights and its ShadowEngine (canonical copy, SMap buffers) while the block's frame keeps
/// its anchor and region, as a day's frames do away from sunrise and sunset when their regions
/// are the day's union. The heights must outlive it. Same results as earth_shadow_mask.
class EarthShadowEngine {
public:
    /// @exception Error  the grid does not match its size.
    EarthShadowEngine(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                      const ShadowOptions& options);
    ~EarthShadowEngine();
    EarthShadowEngine(const EarthShadowEngine&) = delete;
    EarthShadowEngine& operator=(const EarthShadowEngine&) = delete;

    void compute(const std::vector<EarthFrame>& frames, const PixelWindow& target, std::vector<std::uint8_t>& mask);
    /// false: each block's lowered heights and engine are freed once its part of the mask is
    /// written (a single mask: the peak memory is then that of the frames in flight).
    void keep_blocks(bool keep);

private:
    struct Cached;  // a block's lowered region and engine (src/cpu/earth_mask.cpp)
    struct State;
    Cached& prepare(Cached& c, const EarthFrame& f, const ShadowOptions& options);
    void frame_into(Cached& c, const EarthFrame& f, const PixelWindow& target, std::vector<std::uint8_t>& part,
                    std::vector<std::uint8_t>& mask) const;
    void compute_in_parallel(const std::vector<EarthFrame>& frames, const PixelWindow& target,
                             std::vector<std::uint8_t>& mask, int team);
    std::unique_ptr<State> state_;
};

/// Shadow states of points (points.hpp's conventions, in the grid's pixel coordinates) under
/// frames covering them (earth_frames of the grid's window): each point in the frame of the
/// block holding its nearest pixel, on that frame's lowered heights; a point at a pixel centre
/// gets earth_shadow_mask's answer. status: each point's, from a PointShadowEngine of the
/// whole grid (not Ok: kMaskNodata).
void earth_point_states(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                        const std::vector<GroundPoint>& points, const std::vector<PointStatus>& status,
                        const std::vector<EarthFrame>& frames, const ShadowOptions& options, PointEngine engine,
                        std::vector<std::uint8_t>& states);

class PointShadowEngine;
/// earth_point_states for many instants on one grid (a day at points): keeps each block's
/// lowered heights and point engine while its anchor stays, over the union of the regions
/// its frames have asked for. The heights, points and status must outlive it. Same results.
class EarthPointEngine {
public:
    EarthPointEngine(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                     const std::vector<GroundPoint>& points, const std::vector<PointStatus>& status,
                     const ShadowOptions& options, PointEngine engine);
    ~EarthPointEngine();
    EarthPointEngine(const EarthPointEngine&) = delete;
    EarthPointEngine& operator=(const EarthPointEngine&) = delete;
    void compute(const std::vector<EarthFrame>& frames, std::vector<std::uint8_t>& states);

private:
    struct Block;  // src/cpu/earth_mask.cpp
    Block& block_for(const EarthFrame& f);
    const std::vector<float>& heights_;
    int width_, height_, grid_x0_, grid_y0_;
    const std::vector<GroundPoint>& points_;
    const std::vector<PointStatus>& status_;
    ShadowOptions options_;
    PointEngine engine_;
    std::map<std::pair<int, int>, Block> blocks_;
};

}  // namespace hillshadow
