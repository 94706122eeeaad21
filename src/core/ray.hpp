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
#include <vector>

namespace hillshadow::core {

/// A heightmap in the canonical frame: W x N, row v = h[v*W ... v*W + W-1], nodata as NaN.
struct CanonicalGrid {
    int W = 0;
    int N = 0;
    std::vector<float> h;
    float max_height = -INFINITY;  ///< highest valid cell (for the brute force's early exit)

    const float* row(int v) const { return h.data() + std::size_t(v) * W; }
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

/// u' of the sample on line vs for a ray from P.
inline double sample_position(const QueryPoint& P, const RayLight& L, int vs) {
    return P.u - L.Lu * (P.v - double(vs));
}

/// w' (ray height) at line vs.
inline double ray_height(const QueryPoint& P, const RayLight& L, int vs) {
    return P.w + L.s * (P.v - double(vs));
}

/// True when u' is inside the map (0 <= u' <= W - 1); NaN counts as outside.
inline bool inside_row(double u, int W) { return u >= 0.0 && u <= double(W - 1); }

/// Terrain height at u (inside the row) by linear interpolation between floor(u) and
/// floor(u) + 1; exactly the cell value when u is integral, so the right-hand cell is never
/// read at u = W - 1 and a nodata neighbour with zero weight does not matter. NaN when a
/// touched cell is nodata — and NaN > w is false, so such a sample never occludes.
inline double sample_height(const float* row, double u) {
    const double i0 = std::floor(u);
    const double f = u - i0;
    const std::size_t i = std::size_t(i0);
    const double h0 = row[i];
    if (f == 0.0) return h0;
    return h0 + f * (double(row[i + 1]) - h0);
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
        const double u = sample_position(P, L, vs);
        if (!inside_row(u, g.W)) return false;
        const double w = ray_height(P, L, vs);
        if (early_exit && w >= double(g.max_height)) return false;
        if (samples) ++*samples;
        if (sample_height(g.row(vs), u) > w) return true;
    }
    return false;
}

}  // namespace hillshadow::core
