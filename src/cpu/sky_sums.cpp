// The sky's sums of a series (cpu/sky_sums.hpp).
#include "cpu/sky_sums.hpp"

#include <cmath>

#include "hillshadow/error.hpp"
#include "hillshadow/tiles.hpp"

namespace hillshadow::cpu {

SkySums::SkySums(const SeriesProducts& p, const PixelWindow& target, int grid_x0, int grid_y0)
    : products_(p), target_(target), grid_x0_(grid_x0), grid_y0_(grid_y0) {
    if (!p.sky_at || !p.sky) throw Error("the sky's products need the sky's irradiance and the surface's sky view");
    const std::size_t n = target.pixel_count();
    if (p.sky->sky_view.size() != n || p.sky->horizon_band.size() != n ||
        (p.sky->albedo.size() != 1 && p.sky->albedo.size() != n))
        throw Error("the sky view, horizon band or albedo does not match the target");
}

double add_sky_sample(const SeriesProducts& p, const SeriesSample& s, double altitude_deg, SkyScalars& b) {
    if (!(altitude_deg > 0) || !(s.weight_hours > 0)) return 0.0;
    const SkyIrradiance sky = p.sky_at(s, altitude_deg);
    const double extra = extraterrestrial_normal(day_of_year_utc(s.unix_seconds), p.solar_constant_wm2);
    const DiffuseTerms t = diffuse_terms(p.diffuse_model, sky, altitude_deg, extra);
    b.isotropic += t.isotropic * s.weight_hours;
    b.horizon += t.horizon * s.weight_hours;
    b.ghi += sky.ghi * s.weight_hours;
    return t.circumsolar * s.weight_hours;
}

double SkySums::add(const SeriesSample& s, double altitude_deg, const PixelWindow* block) {
    if (!(altitude_deg > 0) || !(s.weight_hours > 0)) return 0.0;
    const PixelWindow in_target = block ? PixelWindow{block->x0 - grid_x0_ - target_.x0, block->y0 - grid_y0_ - target_.y0,
                                                      block->width, block->height}
                                        : PixelWindow{0, 0, target_.width, target_.height};
    Scalars& b = blocks_[{in_target.x0, in_target.y0}];
    b.block = in_target;
    return add_sky_sample(products_, s, altitude_deg, b.sums);
}

void SkySums::finish(SeriesResult& r) const {
    const std::size_t n = target_.pixel_count();
    r.reflected_sum.assign(n, 0.0);
    const SkySurface& sky = *products_.sky;
    const bool one_albedo = sky.albedo.size() == 1;
    const PixelWindow whole{0, 0, target_.width, target_.height};
    for (const auto& [origin, b] : blocks_) {
        const PixelWindow w = window_intersection(b.block, whole);
#pragma omp parallel for schedule(static)
        for (int row = w.y0; row < w.y0 + w.height; ++row)
            for (int col = w.x0; col < w.x0 + w.width; ++col) {
                const std::size_t i = std::size_t(row) * std::size_t(target_.width) + std::size_t(col);
                const double v = sky.sky_view[i], albedo = one_albedo ? sky.albedo[0] : sky.albedo[i];
                r.diffuse_sum[i] = diffuse_total(r.diffuse_sum[i], b.sums, v, sky.horizon_band[i]);
                r.reflected_sum[i] = reflected_total(b.sums, v, albedo);
            }
    }
}

}  // namespace hillshadow::cpu
