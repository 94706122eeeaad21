// The 3x3 window gdaldem's GDALGeneric3x3Processing hands to its shading formulas, including
// its completion at the raster edges and around nodata (see hillshade.hpp). Pure, no I/O.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hillshadow::core {

/// A read-only view of a height grid.
struct HeightGrid {
    const float* h = nullptr;
    int width = 0;
    int height = 0;
    const float* row(int r) const { return h + static_cast<std::ptrdiff_t>(r) * width; }
};

/// gdaldem's edge extrapolation 2a - b, in float as gdaldem's float path does it (a NaN
/// operand gives NaN, which the nodata pass then replaces by the centre).
inline float extrapolate(float a, float b) { return 2 * a - b; }

/// The interior window: rows r-1..r+1, columns c-1..c+1.
inline void interior_window(const HeightGrid& g, int r, int c, float* w) {
    const float* up = g.row(r - 1) + c;
    const float* mid = g.row(r) + c;
    const float* down = g.row(r + 1) + c;
    w[0] = up[-1], w[1] = up[0], w[2] = up[1];
    w[3] = mid[-1], w[4] = mid[0], w[5] = mid[1];
    w[6] = down[-1], w[7] = down[0], w[8] = down[1];
}

/// The window of an edge pixel with -compute_edges (width, height >= 2). gdaldem extrapolates
/// the missing row of the top and bottom rows, but at their corners repeats the edge column
/// instead of extrapolating it; the left and right columns of the other rows extrapolate the
/// missing column.
inline void edge_window(const HeightGrid& g, int r, int c, float* w) {
    const int W = g.width, H = g.height;
    if (r == 0 || r == H - 1) {
        const int cmin = std::max(c - 1, 0), cmax = std::min(c + 1, W - 1);
        const int cols[3] = {cmin, c, cmax};
        const float* edge = g.row(r);
        const float* inner = g.row(r == 0 ? 1 : H - 2);
        for (int k = 0; k < 3; ++k) {
            const float outside = extrapolate(edge[cols[k]], inner[cols[k]]);
            w[k] = r == 0 ? outside : inner[cols[k]];
            w[3 + k] = edge[cols[k]];
            w[6 + k] = r == 0 ? inner[cols[k]] : outside;
        }
        return;
    }
    for (int k = 0; k < 3; ++k) {
        const float* row = g.row(r - 1 + k);
        float* out = w + 3 * k;
        if (c == 0) {
            out[0] = extrapolate(row[0], row[1]), out[1] = row[0], out[2] = row[1];
        } else {
            out[0] = row[c - 1], out[1] = row[c], out[2] = extrapolate(row[c], row[c - 1]);
        }
    }
}

/// Whether any of n floats is NaN (one pass, four lanes at a time where SSE2 is available).
inline bool has_nan(const float* v, int n) {
    int i = 0;
#if defined(__SSE2__)
    __m128 bad = _mm_setzero_ps();
    for (; i + 4 <= n; i += 4) {
        const __m128 x = _mm_loadu_ps(v + i);
        bad = _mm_or_ps(bad, _mm_cmpunord_ps(x, x));
    }
    if (_mm_movemask_ps(bad) != 0) return true;
#endif
    for (; i < n; ++i)
        if (std::isnan(v[i])) return true;
    return false;
}

/// gdaldem's nodata rule for a window: false (nodata) when the centre is NaN, or when a
/// neighbour is NaN and edges are not computed; with compute_edges NaN neighbours take the
/// centre's height.
inline bool resolve_nodata(float* w, bool compute_edges) {
    if (std::isnan(w[4])) return false;
    for (int k = 0; k < 9; ++k) {
        if (!std::isnan(w[k])) continue;
        if (!compute_edges) return false;
        w[k] = w[4];
    }
    return true;
}

}  // namespace hillshadow::core
