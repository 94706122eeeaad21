// hillshadow — shadows at arbitrary points: a weather station, a panel 2 m above the ground.
// The exactness definition of shadow.hpp holds for any query point, not only pixel centres
// (Sakalauskas's test works "for any points, not just landscape surface"); this is its API.
//
// Conventions:
//  * Points are in original pixel coordinates with pixel centres at integers (col 0 = the
//    centre of the first column), heights above the terrain in vertical units (>= 0).
//  * The terrain height under a point is the bilinear interpolation of its four surrounding
//    cells (the cell's own height at a pixel centre); where a cell with a non-zero weight is
//    nodata, the height of the nearest cell. A point is outside when its nearest pixel is not
//    in the DEM, nodata when that pixel is nodata; points on the outer half pixel are moved
//    onto the outermost centres' line (the ray cast is defined inside that hull).
//  * A point at a pixel centre at height h + above_ground gives exactly the grid query's answer
//    for that pixel (ShadowOptions::above_ground): the same definition, the same arithmetic.
//  * Engines: RayCast is the reference ray cast per point (core::brute_is_shadowed, with the
//    early exit above the highest cell), SMap builds the SMap once per light and queries each
//    point along its links; both give identical answers. Auto picks by the work: the ray cast
//    when points * max(width, height) <= kRayCastFactor * width * height (a ray costs at most
//    one sample per line it crosses, an SMap a classification of every element), else SMap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hillshadow/light.hpp"
#include "hillshadow/points_types.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow {


/// Measured, not guessed: a day at 1-hour steps over a 2048^2 fBm (2 cores), the ray cast took
/// 4.3 s of CPU for 100 000 points against 7.9 s for the SMap engine, and 9.5 s against 6.6 s
/// for 300 000 points; 64 puts the switch at 131 072 points there, between the two.
inline constexpr double kRayCastFactor = 64.0;

/// The engine Auto picks for this work (requested, unless Auto).
PointEngine choose_point_engine(std::size_t points, int width, int height, PointEngine requested);

/// Points placed on a grid (the conventions above): clamped into the centres' hull, each
/// one's status, the terrain height under it and its query height (NaN unless Ok).
/// @exception Error  the grid does not match its size, a negative or non-finite height.
struct PlacedPoints {
    std::vector<GroundPoint> points;
    std::vector<PointStatus> status;
    std::vector<double> ground, w;
};
PlacedPoints place_points(const std::vector<float>& heights, int width, int height,
                          const std::vector<GroundPoint>& points);

/// Shadow states of fixed points for many lights (one DEM). The heights must outlive it.
class PointShadowEngine {
public:
    /// @exception Error  the grid does not match its size, a negative or non-finite height.
    PointShadowEngine(const std::vector<float>& heights, int width, int height, const std::vector<GroundPoint>& points,
                      const ShadowOptions& options, PointEngine engine = PointEngine::Auto);
    ~PointShadowEngine();
    PointShadowEngine(const PointShadowEngine&) = delete;
    PointShadowEngine& operator=(const PointShadowEngine&) = delete;

    PointEngine engine() const;
    const std::vector<PointStatus>& status() const;
    /// The ground height under each point (NaN unless Ok).
    const std::vector<double>& ground_height() const;
    /// Per point kMaskLit or kMaskShadow (light.below_horizon: all shadow), kMaskNodata unless Ok.
    void compute(const CanonicalLight& light, std::vector<std::uint8_t>& states);

private:
    struct State;
    State* state_;
};

/// run_series for points: per point the same products (as doubles holding the same float
/// values the series rasters hold at a pixel centre: sun hours summed in float), NaN unless Ok.
/// beam uses the surface normal of the point's nearest pixel. products (may be null): for
/// samples with frames (the real Earth), the DNI of series.hpp's SeriesProducts, so that a point
/// at a pixel centre gets the raster's beam; and when it asks for the sky's products (any_sky),
/// diffuse, reflected and global as series.hpp defines them, its `sky` holding one value per
/// point (sky_view_at_points, the albedo under each point). timeline, when asked for, holds
/// samples.size() rows of points.size() states.
struct PointSeriesResult {
    std::vector<double> sunhours, firstlight, lastlight, beam;
    std::vector<double> diffuse, reflected, global;  ///< empty unless products ask for the sky
    std::vector<std::uint8_t> timeline;
};
PointSeriesResult run_point_series(const std::vector<float>& heights, int width, int height,
                                   const std::vector<GroundPoint>& points, const std::vector<SeriesSample>& samples,
                                   const LightParams& ground, const ShadowOptions& options, PointEngine engine,
                                   bool timeline, const SeriesProducts* products = nullptr);

}  // namespace hillshadow
