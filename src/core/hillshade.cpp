// gdaldem-compatible hillshading (see include/hillshadow/hillshade.hpp): parameter checks,
// the row driver (edges, nodata, cast-shadow factors) and the quantisation to Byte.
#include "hillshadow/hillshade.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "core/hillshade_formulas.hpp"
#include "core/hillshade_simd.hpp"
#include "core/hillshade_window.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow {
namespace core {

ShadeCoefficients shade_coefficients(const HillshadeParams& p) {
    ShadeCoefficients k;
    const double alt = p.altitude_deg * kDegToRad;
    k.inv_ewres = 1.0 / p.ewres;
    k.inv_nsres = 1.0 / p.nsres;
    k.sin_alt = std::sin(alt);
    k.az_rad = p.azimuth_deg * kDegToRad;
    // gdaldem 3.6 folds -s into the z factor (later versions fold it into the resolution,
    // which rounds differently).
    k.z_scaled = p.z_factor / ((p.alg == ShadingAlgorithm::ZevenbergenThorne ? 2 : 8) * p.scale);
    const double cos_alt_z = std::cos(alt) * k.z_scaled;
    k.cos_az_cos_alt_z = std::cos(k.az_rad) * cos_alt_z;
    k.sin_az_cos_alt_z = std::sin(k.az_rad) * cos_alt_z;
    k.square_z = k.z_scaled * k.z_scaled;
    k.sin_alt_254 = 254.0 * k.sin_alt;
    k.cos_az_cos_alt_z_254 = 254.0 * k.cos_az_cos_alt_z;
    k.sin_az_cos_alt_z_254 = 254.0 * k.sin_az_cos_alt_z;
    k.same_res = p.ewres == -p.nsres;
    if (k.same_res) {
        k.square_z_inv_res2 = k.square_z * k.inv_ewres * k.inv_ewres;
        k.cos_term_inv_res = k.cos_az_cos_alt_z_254 * -k.inv_ewres;
        k.sin_term_inv_res = k.sin_az_cos_alt_z_254 * k.inv_ewres;
    }
    k.sin_alt_127 = 127.0 * std::sin(alt);
    k.cos_alt_z_127 = 127.0 * cos_alt_z;
    k.cos225_cos_alt_z_127 = 127.0 * std::cos(225 * kDegToRad) * cos_alt_z;
    return k;
}

namespace {

using ShadeFn = float (*)(const float*, const ShadeCoefficients&, const double*);

constexpr float kNoValue = std::numeric_limits<float>::quiet_NaN();

struct RowContext {
    HeightGrid grid;
    ShadeCoefficients k;
    bool compute_edges = false;
    const std::vector<const std::uint8_t*>* shadows = nullptr;  // empty: no cast shadows
    double shadowed_factor = 1.0;                                // 1 - strength
};

/// The per-light factors of pixel i: 1 - strength where its mask says kMaskShadow.
inline void shadow_factors(const RowContext& ctx, std::size_t i, double* f) {
    const auto& masks = *ctx.shadows;
    for (std::size_t k = 0; k < masks.size(); ++k)
        f[k] = masks[k][i] == kMaskShadow ? ctx.shadowed_factor : 1.0;
}

/// A per-pixel formula as a kernel without a four-pixel path.
template <ShadeFn Shade>
struct ScalarKernel {
    static constexpr bool kFour = false;
    static float one(const float* w, const ShadeCoefficients& k, const double* f) { return Shade(w, k, f); }
};

/// Plain shading, with the SSE2 four-pixel path where the target has it.
template <ShadingAlgorithm A, bool kSameRes>
struct PlainKernel {
#if defined(HILLSHADOW_HILLSHADE_SIMD)
    static constexpr bool kFour = true;
#else
    static constexpr bool kFour = false;
#endif
    static float one(const float* w, const ShadeCoefficients& k, const double* f) {
        if constexpr (kSameRes) return shade_plain_same_res(w, k, f);
        else return shade_plain<A>(w, k, f);
    }
#if defined(HILLSHADOW_HILLSHADE_SIMD)
    static void four(const Rows4& rows, const ShadeCoefficients& k, const double* f, float* out) {
        shade_plain4<A, kSameRes>(rows, k, f, out);
    }
#endif
};

/// g of interior pixel (r, c), NaN when gdaldem's nodata rule applies (checked unless clean).
template <class Kernel, bool kShadows>
inline float interior_pixel(const RowContext& ctx, int r, int c, bool clean) {
    float w[9];
    double f[4] = {1.0, 1.0, 1.0, 1.0};
    interior_window(ctx.grid, r, c, w);
    if (!clean && !resolve_nodata(w, ctx.compute_edges)) return kNoValue;
    if constexpr (kShadows) shadow_factors(ctx, static_cast<std::size_t>(r) * ctx.grid.width + c, f);
    return Kernel::one(w, ctx.k, f);
}

/// g of edge pixel (r, c): nodata unless compute_edges, then gdaldem's completed window.
template <class Kernel, bool kShadows>
inline float edge_pixel(const RowContext& ctx, int r, int c) {
    const HeightGrid& grid = ctx.grid;
    if (!ctx.compute_edges || grid.width < 2 || grid.height < 2) return kNoValue;
    float w[9];
    double f[4] = {1.0, 1.0, 1.0, 1.0};
    edge_window(grid, r, c, w);
    if (!resolve_nodata(w, true)) return kNoValue;
    if constexpr (kShadows) shadow_factors(ctx, static_cast<std::size_t>(r) * grid.width + c, f);
    return Kernel::one(w, ctx.k, f);
}

/// Columns [1, W - 1) of interior row r, four at a time where the kernel can, and returns the
/// first column left for the scalar loop. Groups whose windows hold a NaN go pixel by pixel.
template <class Kernel, bool kShadows>
int interior_four(const RowContext& ctx, int r, bool clean, float* g) {
    int c = 1;
#if defined(HILLSHADOW_HILLSHADE_SIMD)
    if constexpr (Kernel::kFour) {
        const HeightGrid& grid = ctx.grid;
        const std::size_t row0 = static_cast<std::size_t>(r) * grid.width;
        for (; c + 4 <= grid.width - 1; c += 4) {
            const Rows4 rows{grid.row(r - 1) + c - 1, grid.row(r) + c - 1, grid.row(r + 1) + c - 1};
            if (!clean && has_nan4(rows)) {
                for (int j = 0; j < 4; ++j) g[c + j] = interior_pixel<Kernel, kShadows>(ctx, r, c + j, false);
                continue;
            }
            double f[4] = {1.0, 1.0, 1.0, 1.0};
            if constexpr (kShadows)
                for (int j = 0; j < 4; ++j)
                    f[j] = (*ctx.shadows)[0][row0 + c + j] == kMaskShadow ? ctx.shadowed_factor : 1.0;
            Kernel::four(rows, ctx.k, f, g + c);
        }
    }
#endif
    (void)ctx, (void)r, (void)clean, (void)g;
    return c;
}

/// One output row of gdaldem's float values g (NaN = nodata).
template <class Kernel, bool kShadows>
void shade_row(const RowContext& ctx, int r, float* g) {
    const int W = ctx.grid.width, H = ctx.grid.height;
    if (r == 0 || r == H - 1 || W < 3) {
        for (int c = 0; c < W; ++c) g[c] = edge_pixel<Kernel, kShadows>(ctx, r, c);
        return;
    }
    g[0] = edge_pixel<Kernel, kShadows>(ctx, r, 0);
    g[W - 1] = edge_pixel<Kernel, kShadows>(ctx, r, W - 1);
    // Rows without NaN (the common case) skip the per-window nodata checks.
    const bool clean = !has_nan(ctx.grid.row(r - 1), W) && !has_nan(ctx.grid.row(r), W) &&
                       !has_nan(ctx.grid.row(r + 1), W);
    for (int c = interior_four<Kernel, kShadows>(ctx, r, clean, g); c < W - 1; ++c)
        g[c] = interior_pixel<Kernel, kShadows>(ctx, r, c, clean);
}

using RowFn = void (*)(const RowContext&, int, float*);

template <class Kernel>
RowFn row_fn(bool shadows) {
    return shadows ? &shade_row<Kernel, true> : &shade_row<Kernel, false>;
}

template <ShadingAlgorithm A>
RowFn row_fn_for_alg(const HillshadeParams& p, const ShadeCoefficients& k, bool shadows) {
    switch (p.mode) {
        case ShadingMode::Combined: return row_fn<ScalarKernel<&shade_combined<A>>>(shadows);
        case ShadingMode::Multidirectional: return row_fn<ScalarKernel<&shade_multidirectional<A>>>(shadows);
        case ShadingMode::Igor: return row_fn<ScalarKernel<&shade_igor<A>>>(shadows);
        case ShadingMode::Plain: break;
    }
    // gdaldem picks its unscaled variant for Horn with square pixels only.
    if (A == ShadingAlgorithm::Horn && k.same_res) return row_fn<PlainKernel<A, true>>(shadows);
    return row_fn<PlainKernel<A, false>>(shadows);
}

void check_inputs(const std::vector<float>& heights, int width, int height, const HillshadeParams& p,
                  const std::vector<const std::uint8_t*>& shadows, double strength) {
    const auto finite_nonzero = [](double v) { return std::isfinite(v) && v != 0.0; };
    if (!finite_nonzero(p.ewres) || !finite_nonzero(p.nsres))
        throw UsageError("hillshade: pixel size must be finite and non-zero");
    if (!finite_nonzero(p.scale)) throw UsageError("hillshade: scale must be finite and non-zero");
    if (!std::isfinite(p.z_factor) || !std::isfinite(p.azimuth_deg) || !std::isfinite(p.altitude_deg))
        throw UsageError("hillshade: z factor, azimuth and altitude must be finite");
    if (!(strength >= 0.0 && strength <= 1.0))
        throw UsageError("hillshade: shadow strength must be in [0, 1]");
    if (width < 0 || height < 0 ||
        heights.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw Error("hillshade: height grid is not width x height");
    if (!shadows.empty() && shadows.size() != shading_lights(p).size())
        throw Error("hillshade: expected " + std::to_string(shading_lights(p).size()) +
                    " shadow masks, got " + std::to_string(shadows.size()));
    for (const auto* m : shadows)
        if (m == nullptr) throw Error("hillshade: null shadow mask");
}

/// Runs the row function over the grid and hands each finished row of g values to store(r, g).
template <class Store>
void shade_grid(const std::vector<float>& heights, int width, int height, const HillshadeParams& p,
                const std::vector<const std::uint8_t*>& shadows, double strength, Store store) {
    check_inputs(heights, width, height, p, shadows, strength);
    RowContext ctx;
    ctx.grid = HeightGrid{heights.data(), width, height};
    ctx.k = shade_coefficients(p);
    ctx.compute_edges = p.compute_edges;
    ctx.shadows = &shadows;
    ctx.shadowed_factor = 1.0 - strength;
    const bool with_shadows = !shadows.empty() && strength > 0.0;
    const RowFn row = p.alg == ShadingAlgorithm::Horn
                          ? row_fn_for_alg<ShadingAlgorithm::Horn>(p, ctx.k, with_shadows)
                          : row_fn_for_alg<ShadingAlgorithm::ZevenbergenThorne>(p, ctx.k, with_shadows);
#pragma omp parallel
    {
        std::vector<float> g(static_cast<std::size_t>(width));
#pragma omp for schedule(static)
        for (int r = 0; r < height; ++r) {
            row(ctx, r, g.data());
            store(r, g.data());
        }
    }
}

/// gdaldem's Float32 -> Byte conversion (GDALCopyWords): round half up in float, clamp to
/// 0..255, NaN -> 0 (which is also the nodata value).
inline std::uint8_t gdal_byte(float g) {
    float v = g + 0.5f;
    v = v > 0.0f ? v : 0.0f;  // also NaN -> 0
    v = v < 255.0f ? v : 255.0f;
    return static_cast<std::uint8_t>(static_cast<int>(v));
}

/// gdal_byte over a row, sixteen values at a time where SSE2 is available.
void quantise_row(const float* g, int n, std::uint8_t* out) {
    int c = 0;
#if defined(__SSE2__)
    const __m128 half = _mm_set1_ps(0.5f), zero = _mm_setzero_ps(), top = _mm_set1_ps(255.0f);
    const auto lanes = [&](const float* p) {  // max(NaN, 0) is 0: maxps returns its second operand
        const __m128 v = _mm_min_ps(_mm_max_ps(_mm_add_ps(_mm_loadu_ps(p), half), zero), top);
        return _mm_cvttps_epi32(v);
    };
    for (; c + 16 <= n; c += 16) {
        const __m128i lo = _mm_packs_epi32(lanes(g + c), lanes(g + c + 4));
        const __m128i hi = _mm_packs_epi32(lanes(g + c + 8), lanes(g + c + 12));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c), _mm_packus_epi16(lo, hi));
    }
#endif
    for (; c < n; ++c) out[c] = gdal_byte(g[c]);
}

}  // namespace
}  // namespace core

std::vector<ShadingLight> shading_lights(const HillshadeParams& p) {
    if (p.mode != ShadingMode::Multidirectional) return {{p.azimuth_deg, p.altitude_deg, 1.0}};
    std::vector<ShadingLight> lights;
    for (double az : {225.0, 270.0, 315.0, 360.0}) lights.push_back({az, p.altitude_deg, 0.25});
    return lights;
}

std::vector<std::uint8_t> hillshade_byte(const std::vector<float>& heights, int width, int height,
                                         const HillshadeParams& params,
                                         const std::vector<const std::uint8_t*>& shadows,
                                         double shadow_strength) {
    std::vector<std::uint8_t> out(heights.size());
    core::shade_grid(heights, width, height, params, shadows, shadow_strength, [&](int r, const float* g) {
        core::quantise_row(g, width, out.data() + static_cast<std::size_t>(r) * width);
    });
    return out;
}

std::vector<float> hillshade_float(const std::vector<float>& heights, int width, int height,
                                   const HillshadeParams& params,
                                   const std::vector<const std::uint8_t*>& shadows,
                                   double shadow_strength) {
    std::vector<float> out(heights.size());
    // Igor writes 255 * shadowness; every other mode 1 + 254 * shading.
    const bool igor = params.mode == ShadingMode::Igor;
    const float offset = igor ? 0.0f : 1.0f, range = igor ? 255.0f : 254.0f;
    core::shade_grid(heights, width, height, params, shadows, shadow_strength, [&](int r, const float* g) {
        float* dst = out.data() + static_cast<std::size_t>(r) * width;
        for (int c = 0; c < width; ++c) dst[c] = (g[c] - offset) / range;  // NaN stays NaN
    });
    return out;
}

}  // namespace hillshadow
