// Conversion of native DEM samples to the float32 heights of Dem (see raster.hpp): nodata and
// every non-finite height (NaN, +-Inf, and a Float64 beyond the float range, which would
// become Inf) become a quiet NaN and are counted. The backends are exact only on finite heights. Header-only, because both the libtiff reader in the
// library and the OpenImageIO module (a separate shared object) need the very same rules.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

namespace hillshadow::io {

/// An IEEE 754 binary16 sample (TIFF SampleFormat=IEEEFP, BitsPerSample=16), as stored.
struct Half16 {
    std::uint16_t bits;

    operator float() const {
        const std::uint32_t sign = std::uint32_t(bits & 0x8000u) << 16;
        const std::uint32_t exponent = (bits >> 10) & 0x1fu;
        const std::uint32_t mantissa = bits & 0x3ffu;
        if (exponent == 0) {  // zero or subnormal: mantissa * 2^-24, exact in float
            const float magnitude = float(mantissa) * 0x1p-24f;
            return sign ? -magnitude : magnitude;
        }
        const std::uint32_t out_exponent = exponent == 0x1f ? 0xffu : exponent + 112;  // rebias 15 -> 127
        return std::bit_cast<float>(sign | (out_exponent << 23) | (mantissa << 13));
    }
};

template <class T>
bool equals_nodata(T value, double nodata) {
    // GDAL compares a Float32 band with the nodata value rounded to float.
    if constexpr (std::is_same_v<T, float>) return value == static_cast<float>(nodata);
    else return static_cast<double>(value) == nodata;
}

/// Whether a sample is no height at all: NaN or infinite once converted to float.
template <class T>
bool is_nonfinite_sample(T value) {
    if constexpr (std::is_integral_v<T>) return false;
    else return !std::isfinite(static_cast<float>(value));
}

/// Converts n samples, src[0], src[stride], ..., into out[0..n); returns how many were nodata
/// or not finite. The three loops keep the per-sample work minimal: this runs over every pixel.
template <class T>
std::size_t convert_samples(const T* src, std::size_t stride, std::size_t n,
                            std::optional<double> nodata, float* out) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::size_t invalid = 0;
    if (nodata && !std::isnan(*nodata)) {
        const double value = *nodata;
        for (std::size_t i = 0; i < n; ++i) {
            const T v = src[i * stride];
            const bool bad = is_nonfinite_sample(v) || equals_nodata(v, value);
            out[i] = bad ? nan : static_cast<float>(v);
            invalid += bad;
        }
    } else if constexpr (!std::is_integral_v<T>) {
        for (std::size_t i = 0; i < n; ++i) {
            const float f = static_cast<float>(src[i * stride]);
            const bool bad = !std::isfinite(f);
            out[i] = bad ? nan : f;
            invalid += bad;
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(src[i * stride]);
    }
    return invalid;
}

}  // namespace hillshadow::io
