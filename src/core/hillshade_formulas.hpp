// gdaldem 3.6.2's per-pixel hillshade formulas, evaluated with the same floating-point
// operations in the same order, so that the Byte output is bit-identical. Each formula takes a
// completed 3x3 window (no NaN) and returns gdaldem's float value g (see hillshade.hpp), with
// the cast-shadow factors f[k] = 1 - strength (shadowed) or 1 (lit) of each light; a factor of
// exactly 1 leaves every operation as gdaldem does it. Bit-exactness also needs the compiler
// to keep every multiply and add separate (no FMA contraction), as the project's flags ensure.
// Pure, no I/O.
#pragma once

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "hillshadow/hillshade.hpp"

namespace hillshadow::core {

inline constexpr double kDegToRad = M_PI / 180.0;
inline constexpr double kRadToDeg = 180.0 / M_PI;

/// a / sqrt(b) as gdaldem computes it on x86-64: the SSE single-precision reciprocal square
/// root estimate refined by one Newton-Raphson step in double. The estimate is the CPU's, so
/// this matches gdaldem run on the same CPU; other targets fall back to the exact quotient.
inline double approx_a_div_sqrt_b(double a, double b) {
#if defined(__SSE2__)
    const double half_b = b * 0.5;
    const __m128 bf = _mm_cvtsd_ss(_mm_setzero_ps(), _mm_set_sd(b));
    double r = static_cast<double>(_mm_cvtss_f32(_mm_rsqrt_ss(bf)));
    r = r * (1.5 - half_b * (r * r));
    return a * r;
#else
    return a / std::sqrt(b);
#endif
}

/// The constants gdaldem precomputes (GDALCreateHillshadeData and its multidirectional twin),
/// in its operation order.
struct ShadeCoefficients {
    double inv_ewres = 0, inv_nsres = 0;
    double z_scaled = 0, square_z = 0;
    double sin_alt = 0, az_rad = 0;
    double cos_az_cos_alt_z = 0, sin_az_cos_alt_z = 0;                  // Combined
    double sin_alt_254 = 0, cos_az_cos_alt_z_254 = 0, sin_az_cos_alt_z_254 = 0;  // Plain
    bool same_res = false;  // ewres == -nsres: gdaldem's unscaled Horn variant
    double square_z_inv_res2 = 0, cos_term_inv_res = 0, sin_term_inv_res = 0;
    double sin_alt_127 = 0, cos_alt_z_127 = 0, cos225_cos_alt_z_127 = 0;  // Multidirectional
};

ShadeCoefficients shade_coefficients(const HillshadeParams& p);

/// The gradient as gdaldem's Gradient<> templates compute it: sums in float (the input type
/// of a Float32 DEM; exact for Int16 heights), scaled in double.
template <ShadingAlgorithm A>
inline void gradient(const float* w, const ShadeCoefficients& k, double& x, double& y) {
    if constexpr (A == ShadingAlgorithm::Horn) {
        x = static_cast<double>((w[0] + w[3] + w[3] + w[6]) - (w[2] + w[5] + w[5] + w[8])) * k.inv_ewres;
        y = static_cast<double>((w[6] + w[7] + w[7] + w[8]) - (w[0] + w[1] + w[1] + w[2])) * k.inv_nsres;
    } else {
        x = static_cast<double>(w[3] - w[5]) * k.inv_ewres;
        y = static_cast<double>(w[7] - w[1]) * k.inv_nsres;
    }
}

/// Plain shading, any resolution.
/// Unoptimised: slope = atan(zs |grad|), aspect = atan2(y, x),
///   cos_i = sin(alt) cos(slope) + cos(alt) sin(slope) cos(az - pi/2 - aspect);
/// with cos(atan t) = 1/sqrt(1+t^2) and sin(aspect) = y/|grad| this is the one-rsqrt form below.
template <ShadingAlgorithm A>
inline float shade_plain(const float* w, const ShadeCoefficients& k, const double* f) {
    double x, y;
    gradient<A>(w, k, x, y);
    const double xx_plus_yy = x * x + y * y;
    const double cang_254 = approx_a_div_sqrt_b(
        k.sin_alt_254 - (y * k.cos_az_cos_alt_z_254 - x * k.sin_az_cos_alt_z_254),
        1 + k.square_z * xx_plus_yy) * f[0];
    return static_cast<float>(cang_254 <= 0.0 ? 1.0 : 1.0 + cang_254);
}

/// Plain Horn shading when ewres == -nsres: gdaldem accumulates the unscaled Horn sums in a
/// different order (float rounding differs for non-integral heights) and folds 1/res into the
/// constants. Same value as shade_plain<Horn> up to rounding.
inline float shade_plain_same_res(const float* w, const ShadeCoefficients& k, const double* f) {
    float acc_x = w[0] - w[8];
    const float six_minus_two = w[6] - w[2];
    float acc_y = acc_x;
    const float three_minus_five = w[3] - w[5];
    const float one_minus_seven = w[1] - w[7];
    acc_x += three_minus_five;
    acc_y += one_minus_seven;
    acc_x += three_minus_five;
    acc_y += one_minus_seven;
    acc_x += six_minus_two;
    acc_y -= six_minus_two;
    const double x = acc_x, y = acc_y;
    const double xx_plus_yy = x * x + y * y;
    const double cang_254 = approx_a_div_sqrt_b(
        k.sin_alt_254 + (x * k.sin_term_inv_res + y * k.cos_term_inv_res),
        1 + k.square_z_inv_res2 * xx_plus_yy) * f[0];
    return static_cast<float>(cang_254 <= 0.0 ? 1.0 : 1.0 + cang_254);
}

/// Combined shading. Unoptimised: c = 1 - (incidence / 90deg) * (slope / 90deg) with
/// incidence = acos(cos_i) and slope = atan(zs |grad|), g = 1 + 254 c (1 where c <= 0).
/// cos_i is the one-rsqrt form of shade_plain, unscaled.
template <ShadingAlgorithm A>
inline float shade_combined(const float* w, const ShadeCoefficients& k, const double* f) {
    static constexpr double kInvSquareOfHalfPi = 1.0 / ((M_PI * M_PI) / 4);
    double x, y;
    gradient<A>(w, k, x, y);
    const double slope = (x * x + y * y) * k.square_z;
    double cos_i = approx_a_div_sqrt_b(
        k.sin_alt - (y * k.cos_az_cos_alt_z - x * k.sin_az_cos_alt_z), 1 + slope);
    if (cos_i > 0) cos_i *= f[0];  // a cast shadow dims direct light only
    const double c = 1 - std::acos(cos_i) * std::atan(std::sqrt(slope)) * kInvSquareOfHalfPi;
    return c <= 0.0 ? 1.0f : static_cast<float>(1.0 + (254.0 * c));
}

/// Multidirectional shading (USGS OF 92-422): four lights at 225, 270, 315, 360 degrees,
/// weighted by sin^2(aspect - azimuth). Unoptimised, per light:
///   n_az = 127 (sin(alt) - (y cos(az) - x sin(az)) zs cos(alt)), clamped at 0, and for
///   225/315/270/360 the cos/sin of az are +-sqrt(1/2) or 0, 1 — hence the shared constants.
template <ShadingAlgorithm A>
inline float shade_multidirectional(const float* w, const ShadeCoefficients& k, const double* f) {
    double x, y;
    gradient<A>(w, k, x, y);
    const double xx = x * x, yy = y * y;
    const double xx_plus_yy = xx + yy;
    if (xx_plus_yy == 0.0) {
        if (f[0] == 1 && f[1] == 1 && f[2] == 1 && f[3] == 1)
            return static_cast<float>(1.0 + k.sin_alt_254);
        return static_cast<float>(1.0 + k.sin_alt_254 * ((f[0] + f[1] + f[2] + f[3]) / 4));
    }
    const auto lit = [](double n) { return n <= 0.0 ? 0.0 : n; };
    const double n225 = lit(k.sin_alt_127 + (x - y) * k.cos225_cos_alt_z_127) * f[0];
    const double n270 = lit(k.sin_alt_127 - x * k.cos_alt_z_127) * f[1];
    const double n315 = lit(k.sin_alt_127 + (x + y) * k.cos225_cos_alt_z_127) * f[2];
    const double n360 = lit(k.sin_alt_127 - y * k.cos_alt_z_127) * f[3];
    const double w225 = 0.5 * xx_plus_yy - x * y;
    const double w315 = xx_plus_yy - w225;
    const double cang_127 = approx_a_div_sqrt_b(
        (w225 * n225 + xx * n270 + w315 * n315 + yy * n360) / xx_plus_yy,
        1 + k.square_z * xx_plus_yy);
    return static_cast<float>(1.0 + cang_127);
}

/// |a - b| reduced to [0, n/2] after both are reduced modulo n (gdaldem's helper).
inline double angle_difference(double a, double b, double n) {
    const auto normalise = [n](double v) {
        v = std::fmod(v, n);
        return v < 0 ? n + v : v;
    };
    double diff = std::abs(normalise(a) - normalise(b));
    if (diff > n / 2) diff = n - diff;
    return diff;
}

/// Igor's shading: darkens steep slopes facing away from the light, never flat ground.
/// Unoptimised: g = 255 (1 - (slope / 90deg) * (1 - angle(downhill, away from light) / 180deg));
/// gdaldem compares the math angle of the downhill direction with 270deg - az.
template <ShadingAlgorithm A>
inline float shade_igor(const float* w, const ShadeCoefficients& k, const double* f) {
    double x, y, aspect;
    gradient<A>(w, k, x, y);
    const double slope_deg = std::atan(std::sqrt(x * x + y * y) * k.z_scaled) * kRadToDeg;
    if constexpr (A == ShadingAlgorithm::Horn) {
        const double dx = (w[2] + w[5] + w[5] + w[8]) - (w[0] + w[3] + w[3] + w[6]);
        const double dy = (w[6] + w[7] + w[7] + w[8]) - (w[0] + w[1] + w[1] + w[2]);
        aspect = std::atan2(dy, -dx);
    } else {
        const double dx = w[5] - w[3];
        const double dy = w[7] - w[1];
        aspect = std::atan2(dy, -dx);
    }
    const double slope_strength = slope_deg / 90;
    const double aspect_diff = angle_difference(aspect, M_PI * 3 / 2 - k.az_rad, M_PI * 2);
    double aspect_strength = 1 - aspect_diff / M_PI;
    if (f[0] != 1) aspect_strength = 1 - f[0] * (1 - aspect_strength);  // dim L = 1 - aspect_s
    return static_cast<float>(255.0 * (1.0 - slope_strength * aspect_strength));
}

}  // namespace hillshadow::core
