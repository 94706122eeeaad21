// The sky's sums of a series (cpu/sky_sums.hpp).
#include "cpu/sky_sums.hpp"

#include <cmath>
#include <limits>

#include "hillshadow/error.hpp"
#include "hillshadow/tiles.hpp"

namespace hillshadow::cpu {

SkyTerms sky_terms(const SeriesProducts& p, const SeriesSample& s, double altitude_deg, double height_m) {
    if (!(altitude_deg > 0) || !(s.weight_hours > 0)) return {};
    const SkyIrradiance sky = p.sky_at(s, altitude_deg, height_m);
    const double extra = extraterrestrial_normal(day_of_year_utc(s.unix_seconds), p.solar_constant_wm2);
    const DiffuseTerms t = diffuse_terms(p.diffuse_model, sky, altitude_deg, extra);
    const double w = s.weight_hours;
    return {t.isotropic * w, t.horizon * w, sky.ghi * w, t.circumsolar * w};
}

SkySums::SkySums(const SeriesProducts& p, const std::vector<float>& heights, int width, const PixelWindow& target,
                 int grid_x0, int grid_y0)
    : products_(p), heights_(heights), width_(width), target_(target), grid_x0_(grid_x0), grid_y0_(grid_y0) {
    if (!p.sky_at || !p.sky) throw Error("the sky's products need the sky's irradiance and the surface's sky view");
    const std::size_t n = target.pixel_count();
    if (p.sky->sky_view.size() != n || p.sky->horizon_band.size() != n ||
        (p.sky->albedo.size() != 1 && p.sky->albedo.size() != n))
        throw Error("the sky view, horizon band or albedo does not match the target");
    lowest_m_ = std::numeric_limits<double>::infinity();
    highest_m_ = -lowest_m_;
    for (std::size_t i = 0; i < n; ++i) {
        const double z = height_m(i);
        if (z == z) lowest_m_ = std::min(lowest_m_, z), highest_m_ = std::max(highest_m_, z);
    }
}

double SkySums::height_m(std::size_t i) const {
    const std::size_t r = i / std::size_t(target_.width), c = i % std::size_t(target_.width);
    return double(heights_[(target_.y0 + r) * std::size_t(width_) + target_.x0 + c]) * products_.metres_per_height_unit;
}

const SkyTable* SkySums::add(const SeriesSample& s, double altitude_deg, const PixelWindow* block) {
    if (!(altitude_deg > 0) || !(s.weight_hours > 0) || !(lowest_m_ <= highest_m_)) return nullptr;
    // The sample's terms at every node (BeamEnergy's nodes), or at one height.
    const bool by_height = products_.sky_varies_with_height && block;
    sample_ = SkyTable{by_height ? std::floor(lowest_m_) : 0.0, {}, {}, {}, {}};
    const double last = by_height ? std::ceil(highest_m_) + 1.0 : 0.0;
    for (double node = sample_.first_m; node <= last; node += 1.0) {
        const SkyTerms t = sky_terms(products_, s, altitude_deg, by_height ? node : std::nan(""));
        sample_.isotropic.push_back(t.isotropic);
        sample_.horizon.push_back(t.horizon);
        sample_.ghi.push_back(t.ghi);
        sample_.circumsolar.push_back(t.circumsolar);
    }
    const PixelWindow in_target = block ? PixelWindow{block->x0 - grid_x0_ - target_.x0, block->y0 - grid_y0_ - target_.y0,
                                                      block->width, block->height}
                                        : PixelWindow{0, 0, target_.width, target_.height};
    Block& b = blocks_[{in_target.x0, in_target.y0}];
    if (b.sums.isotropic.empty()) {
        b.block = in_target;
        b.sums = SkyTable{sample_.first_m, std::vector<double>(sample_.isotropic.size(), 0.0),
                          std::vector<double>(sample_.isotropic.size(), 0.0),
                          std::vector<double>(sample_.isotropic.size(), 0.0), {}};
    }
    for (std::size_t j = 0; j < sample_.isotropic.size(); ++j) {
        b.sums.isotropic[j] += sample_.isotropic[j];
        b.sums.horizon[j] += sample_.horizon[j];
        b.sums.ghi[j] += sample_.ghi[j];
    }
    return &sample_;
}

void SkySums::finish(SeriesResult& r) const {
    const std::size_t n = target_.pixel_count();
    r.reflected_sum.assign(n, 0.0);
    const SkySurface& sky = *products_.sky;
    const bool one_albedo = sky.albedo.size() == 1;
    const PixelWindow whole{0, 0, target_.width, target_.height};
    for (const auto& [origin, b] : blocks_) {
        const PixelWindow w = window_intersection(b.block, whole);
        const SkyTable& t = b.sums;
#pragma omp parallel for schedule(static)
        for (int row = w.y0; row < w.y0 + w.height; ++row)
            for (int col = w.x0; col < w.x0 + w.width; ++col) {
                const std::size_t i = std::size_t(row) * std::size_t(target_.width) + std::size_t(col);
                const double z = height_m(i);
                if (!(z == z)) continue;  // nodata: NaN later
                const double v = sky.sky_view[i], albedo = one_albedo ? sky.albedo[0] : sky.albedo[i];
                r.diffuse_sum[i] += v * SkyTable::at(t.isotropic, t.first_m, z) +
                                    double(sky.horizon_band[i]) * SkyTable::at(t.horizon, t.first_m, z);
                r.reflected_sum[i] = albedo * (1.0 - v) * SkyTable::at(t.ghi, t.first_m, z);
            }
    }
}

}  // namespace hillshadow::cpu
