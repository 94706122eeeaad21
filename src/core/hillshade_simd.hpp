// Plain shading of four adjacent interior pixels at once with SSE2: the same operations as
// shade_plain / shade_plain_same_res (hillshade_formulas.hpp, the reference), lane by lane, so
// the results are bit-identical to them — gdaldem itself uses the packed reciprocal square
// root estimate for the same formula on integer DEMs, and it equals the scalar one lane by
// lane. Only for windows without NaN. Pure, no I/O.
#pragma once

#include "core/hillshade_formulas.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#define HILLSHADOW_HILLSHADE_SIMD 1
#endif

namespace hillshadow::core {

#if defined(HILLSHADOW_HILLSHADE_SIMD)

/// The 3x3 windows of four pixels: rows above, at and below, each pointing at column c - 1.
struct Rows4 {
    const float* up;
    const float* mid;
    const float* down;
};

/// True when a NaN lies in columns c-1 .. c+4 of the three rows (the four windows).
inline bool has_nan4(const Rows4& r) {
    __m128 bad = _mm_setzero_ps();
    for (const float* row : {r.up, r.mid, r.down}) {
        const __m128 lo = _mm_loadu_ps(row), hi = _mm_loadu_ps(row + 2);
        bad = _mm_or_ps(bad, _mm_or_ps(_mm_cmpunord_ps(lo, lo), _mm_cmpunord_ps(hi, hi)));
    }
    return _mm_movemask_ps(bad) != 0;
}

/// Gradient sums in float, as gradient<A> / shade_plain_same_res form them before scaling.
template <ShadingAlgorithm A, bool kSameRes>
inline void gradient_sums4(const Rows4& r, __m128& sx, __m128& sy) {
    const __m128 w0 = _mm_loadu_ps(r.up), w1 = _mm_loadu_ps(r.up + 1), w2 = _mm_loadu_ps(r.up + 2);
    const __m128 w3 = _mm_loadu_ps(r.mid), w5 = _mm_loadu_ps(r.mid + 2);
    const __m128 w6 = _mm_loadu_ps(r.down), w7 = _mm_loadu_ps(r.down + 1), w8 = _mm_loadu_ps(r.down + 2);
    if constexpr (kSameRes) {
        const __m128 six_minus_two = _mm_sub_ps(w6, w2);
        const __m128 three_minus_five = _mm_sub_ps(w3, w5);
        const __m128 one_minus_seven = _mm_sub_ps(w1, w7);
        sx = _mm_sub_ps(w0, w8);
        sy = sx;
        sx = _mm_add_ps(_mm_add_ps(_mm_add_ps(sx, three_minus_five), three_minus_five), six_minus_two);
        sy = _mm_sub_ps(_mm_add_ps(_mm_add_ps(sy, one_minus_seven), one_minus_seven), six_minus_two);
    } else if constexpr (A == ShadingAlgorithm::Horn) {
        const auto sum4 = [](__m128 a, __m128 b, __m128 c) {  // ((a + b) + b) + c
            return _mm_add_ps(_mm_add_ps(_mm_add_ps(a, b), b), c);
        };
        sx = _mm_sub_ps(sum4(w0, w3, w6), sum4(w2, w5, w8));
        sy = _mm_sub_ps(sum4(w6, w7, w8), sum4(w0, w1, w2));
    } else {
        sx = _mm_sub_ps(w3, w5);
        sy = _mm_sub_ps(w7, w1);
    }
}

/// approx_a_div_sqrt_b on two lanes, given the packed float estimate of 1/sqrt(b).
inline __m128d refine_div(__m128d a, __m128d b, __m128d estimate) {
    const __m128d half_b = _mm_mul_pd(b, _mm_set1_pd(0.5));
    const __m128d r = _mm_mul_pd(estimate, _mm_sub_pd(_mm_set1_pd(1.5), _mm_mul_pd(half_b, _mm_mul_pd(estimate, estimate))));
    return _mm_mul_pd(a, r);
}

/// g = v <= 0 ? 1 : 1 + v, on two lanes.
inline __m128d clamp_shade(__m128d v) {
    const __m128d one = _mm_set1_pd(1.0);
    const __m128d unlit = _mm_cmple_pd(v, _mm_setzero_pd());
    return _mm_or_pd(_mm_and_pd(unlit, one), _mm_andnot_pd(unlit, _mm_add_pd(one, v)));
}

/// Plain shading of four pixels; f holds each pixel's shadow factor. Writes four g values.
template <ShadingAlgorithm A, bool kSameRes>
inline void shade_plain4(const Rows4& rows, const ShadeCoefficients& k, const double* f, float* out) {
    __m128 sx, sy;
    gradient_sums4<A, kSameRes>(rows, sx, sy);
    __m128d num[2], den[2];
    for (int h = 0; h < 2; ++h) {
        __m128d x = _mm_cvtps_pd(h ? _mm_movehl_ps(sx, sx) : sx);
        __m128d y = _mm_cvtps_pd(h ? _mm_movehl_ps(sy, sy) : sy);
        if constexpr (!kSameRes) {
            x = _mm_mul_pd(x, _mm_set1_pd(k.inv_ewres));
            y = _mm_mul_pd(y, _mm_set1_pd(k.inv_nsres));
        }
        const __m128d xx_plus_yy = _mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y));
        if constexpr (kSameRes) {
            num[h] = _mm_add_pd(_mm_set1_pd(k.sin_alt_254),
                                _mm_add_pd(_mm_mul_pd(x, _mm_set1_pd(k.sin_term_inv_res)),
                                           _mm_mul_pd(y, _mm_set1_pd(k.cos_term_inv_res))));
            den[h] = _mm_add_pd(_mm_set1_pd(1.0), _mm_mul_pd(_mm_set1_pd(k.square_z_inv_res2), xx_plus_yy));
        } else {
            num[h] = _mm_sub_pd(_mm_set1_pd(k.sin_alt_254),
                                _mm_sub_pd(_mm_mul_pd(y, _mm_set1_pd(k.cos_az_cos_alt_z_254)),
                                           _mm_mul_pd(x, _mm_set1_pd(k.sin_az_cos_alt_z_254))));
            den[h] = _mm_add_pd(_mm_set1_pd(1.0), _mm_mul_pd(_mm_set1_pd(k.square_z), xx_plus_yy));
        }
    }
    const __m128 estimate = _mm_rsqrt_ps(_mm_movelh_ps(_mm_cvtpd_ps(den[0]), _mm_cvtpd_ps(den[1])));
    __m128 g[2];
    for (int h = 0; h < 2; ++h) {
        const __m128d e = _mm_cvtps_pd(h ? _mm_movehl_ps(estimate, estimate) : estimate);
        const __m128d v = _mm_mul_pd(refine_div(num[h], den[h], e), _mm_loadu_pd(f + 2 * h));
        g[h] = _mm_cvtpd_ps(clamp_shade(v));
    }
    _mm_storeu_ps(out, _mm_movelh_ps(g[0], g[1]));
}

#endif  // HILLSHADOW_HILLSHADE_SIMD

}  // namespace hillshadow::core
