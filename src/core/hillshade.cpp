// gdaldem-compatible hillshading (see include/hillshadow/hillshade.hpp): parameter checks,
// the row driver (edges, nodata, cast-shadow factors) and the quantisation to Byte.
#include "hillshadow/hillshade.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "core/hillshade_formulas.hpp"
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
    const std::vector<char>* row_has_nan = nullptr;
};

/// The per-light factors of pixel i: 1 - strength where its mask says kMaskShadow.
inline void shadow_factors(const RowContext& ctx, std::size_t i, double* f) {
    const auto& masks = *ctx.shadows;
    for (std::size_t k = 0; k < masks.size(); ++k)
        f[k] = masks[k][i] == kMaskShadow ? ctx.shadowed_factor : 1.0;
}

/// One output row of gdaldem's float values g (NaN = nodata).
template <ShadeFn Shade, bool kShadows>
void shade_row(const RowContext& ctx, int r, float* g) {
    const HeightGrid& grid = ctx.grid;
    const int W = grid.width, H = grid.height;
    const std::size_t row0 = static_cast<std::size_t>(r) * W;
    double f[4] = {1.0, 1.0, 1.0, 1.0};
    float w[9];
    const bool edges = ctx.compute_edges && W >= 2 && H >= 2;
    const bool edge_row = r == 0 || r == H - 1;
    if (edge_row || W < 3) {
        for (int c = 0; c < W; ++c) {
            g[c] = kNoValue;
            if (!edges) continue;
            edge_window(grid, r, c, w);
            if (!resolve_nodata(w, true)) continue;
            if constexpr (kShadows) shadow_factors(ctx, row0 + c, f);
            g[c] = Shade(w, ctx.k, f);
        }
        return;
    }
    // Left and right columns.
    for (int c : {0, W - 1}) {
        g[c] = kNoValue;
        if (!edges) continue;
        edge_window(grid, r, c, w);
        if (!resolve_nodata(w, true)) continue;
        if constexpr (kShadows) shadow_factors(ctx, row0 + c, f);
        g[c] = Shade(w, ctx.k, f);
    }
    const auto& nan_rows = *ctx.row_has_nan;
    const bool clean = !nan_rows[r - 1] && !nan_rows[r] && !nan_rows[r + 1];
    for (int c = 1; c < W - 1; ++c) {
        interior_window(grid, r, c, w);
        if (!clean && !resolve_nodata(w, ctx.compute_edges)) {
            g[c] = kNoValue;
            continue;
        }
        if constexpr (kShadows) shadow_factors(ctx, row0 + c, f);
        g[c] = Shade(w, ctx.k, f);
    }
}

using RowFn = void (*)(const RowContext&, int, float*);

template <ShadeFn Shade>
RowFn row_fn(bool shadows) {
    return shadows ? &shade_row<Shade, true> : &shade_row<Shade, false>;
}

template <ShadingAlgorithm A>
RowFn row_fn_for_alg(const HillshadeParams& p, const ShadeCoefficients& k, bool shadows) {
    switch (p.mode) {
        case ShadingMode::Combined: return row_fn<&shade_combined<A>>(shadows);
        case ShadingMode::Multidirectional: return row_fn<&shade_multidirectional<A>>(shadows);
        case ShadingMode::Igor: return row_fn<&shade_igor<A>>(shadows);
        case ShadingMode::Plain: break;
    }
    // gdaldem picks its unscaled variant for Horn with square pixels only.
    if (A == ShadingAlgorithm::Horn && k.same_res) return row_fn<&shade_plain_same_res>(shadows);
    return row_fn<&shade_plain<A>>(shadows);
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

std::vector<char> rows_with_nan(const HeightGrid& g) {
    std::vector<char> out(static_cast<std::size_t>(g.height), 0);
#pragma omp parallel for schedule(static)
    for (int r = 0; r < g.height; ++r) {
        const float* row = g.row(r);
        bool any = false;
        for (int c = 0; c < g.width; ++c) any |= std::isnan(row[c]);
        out[static_cast<std::size_t>(r)] = any;
    }
    return out;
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
    const std::vector<char> nan_rows = rows_with_nan(ctx.grid);
    ctx.row_has_nan = &nan_rows;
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
    if (std::isnan(g)) return 0;
    float v = g + 0.5f;
    v = v < 0.0f ? 0.0f : (v > 255.0f ? 255.0f : v);
    return static_cast<std::uint8_t>(v);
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
        std::uint8_t* dst = out.data() + static_cast<std::size_t>(r) * width;
        for (int c = 0; c < width; ++c) dst[c] = core::gdal_byte(g[c]);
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
