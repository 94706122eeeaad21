// The real Earth in the SMap's flat frame: lattice, lowering, reach (core/earth_frame.hpp).
//
// Derivation of the lowering (include/hillshadow/earth.hpp states the definition). Put the
// frame's tangent plane at the anchor A; a point of the ellipsoid at ground offset (E, Nn) from
// A lies below that plane by
//     drop = E^2 / (2 N) + Nn^2 / (2 M) + O(D^4 / R^3)
// (Euler: the normal sections' curvatures are 1/M north-south and 1/N east-west at A; a
// principal-axis quadratic form, so any direction's curvature is between them). Terrain of
// height h there stands h - drop above the plane. A straight ray from P (height w above its
// own surface point, lowered to w - drop(P)) toward a sun whose elevation at A is alpha_A is a
// straight line of slope tan(alpha_A) in the plane, wherever P is: the sun's direction is one
// vector, and the plane is A's. Measured from P's own horizon instead, the same line rises
// d tan(alpha_P) + d^2 / 2R over P's surface at distance d, with alpha_P = alpha_A + x / R
// for P at x toward the sun: expanding drop(P + d) - drop(P) = d^2 / 2R + d x / R shows the
// two descriptions are one. So the SMap, which needs one slope and one height field, is
// exact for the lowered heights; only the parabola, the grid's mapping onto the plane and a
// sun direction that is not one vector (refraction) are approximations (man, EXACTNESS).
// Refraction with coefficient K bends the ray toward the ground with curvature K / R; over
// the plane that is the same as an Earth of radius R / (1 - K), so drop scales by (1 - K).
#include "core/earth_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/smap.hpp"  // pass0_uses_avx2: the one choice of the vector kernels

namespace hillshadow::core {

int frame_block_pixels(double pixel_m) {
    if (!(pixel_m > 0) || !std::isfinite(pixel_m)) return 512;
    const double exponent = std::round(std::log2(kFrameBlockM / pixel_m));
    return int(std::clamp(std::exp2(exponent), 64.0, 65536.0));
}

namespace {

/// Row r of `region` of the width-wide grid `from_grid`, lowered into `to`: the one formula of
/// every lowering, DropForm::at's operations in its order, so bit for bit drop.at(dc, dr).
/// Written for vectors: what depends on the row alone (2 cr, rr dr dr) is computed once, each
/// operation the same rounding; dc counts in doubles (integers, exact below 2^53), where the
/// int64 -> double conversion per cell kept the loop scalar. An AVX2 copy takes 4 cells at a
/// time (no fused operations: the build has -ffp-contract=off); olympic 3601^2 at 5 deg, 9
/// frames: the lowering was 5 % of a mask.
[[gnu::always_inline]] inline void lower_row_body(const float* from_grid, int width, const PixelWindow& region,
                                                  std::int64_t anchor_col, std::int64_t anchor_row,
                                                  const DropForm& drop, int r, float* __restrict to) {
    const double dr = double(std::int64_t(region.y0 + r) - anchor_row);
    const double cr2 = 2.0 * drop.cr, row_term = drop.rr * dr * dr, cc = drop.cc;
    const float* __restrict from = from_grid + std::size_t(region.y0 + r) * std::size_t(width) + region.x0;
    const double dc0 = double(std::int64_t(region.x0) - anchor_col);
    for (int c = 0; c < region.width; ++c) {
        const double dc = dc0 + double(c);
        to[c] = float(double(from[c]) - (cc * dc * dc + cr2 * dc * dr + row_term));
    }
}
void lower_row_portable(const float* from_grid, int width, const PixelWindow& region, std::int64_t anchor_col,
                        std::int64_t anchor_row, const DropForm& drop, int r, float* to) {
    lower_row_body(from_grid, width, region, anchor_col, anchor_row, drop, r, to);
}
#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("avx2")]] void lower_row_avx2(const float* from_grid, int width, const PixelWindow& region,
                                            std::int64_t anchor_col, std::int64_t anchor_row, const DropForm& drop,
                                            int r, float* to) {
    lower_row_body(from_grid, width, region, anchor_col, anchor_row, drop, r, to);
}
#else
void lower_row_avx2(const float* from_grid, int width, const PixelWindow& region, std::int64_t anchor_col,
                    std::int64_t anchor_row, const DropForm& drop, int r, float* to) {
    lower_row_body(from_grid, width, region, anchor_col, anchor_row, drop, r, to);
}
#endif
void lower_row(const float* from_grid, int width, const PixelWindow& region, std::int64_t anchor_col,
               std::int64_t anchor_row, const DropForm& drop, int r, float* to) {
    (pass0_uses_avx2() ? lower_row_avx2 : lower_row_portable)(from_grid, width, region, anchor_col, anchor_row, drop, r,
                                                              to);
}

/// The rows of `region` lowered into `to_region` (region-wide rows; it may be `from_grid`
/// itself when the region is the whole grid).
void lower_rows(const float* from_grid, int width, const PixelWindow& region, std::int64_t anchor_col,
                std::int64_t anchor_row, const DropForm& drop, float* to_region) {
#pragma omp parallel for schedule(static) if (region.height > 64)
    for (int r = 0; r < region.height; ++r)
        lower_row(from_grid, width, region, anchor_col, anchor_row, drop, r,
                  to_region + std::size_t(r) * std::size_t(region.width));
}

}  // namespace

std::vector<float> lowered_region(const std::vector<float>& h, int width, const PixelWindow& region,
                                  std::int64_t anchor_col, std::int64_t anchor_row, const DropForm& drop) {
    std::vector<float> out;
    lower_region_into(out, h, width, region, anchor_col, anchor_row, drop);
    return out;
}

void lower_region_into(std::vector<float>& out, const std::vector<float>& h, int width, const PixelWindow& region,
                       std::int64_t anchor_col, std::int64_t anchor_row, const DropForm& drop) {
    out.resize(region.pixel_count());
    lower_rows(h.data(), width, region, anchor_col, anchor_row, drop, out.data());
}

CellRange lowered_canonical(const std::vector<float>& h, int width, const PixelWindow& region, std::int64_t anchor_col,
                            std::int64_t anchor_row, const DropForm& drop, const Octant& o, float* dst) {
    return to_canonical_from_bands(
        region.width, region.height, o,
        [&](int y0, int rows, float* band) {
            for (int i = 0; i < rows; ++i)
                lower_row(h.data(), width, region, anchor_col, anchor_row, drop, y0 + i,
                          band + std::size_t(i) * std::size_t(region.width));
        },
        dst);
}

void lower_in_place(std::vector<float>& h, int width, int height, std::int64_t anchor_col, std::int64_t anchor_row,
                    const DropForm& drop) {
    lower_rows(h.data(), width, {0, 0, width, height}, anchor_col, anchor_row, drop, h.data());
}

double curved_reach_m(double rise, double slope, double lambda, double lambda_max, double rho) {
    const double rhs = std::max(0.0, rise) + lambda_max * rho * rho + std::max(0.0, slope) * rho;
    if (rhs <= 0) return rho;
    double D;
    if (lambda > 0) {
        const double b = std::max(0.0, slope);
        D = (-b + std::sqrt(b * b + 4.0 * lambda * rhs)) / (2.0 * lambda);
    } else if (slope > 0) {
        D = rhs / slope;
    } else {
        return std::numeric_limits<double>::infinity();
    }
    return D + rho;
}

}  // namespace hillshadow::core
