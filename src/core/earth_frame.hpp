// The real Earth in the SMap's flat frame (include/hillshadow/earth.hpp gives the definition):
// the lattice of frame blocks, the lowering of the heights by the curvature drop, and the
// reach of a ray over a curved Earth. Pure arithmetic, no I/O, no geodesy.
#pragma once

#include <cstdint>
#include <vector>

#include "core/canonical.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow::core {

/// floor(a / b) for b > 0, exact in integers.
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// The lattice's block size for pixels of `pixel_m` metres of nominal ground: the power of two
/// nearest (on a log scale) to kFrameBlockM of ground, within [64, 65536] pixels.
inline constexpr double kFrameBlockM = 50000.0;
int frame_block_pixels(double pixel_m);

/// The quadratic form of the drop in pixel offsets (dc, dr) from the anchor, raw height units.
struct DropForm {
    double cc = 0, cr = 0, rr = 0;
    double at(double dc, double dr) const { return cc * dc * dc + 2.0 * cr * dc * dr + rr * dr * dr; }
};

/// Whether the sun stands above the horizon of a point at offset (dc, dr) from the anchor: the
/// ray, rising s per step of (sx, sy) pixels toward the light, climbs faster than the point's own
/// tangent plane, which in the lowered frame falls by the drop's gradient there:
///     s > -grad drop . (sx, sy) = -2 (cc dc sx + cr (dc sy + dr sx) + rr dr sy).
/// The real Earth's counterpart of the flat model's "altitude <= 0: shadow", pixel by pixel.
inline double horizon_clearance(const DropForm& d, double dc, double dr, double sx, double sy, double s) {
    return s + 2.0 * (d.cc * dc * sx + d.cr * (dc * sy + dr * sx) + d.rr * dr * sy);
}
inline bool sun_above_horizon(const DropForm& d, double dc, double dr, double sx, double sy, double s) {
    return horizon_clearance(d, dc, dr, sx, sy, s) > 0.0;
}

/// The step toward the light, in original pixels (columns, rows), of one canonical v-step.
struct PixelStep {
    double dx = 0, dy = 0;
};

/// One canonical v-step toward the light in original pixels: (u, v) moves by (-Lu, -1), undone
/// through the octant's flips and transposition (light.hpp).
inline PixelStep light_step(const CanonicalLight& l) {
    const double du = l.octant.flip_u ? l.Lu : -l.Lu, dv = l.octant.flip_v ? 1.0 : -1.0;
    return l.octant.transpose ? PixelStep{dv, du} : PixelStep{du, dv};
}

/// The heights of `region` (a window inside the width-wide grid `h`) lowered by the drop
/// around the anchor (grid coordinates): h~ = float(h - drop(c - anchor_col, r - anchor_row)).
/// Offsets are integers, so the same cell and anchor give the same h~ in any grid that holds
/// them (a tile, its mosaic). NaN (nodata) stays NaN. OpenMP's default team.
std::vector<float> lowered_region(const std::vector<float>& h, int width, const PixelWindow& region,
                                  std::int64_t anchor_col, std::int64_t anchor_row, const DropForm& drop);
/// lowered_region into out, whose memory it keeps where it is large enough (a block whose
/// anchor moves near sunrise lowers its region again into the same pages).
void lower_region_into(std::vector<float>& out, const std::vector<float>& h, int width, const PixelWindow& region,
                       std::int64_t anchor_col, std::int64_t anchor_row, const DropForm& drop);
/// The canonical copy for octant o of lowered_region(h, width, region, ...), with its range,
/// into dst (region.pixel_count() cells): the same cells bit for bit, lowered band by band
/// where they are copied, so that no lowered grid in the original layout is made.
CellRange lowered_canonical(const std::vector<float>& h, int width, const PixelWindow& region, std::int64_t anchor_col,
                            std::int64_t anchor_row, const DropForm& drop, const Octant& o, float* dst);
/// lowered_region of the whole width x height grid, written over h itself.
void lower_in_place(std::vector<float>& h, int width, int height, std::int64_t anchor_col, std::int64_t anchor_row,
                    const DropForm& drop);

/// The ground distance beyond which no terrain can shadow a point of a frame block over a
/// curved Earth: terrain at distance D from the anchor is lowered by at least lambda D^2, a
/// point of the block (within rho of the anchor) by at most lambda_max rho^2, and a ray rises
/// at least slope (D - rho) from it, so terrain can occlude only while
///     lambda D^2 + slope D < rise + lambda_max rho^2 + slope rho,
/// rise = highest - lowest (raw units), slope = the ray's rise per metre, lambda the drop's
/// smallest curvature per square metre (raw units). Returns D + rho: the farthest a ray from
/// the block travels before nothing can meet it. Infinite when nothing bounds it.
double curved_reach_m(double rise, double slope, double lambda, double lambda_max, double rho);

}  // namespace hillshadow::core
