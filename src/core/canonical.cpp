// Canonical light and grid permutation. The derivation of the light vector:
//   A sun at azimuth A (clockwise from grid north) lies toward ground direction
//   (east, north) = (sin A, cos A). One unit of ground length toward it moves
//   dx = sin A / px columns and dy = -cos A / py rows (rows grow southward).
//   The major axis (the larger of |dx|, |dy|) becomes v, stepping -1 per ray step; the minor
//   one becomes u, stepping -Lu = -|minor/major|. One v-step covers a ground length
//   g = hypot(major-axis pixel size, Lu * minor-axis pixel size) and the ray rises
//   tan(altitude) * g horizontal units, i.e. s = tan(altitude) * g * scale / z vertical units
//   (heights stay raw, so every Int16/Float32 height stays exact).
#include "core/canonical.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>

#include "hillshadow/error.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hillshadow {

namespace {

void require_positive(double value, const char* what) {
    if (!(std::isfinite(value) && value > 0.0))
        throw UsageError(std::string(what) + " must be a finite number > 0, got " +
                         std::to_string(value));
}

double degrees_to_radians(double deg) { return deg * (std::numbers::pi / 180.0); }

/// sin and cos of an angle in degrees, with exact values on the axes and the diagonals:
/// reducing to [0, 45] degrees first makes cos 90 exactly 0 (not 6e-17) and sin 45 == cos 45.
void sincos_degrees(double deg, double& s, double& c) {
    double r = std::fmod(deg, 360.0);
    if (r < 0) r += 360.0;
    if (r >= 360.0) r = 0.0;  // fmod(-tiny, 360) + 360 rounds to 360
    const int quadrant = int(r / 90.0) % 4;
    double a = r - 90.0 * quadrant;  // [0, 90)
    const bool mirror = a > 45.0;
    if (mirror) a = 90.0 - a;
    double sa = std::sin(degrees_to_radians(a));
    double ca = std::cos(degrees_to_radians(a));
    if (a == 45.0) sa = ca = std::numbers::sqrt2 / 2.0;
    if (mirror) std::swap(sa, ca);
    switch (quadrant) {
        case 0: s = sa; c = ca; break;
        case 1: s = ca; c = -sa; break;
        case 2: s = -sa; c = -ca; break;
        default: s = -ca; c = sa; break;
    }
}

}  // namespace

CanonicalLight canonical_light(const LightParams& p) {
    if (!std::isfinite(p.azimuth_deg)) throw UsageError("azimuth must be a finite number");
    if (!(p.altitude_deg >= -90.0 && p.altitude_deg <= 90.0))
        throw UsageError("altitude must be in [-90, 90] degrees, got " +
                         std::to_string(p.altitude_deg));
    require_positive(p.pixel_size_x, "pixel size x");
    require_positive(p.pixel_size_y, "pixel size y");
    require_positive(p.z_factor, "z factor");
    require_positive(p.scale, "scale");

    double east = 0, north = 0;
    sincos_degrees(p.azimuth_deg, east, north);
    double dx = east / p.pixel_size_x;
    double dy = -north / p.pixel_size_y;
    // Snap components that are zero or equal up to rounding (a few ulps of the larger one).
    const double big = std::max(std::abs(dx), std::abs(dy));
    const double tiny = 8.0 * std::numeric_limits<double>::epsilon() * big;
    if (std::abs(dx) <= tiny) dx = 0.0;
    if (std::abs(dy) <= tiny) dy = 0.0;
    if (std::abs(std::abs(dx) - std::abs(dy)) <= tiny) dx = std::copysign(std::abs(dy), dx);

    CanonicalLight light;
    Octant& o = light.octant;
    o.transpose = std::abs(dx) > std::abs(dy);
    const double major = o.transpose ? dx : dy;
    const double minor = o.transpose ? dy : dx;
    // Toward the light the major coordinate must decrease: flip v when it increases.
    o.flip_v = major > 0.0;
    // The minor coordinate must move by -Lu (Lu >= 0) per step: flip u when it increases.
    o.flip_u = minor > 0.0;
    light.Lu = std::min(1.0, std::abs(minor) / std::abs(major));

    light.below_horizon = p.altitude_deg <= 0.0;
    light.s = light.below_horizon ? 0.0 : canonical_rise(p, canonical_ground_step(p, light), p.altitude_deg);
    return light;
}

double canonical_ground_step(const LightParams& p, const CanonicalLight& light) {
    const double major_size = light.octant.transpose ? p.pixel_size_x : p.pixel_size_y;
    const double minor_size = light.octant.transpose ? p.pixel_size_y : p.pixel_size_x;
    return std::hypot(major_size, light.Lu * minor_size);
}

double canonical_rise(const LightParams& p, double ground_step, double altitude_deg) {
    return std::tan(degrees_to_radians(altitude_deg)) * ground_step * p.scale / p.z_factor;
}

namespace core {

namespace {

constexpr int kTile = 64;

/// Visits the grid tile by tile, so that both the reads and the writes stay within a few
/// cache lines even when the grid is transposed. Within a tile each canonical row segment
/// u in [u0, u1) of row v is contiguous in the canonical grid and an arithmetic progression in
/// the original one: visit(canonical index of (u0, v), original index of (u0, v), original
/// step per u, count).
template <typename F>
void for_each_segment_tiled(int width, int height, const Octant& o, F&& visit) {
    const CanonicalSize c = canonical_size(width, height, o);
    // The original index of canonical (u + 1, v) minus that of (u, v).
    const std::ptrdiff_t along_u = (o.transpose ? std::ptrdiff_t(width) : 1) * (o.flip_u ? -1 : 1);
#pragma omp parallel for schedule(static)
    for (int v0 = 0; v0 < c.N; v0 += kTile) {
        for (int u0 = 0; u0 < c.W; u0 += kTile) {
            const int v1 = std::min(c.N, v0 + kTile), u1 = std::min(c.W, u0 + kTile);
            for (int v = v0; v < v1; ++v) {
                int x, y;
                canonical_to_original(u0, v, width, height, o, x, y);
                visit(std::size_t(v) * c.W + u0, std::ptrdiff_t(y) * width + x, along_u, u1 - u0);
            }
        }
    }
}

/// to[k * to_step] = from[k * from_step] for k < n, one of the steps 1. The steps of the
/// untransposed octants, +1 and -1 on both sides, get loops with a constant step, which the
/// compiler vectorises (a reversed row of a flipped octant included); a transposed octant's
/// step is a row of the grid.
template <typename T>
void copy_segment(const T* from, std::ptrdiff_t from_step, T* to, std::ptrdiff_t to_step, int n) {
    if (from_step == 1 && to_step == 1) {
        std::memcpy(to, from, std::size_t(n) * sizeof(T));
    } else if (from_step == -1 || to_step == -1) {  // the other step is 1
        const T* last = from_step == -1 ? from - (n - 1) : from;
        T* out = to_step == -1 ? to - (n - 1) : to;
        for (int k = 0; k < n; ++k) out[k] = last[n - 1 - k];
    } else {
        for (int k = 0; k < n; ++k) to[k * to_step] = from[k * from_step];
    }
}

}  // namespace

template <typename T>
void to_canonical(const T* src, int width, int height, const Octant& o, T* dst) {
    for_each_segment_tiled(width, height, o, [&](std::size_t ci, std::ptrdiff_t oi, std::ptrdiff_t step, int n) {
        copy_segment(src + oi, step, dst + ci, 1, n);
    });
}

template <typename T>
std::vector<T> to_canonical(const std::vector<T>& src, int width, int height, const Octant& o) {
    std::vector<T> dst(src.size());
    to_canonical(src.data(), width, height, o, dst.data());
    return dst;
}

namespace {

/// The range of some cells, NaN apart, and their count of NaN.
struct RangeAccumulator {
    float lo = INFINITY, hi = -INFINITY;
    std::size_t nan = 0;
    void add(float h) {
        if (h > hi) hi = h;  // NaN compares false
        if (h < lo) lo = h;
        nan += h != h;
    }
#if defined(__SSE2__)
    __m128 vlo = _mm_set1_ps(INFINITY), vhi = _mm_set1_ps(-INFINITY);
    __m128i vnan = _mm_setzero_si128();  ///< NaN per lane (32 bits: one thread would need 16 G cells to wrap)
    void add(__m128 h) {
        vhi = _mm_max_ps(h, vhi);  // h > vhi ? h : vhi, lane by lane: a NaN h keeps vhi
        vlo = _mm_min_ps(h, vlo);
        vnan = _mm_sub_epi32(vnan, _mm_castps_si128(_mm_cmpunord_ps(h, h)));  // a NaN lane's mask is -1
    }
    void fold_vectors() {
        alignas(16) float l[4], h[4];
        alignas(16) std::uint32_t n[4];
        _mm_store_ps(l, vlo);
        _mm_store_ps(h, vhi);
        _mm_store_si128(reinterpret_cast<__m128i*>(n), vnan);
        for (int k = 0; k < 4; ++k) {
            lo = std::min(lo, l[k]);
            hi = std::max(hi, h[k]);
            nan += n[k];
        }
    }
#else
    void fold_vectors() {}
#endif
};

constexpr int kBlock = 16;  ///< cells per side of the transposed copy's blocks: 64-byte rows

/// The kBlock x kBlock block of a transposed octant's copy at original (x0, y0): original
/// rows read and canonical rows written in whole 64-byte runs, through a 1 KB buffer, so that
/// neither side touches a cache line twice. (Writing 16 bytes at a time into rows 8 KB apart,
/// as a 4 x 4 transpose straight into the grid does, evicts partly written lines: the rows
/// of a power-of-two grid all fall into the same few L1 sets.)
void copy_block_transposed(const float* rows, int width, int height, const Octant& o, int x0, int y0, float* dst,
                           RangeAccumulator& range) {
    const CanonicalSize c = canonical_size(width, height, o);
    alignas(64) float t[kBlock][kBlock];  // t[k]: original column x0 + k, rows y0 .. y0 + 15
#if defined(__SSE2__)
    for (int i = 0; i < kBlock; i += 4)
        for (int j = 0; j < kBlock; j += 4) {
            const float* p = rows + std::size_t(i) * width + (x0 + j);
            __m128 r0 = _mm_loadu_ps(p), r1 = _mm_loadu_ps(p + width), r2 = _mm_loadu_ps(p + 2 * std::size_t(width)),
                   r3 = _mm_loadu_ps(p + 3 * std::size_t(width));
            range.add(r0);
            range.add(r1);
            range.add(r2);
            range.add(r3);
            _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
            _mm_store_ps(&t[j][i], r0);
            _mm_store_ps(&t[j + 1][i], r1);
            _mm_store_ps(&t[j + 2][i], r2);
            _mm_store_ps(&t[j + 3][i], r3);
        }
#else
    for (int i = 0; i < kBlock; ++i)
        for (int j = 0; j < kBlock; ++j) {
            const float h = rows[std::size_t(i) * width + (x0 + j)];
            range.add(h);
            t[j][i] = h;
        }
#endif
    for (int k = 0; k < kBlock; ++k) {
        // Original column x0 + k is canonical row v; rows y0 .. y0+15 are u = y0 .. (or, under
        // flip_u, W-1-y0 down to W-16-y0).
        const int v = o.flip_v ? c.N - 1 - (x0 + k) : x0 + k;
        float* row = dst + std::size_t(v) * c.W;
        if (o.flip_u) std::reverse_copy(t[k], t[k] + kBlock, row + (c.W - kBlock - y0));
        else std::memcpy(row + y0, t[k], sizeof t[k]);
    }
}

/// Cells x0 .. width - 1 of original row y (row: its first cell) one by one into a transposed
/// octant's copy: the cells the 16 x 16 blocks leave.
void copy_cells_transposed(const float* row, int x0, int width, int y, int height, const Octant& o, float* dst,
                           RangeAccumulator& range) {
    const CanonicalSize c = canonical_size(width, height, o);
    for (int x = x0; x < width; ++x) {
        int u, v;
        original_to_canonical(x, y, width, height, o, u, v);
        range.add(row[x]);
        dst[std::size_t(v) * c.W + u] = row[x];
    }
}

/// Runs work(range) on every thread of a parallel region (work holds orphaned `omp for
/// nowait` loops that add the cells they visit to the thread's range) and combines the ranges.
template <typename Work>
CellRange range_in_parallel(Work&& work) {
    CellRange result;
#pragma omp parallel
    {
        RangeAccumulator range;
        work(range);
        range.fold_vectors();
#pragma omp critical(hillshadow_canonical_range)
        {
            result.lo = std::min(result.lo, range.lo);
            result.hi = std::max(result.hi, range.hi);
            result.nodata += range.nan;
        }
    }
    return result;
}

/// The n cells from p added to range, four at a time where there is SSE2; reversed, the
/// cells are also copied to out in reverse order (out[n - 1 - i] = p[i]).
template <bool kReversed>
void add_run(const float* p, std::size_t n, RangeAccumulator& range, float* out = nullptr) {
    std::size_t i = 0;
#if defined(__SSE2__)
    for (; i + 4 <= n; i += 4) {
        const __m128 h = _mm_loadu_ps(p + i);
        range.add(h);
        if (kReversed) _mm_storeu_ps(out + (n - 4 - i), _mm_shuffle_ps(h, h, _MM_SHUFFLE(0, 1, 2, 3)));
    }
#endif
    for (; i < n; ++i) {
        range.add(p[i]);
        if (kReversed) out[n - 1 - i] = p[i];
    }
}

}  // namespace

CellRange cell_range(const float* cells, std::size_t n) {
    constexpr std::ptrdiff_t kRun = 4096;
    const std::ptrdiff_t runs = std::ptrdiff_t((n + kRun - 1) / kRun);
    return range_in_parallel([&](RangeAccumulator& range) {
#pragma omp for schedule(static) nowait
        for (std::ptrdiff_t r = 0; r < runs; ++r)
            add_run<false>(cells + r * kRun, std::min<std::size_t>(kRun, n - std::size_t(r * kRun)), range);
    });
}

CellRange to_canonical_rows_reversed(const float* src, int width, int height, const Octant& o, float* dst) {
    return range_in_parallel([&](RangeAccumulator& range) {
#pragma omp for schedule(static) nowait
        for (int v = 0; v < height; ++v) {
            const int y = o.flip_v ? height - 1 - v : v;
            add_run<true>(src + std::size_t(y) * width, std::size_t(width), range, dst + std::size_t(v) * width);
        }
    });
}

CellRange to_canonical_transposed(const float* src, int width, int height, const Octant& o, float* dst) {
    const int full_x = width - width % kBlock, full_y = height - height % kBlock;
    return range_in_parallel([&](RangeAccumulator& range) {
        // Bands of kBlock original columns (canonical rows) per step: each thread writes whole
        // canonical rows' runs.
#pragma omp for schedule(static) nowait
        for (int x0 = 0; x0 < full_x; x0 += kBlock)
            for (int y0 = 0; y0 < full_y; y0 += kBlock)
                copy_block_transposed(src + std::size_t(y0) * width, width, height, o, x0, y0, dst, range);
#pragma omp for schedule(static) nowait
        for (int y = 0; y < height; ++y)  // the cells off the blocks, one by one
            copy_cells_transposed(src + std::size_t(y) * width, y < full_y ? full_x : 0, width, y, height, o, dst, range);
    });
}

CellRange to_canonical_from_bands(int width, int height, const Octant& o, const BandFill& fill, float* dst) {
    const int bands = (height + kBlock - 1) / kBlock, full_x = width - width % kBlock;
    return range_in_parallel([&](RangeAccumulator& range) {
        std::vector<float> band(std::size_t(kBlock) * std::size_t(width));
#pragma omp for schedule(static) nowait
        for (int b = 0; b < bands; ++b) {
            const int y0 = b * kBlock, rows = std::min(kBlock, height - y0);
            fill(y0, rows, band.data());
            if (o.transpose) {
                if (rows == kBlock)
                    for (int x0 = 0; x0 < full_x; x0 += kBlock) copy_block_transposed(band.data(), width, height, o, x0, y0, dst, range);
                for (int i = 0; i < rows; ++i)  // the cells off the blocks, one by one
                    copy_cells_transposed(band.data() + std::size_t(i) * width, rows == kBlock ? full_x : 0, width,
                                          y0 + i, height, o, dst, range);
                continue;
            }
            for (int i = 0; i < rows; ++i) {
                const float* from = band.data() + std::size_t(i) * width;
                float* to = dst + std::size_t(o.flip_v ? height - 1 - (y0 + i) : y0 + i) * std::size_t(width);
                if (o.flip_u) {
                    add_run<true>(from, std::size_t(width), range, to);
                } else {
                    add_run<false>(from, std::size_t(width), range);
                    std::copy_n(from, width, to);
                }
            }
        }
    });
}

namespace {

/// from_canonical's general copy, by row segments.
template <typename T>
void copy_from_canonical(const std::vector<T>& src, std::vector<T>& dst, int width, int height, const Octant& o) {
    for_each_segment_tiled(width, height, o, [&](std::size_t ci, std::ptrdiff_t oi, std::ptrdiff_t step, int n) {
        copy_segment(src.data() + ci, 1, dst.data() + oi, step, n);
    });
}

}  // namespace

template <typename T>
void from_canonical(const std::vector<T>& src, int width, int height, const Octant& o, std::vector<T>& dst) {
    dst.resize(src.size());
    copy_from_canonical(src, dst, width, height, o);
}

template <typename T>
std::vector<T> from_canonical(const std::vector<T>& src, int width, int height, const Octant& o) {
    std::vector<T> dst;
    from_canonical(src, width, height, o, dst);
    return dst;
}

namespace {

/// out[c][r] = block[r * stride + c] for an 8 x 8 block of bytes: SSE2 unpacks where there is
/// SSE2 (every x86-64), one byte at a time elsewhere.
void transpose_8x8(const std::uint8_t* block, std::size_t stride, std::uint8_t out[8][8]) {
#if defined(__SSE2__)
    __m128i r[8];
    for (int i = 0; i < 8; ++i) r[i] = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(block + i * stride));
    // Rows interleaved by bytes, then 16-bit pairs, then 32-bit quads: each 64-bit half of c[k]
    // is one column, rows 0..7.
    const __m128i a0 = _mm_unpacklo_epi8(r[0], r[1]), a1 = _mm_unpacklo_epi8(r[2], r[3]);
    const __m128i a2 = _mm_unpacklo_epi8(r[4], r[5]), a3 = _mm_unpacklo_epi8(r[6], r[7]);
    const __m128i b0 = _mm_unpacklo_epi16(a0, a1), b1 = _mm_unpackhi_epi16(a0, a1);
    const __m128i b2 = _mm_unpacklo_epi16(a2, a3), b3 = _mm_unpackhi_epi16(a2, a3);
    const __m128i c[4] = {_mm_unpacklo_epi32(b0, b2), _mm_unpackhi_epi32(b0, b2), _mm_unpacklo_epi32(b1, b3),
                          _mm_unpackhi_epi32(b1, b3)};
    for (int k = 0; k < 4; ++k) _mm_storeu_si128(reinterpret_cast<__m128i*>(out[2 * k]), c[k]);
#else
    for (int r = 0; r < 8; ++r)
        for (int c = 0; c < 8; ++c) out[c][r] = block[std::size_t(r) * stride + c];
#endif
}

}  // namespace

/// A band's 8 x 8 blocks: canonical rows are original columns, so each block's 8 canonical
/// rows become 8-byte runs of 8 original rows (reversed for flip_v). The cells off the 8-grid
/// at the right and bottom go one by one.
void band_from_canonical(const std::uint8_t* band, int v_begin, int v_end, int width, int height, const Octant& o,
                         std::uint8_t* dst) {
    const CanonicalSize c = canonical_size(width, height, o);
    const int W = c.W, full_u = W - W % 8, full_v = c.N - c.N % 8;
    const auto src = [&](int u, int v) { return band + std::size_t(v - v_begin) * W + u; };
    const auto cell = [&](int u, int v) {
        int x, y;
        canonical_to_original(u, v, width, height, o, x, y);
        dst[std::size_t(y) * width + x] = *src(u, v);
    };
    if (!o.transpose || std::endian::native != std::endian::little) {  // the general mapping
        for (int v = v_begin; v < v_end; ++v)
            for (int u = 0; u < W; ++u) cell(u, v);
        return;
    }
    const int blocks_end = std::min(v_end, full_v);
    for (int u0 = 0; u0 < full_u; u0 += 8)
        for (int v0 = v_begin; v0 + 8 <= blocks_end; v0 += 8) {
            std::uint8_t t[8][8];
            transpose_8x8(src(u0, v0), std::size_t(W), t);
            for (int k = 0; k < 8; ++k) {
                const int y = o.flip_u ? W - 1 - (u0 + k) : u0 + k;
                std::uint64_t run;
                std::memcpy(&run, t[k], 8);
                if (o.flip_v) run = __builtin_bswap64(run);  // little-endian: byte r -> 7 - r
                const int x = o.flip_v ? c.N - 8 - v0 : v0;
                std::memcpy(dst + std::size_t(y) * width + x, &run, 8);
            }
        }
    for (int v = v_begin; v < v_end; ++v)
        for (int u = (v < blocks_end ? full_u : 0); u < W; ++u) cell(u, v);
}

namespace {

/// from_canonical of a transposed octant, by bands of 64 canonical rows per thread: one
/// thread writes each 64-byte run of an original row.
void from_canonical_transposed(const std::uint8_t* src, std::uint8_t* dst, int width, int height, const Octant& o) {
    const CanonicalSize c = canonical_size(width, height, o);
#pragma omp parallel for schedule(static)
    for (int band = 0; band < c.N; band += kTransposeBand)
        band_from_canonical(src + std::size_t(band) * c.W, band, std::min(c.N, band + kTransposeBand), width, height, o,
                            dst);
}

}  // namespace

/// Masks (one byte per cell): the transposed octants by 8 x 8 block transposes.
template <>
void from_canonical(const std::vector<std::uint8_t>& src, int width, int height, const Octant& o,
                    std::vector<std::uint8_t>& dst) {
    dst.resize(src.size());
    if (o.transpose && std::endian::native == std::endian::little)
        from_canonical_transposed(src.data(), dst.data(), width, height, o);
    else
        copy_from_canonical(src, dst, width, height, o);
}

template std::vector<std::uint8_t> to_canonical(const std::vector<std::uint8_t>&, int, int,
                                                const Octant&);
template std::vector<std::uint8_t> from_canonical(const std::vector<std::uint8_t>&, int, int, const Octant&);

}  // namespace core
}  // namespace hillshadow
