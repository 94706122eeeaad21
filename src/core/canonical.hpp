// The canonical frame: the original grid flipped/transposed so that shadow rays run toward -v
// with 0 <= Lu <= 1 (see include/hillshadow/light.hpp). Pure, no I/O.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "hillshadow/light.hpp"

namespace hillshadow::core {

/// Size of the canonical grid of an original width x height raster.
struct CanonicalSize {
    int W = 0;  ///< canonical row length (u extent)
    int N = 0;  ///< canonical row count (v extent)
};

inline CanonicalSize canonical_size(int width, int height, const Octant& o) {
    return o.transpose ? CanonicalSize{height, width} : CanonicalSize{width, height};
}

/// Original (x, y) of canonical (u, v).
inline void canonical_to_original(int u, int v, int width, int height, const Octant& o, int& x,
                                  int& y) {
    const CanonicalSize c = canonical_size(width, height, o);
    const int uu = o.flip_u ? c.W - 1 - u : u;
    const int vv = o.flip_v ? c.N - 1 - v : v;
    x = o.transpose ? vv : uu;
    y = o.transpose ? uu : vv;
}

/// Canonical (u, v) of original (x, y): the inverse of canonical_to_original.
inline void original_to_canonical(int x, int y, int width, int height, const Octant& o, int& u,
                                          int& v) {
    const CanonicalSize c = canonical_size(width, height, o);
    const int uu = o.transpose ? y : x;
    const int vv = o.transpose ? x : y;
    u = o.flip_u ? c.W - 1 - uu : uu;
    v = o.flip_v ? c.N - 1 - vv : vv;
}

/// Copies an original-layout grid into canonical layout (cache-blocked): into dst, which
/// holds width * height elements (every one is written, on every thread), or a new vector.
/// Instantiated for bytes; heights have their own copies below, which take their range too.
template <typename T>
void to_canonical(const T* src, int width, int height, const Octant& o, T* dst);
template <typename T>
std::vector<T> to_canonical(const std::vector<T>& src, int width, int height, const Octant& o);

/// The range of a grid's valid cells (+inf and -inf when none) and its count of NaN.
struct CellRange {
    float lo = INFINITY, hi = -INFINITY;
    std::size_t nodata = 0;
};
/// The range of n cells, on every thread.
CellRange cell_range(const float* cells, std::size_t n);
/// to_canonical of a float grid, with the range of the cells copied (the copy reads them all
/// anyway): for an octant that flips u and does not transpose (each row turned round), and
/// for a transposed octant (by 16 x 16 blocks).
CellRange to_canonical_rows_reversed(const float* src, int width, int height, const Octant& o, float* dst);
CellRange to_canonical_transposed(const float* src, int width, int height, const Octant& o, float* dst);
/// The canonical copy, with its range, of a grid that exists only band by band: fill(y0, rows,
/// band) writes original rows y0 .. y0 + rows - 1 (rows <= 16, width cells each) into band,
/// and each thread asks for its own bands (a lowering of the heights, computed where it is
/// copied, without a grid of lowered heights in the original layout).
using BandFill = std::function<void(int y0, int rows, float* band)>;
CellRange to_canonical_from_bands(int width, int height, const Octant& o, const BandFill& fill, float* dst);

/// Copies a canonical-layout grid back into the original layout (cache-blocked): into dst
/// (resized; every element is written, so a buffer kept from the last light is reused as it
/// is), or a new vector.
template <typename T>
void from_canonical(const std::vector<T>& src, int width, int height, const Octant& o, std::vector<T>& dst);
template <typename T>
std::vector<T> from_canonical(const std::vector<T>& src, int width, int height, const Octant& o);
/// Masks: transposed octants by 8 x 8 block transposes (canonical.cpp).
template <>
void from_canonical(const std::vector<std::uint8_t>& src, int width, int height, const Octant& o,
                    std::vector<std::uint8_t>& dst);

/// Canonical rows per band of the byte transposes: 64, so that a thread given whole bands
/// writes whole 64-byte runs of each original row (no cache line shared between threads).
inline constexpr int kTransposeBand = 64;

/// from_canonical for the canonical rows [v_begin, v_end) of a width x height byte grid alone,
/// given at band (row v_begin first, rows canonical-W bytes apart), into dst (width * height,
/// original layout). Bands that start on multiples of kTransposeBand can go to different
/// threads. Any octant; a transposed one by 8 x 8 block transposes.
void band_from_canonical(const std::uint8_t* band, int v_begin, int v_end, int width, int height, const Octant& o,
                         std::uint8_t* dst);

}  // namespace hillshadow::core
