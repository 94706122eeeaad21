// The reference ray cast (Sakalauskas, "Hybrid Terrain Shadow Ray Casting", WSCG, section 3,
// "Brute force ray casting"), made precise as stated in include/hillshadow/shadow.hpp.
//
// sample_position(), sample_height() and ray_height() are the *only* place where a sample's
// position and heights are computed: the brute force and every SMap query call these same
// inline functions, so a sample that both visit gives bit-identical values (the build disables
// FMA contraction). That is what makes "exact" checkable pixel by pixel.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/buffer.hpp"

namespace hillshadow::core {

/// A heightmap in the canonical frame: W x N, nodata as NaN. Row v is h[v*W ... v*W + W-1],
/// or, for a grid that views heights it does not own (h empty, `view` set), the W cells from
/// view + v * view_step: an octant that neither transposes nor flips u keeps every row of the
/// original grid as it is, in the same or the reverse order, so it needs no copy.
struct CanonicalGrid {
    int W = 0;
    int N = 0;
    Buffer<float> h;  ///< written whole by its maker (core/buffer.hpp); empty for a view
    const float* view = nullptr;  ///< row 0 of a viewed grid (its owner must outlive this grid)
    std::ptrdiff_t view_step = 0;  ///< elements from a viewed row to the next one: W or -W
    float max_height = -INFINITY;  ///< highest valid cell (for the brute force's early exit)
    /// Lowest valid cell, when the grid's maker knows it (make_canonical_grid); +inf otherwise,
    /// and then make_geometry scans the grid for it.
    float min_height = INFINITY;
    /// Whether some cell may be nodata (NaN). A grid's maker that has counted none says false,
    /// and Pass0 then skips its test for nodata (smap_classify.cpp); true is always safe.
    bool may_have_nodata = true;

    const float* row(int v) const { return row0() + std::ptrdiff_t(v) * row_step(); }
    const float* row0() const { return view ? view : h.data(); }
    std::ptrdiff_t row_step() const { return view ? view_step : std::ptrdiff_t(W); }
};

/// The light in the canonical frame.
struct RayLight {
    double Lu = 0;  ///< in [0, 1]
    double s = 0;   ///< rise per v-step (vertical units)
};

/// A query point in the canonical frame.
struct QueryPoint {
    double u = 0, v = 0, w = 0;
};

/// Where a ray's sample on an integral line lies: u' = cell + frac, frac in [0, 1].
///
/// Translation invariance (why u' is not one double). Written as P.u - Lu * (P.v - v'), the
/// sample's fraction would be rounded at the magnitude of P.u: the same terrain read as a
/// tile or as part of a mosaic (P.u shifted by the tile's offset) would interpolate with
/// fractions differing in the last bits, and h' > w' could flip. So only *relative* offsets
/// are rounded: with P.u = iu + fu and P.v = iv + fv (iu, iv integers, fu, fv in [0, 1)),
///   k = (iv - v') + fv,   e = Lu * k - fu,   cell = iu - ceil(e),   frac = ceil(e) - e,
/// every rounded quantity depends on (iv - v', fu, fv, Lu) only, never on where P is in the
/// grid. For grid points (fu = fv = 0) frac = ceil(Lu*k) - Lu*k is a function of k alone.
/// frac is 1 only when e is a positive number below 2^-54 (1 - e rounds to 1); the
/// interpolation then gives the right-hand cell, which is inside the row.
struct SamplePos {
    std::int64_t cell = -1;  ///< floor of u' (or the cell left of it when frac == 1)
    double frac = 0;         ///< weight of cell + 1; 0 means u' is exactly the cell

    double value() const { return double(cell) + frac; }  ///< for reports only
};

/// P.v - vs, rounded at the magnitude of the distance only (see SamplePos).
inline double steps_to_line(const QueryPoint& P, int vs) {
    const double iv = std::floor(P.v);
    return (iv - double(vs)) + (P.v - iv);
}

/// The sample of a ray from P on line vs.
inline SamplePos sample_position(const QueryPoint& P, const RayLight& L, int vs) {
    const double iu = std::floor(P.u);
    const double e = L.Lu * steps_to_line(P, vs) - (P.u - iu);
    const double c = std::ceil(e);
    SamplePos s;
    if (!(std::abs(c) < 1e15) || !(std::abs(iu) < 1e15)) return s;  // NaN or absurd: outside
    s.cell = std::int64_t(iu) - std::int64_t(c);
    s.frac = c - e;
    return s;
}

/// w' (ray height) at line vs.
inline double ray_height(const QueryPoint& P, const RayLight& L, int vs) {
    return P.w + L.s * steps_to_line(P, vs);
}

/// True when u' is inside the map (0 <= u' <= W - 1).
inline bool inside_row(const SamplePos& u, int W) {
    return u.cell >= 0 && (u.cell < std::int64_t(W) - 1 || (u.cell == std::int64_t(W) - 1 && u.frac == 0.0));
}

/// Terrain height at u (inside the row) by linear interpolation between cell and cell + 1;
/// exactly the cell value when frac is 0, so the right-hand cell is never read at u = W - 1
/// and a nodata neighbour with zero weight does not matter. NaN when a touched cell is
/// nodata — and NaN > w is false, so such a sample never occludes.
inline double sample_height(const float* row, const SamplePos& u) {
    const std::size_t i = std::size_t(u.cell);
    const double h0 = row[i];
    if (u.frac == 0.0) return h0;
    return h0 + u.frac * (double(row[i + 1]) - h0);
}

/// The brute-force ray cast of P (any point, grid or not). early_exit: stop once the ray is at
/// or above the highest cell of the map, after which no sample can be higher (an interpolated
/// height never exceeds the larger of its two cells, in floating point too).
/// samples, when given, is incremented by the number of samples tested.
inline bool brute_is_shadowed(const CanonicalGrid& g, const RayLight& L, const QueryPoint& P,
                              bool early_exit, std::size_t* samples = nullptr) {
    const double v0 = std::floor(P.v);
    if (!(v0 <= double(g.N - 1))) return false;  // the first sample is already off the map
    for (int vs = int(v0); vs >= 0; --vs) {
        const SamplePos u = sample_position(P, L, vs);
        if (!inside_row(u, g.W)) return false;
        const double w = ray_height(P, L, vs);
        if (early_exit && w >= double(g.max_height)) return false;
        if (samples) ++*samples;
        if (sample_height(g.row(vs), u) > w) return true;
    }
    return false;
}

}  // namespace hillshadow::core
