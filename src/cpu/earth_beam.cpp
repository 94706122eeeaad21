// The real Earth's beam (cpu/earth_beam.hpp).
#include "cpu/earth_beam.hpp"

#include <algorithm>
#include <limits>

#include "hillshadow/irradiance.hpp"
#include "cpu/sky_sums.hpp"
#include "sun/surface_normal.hpp"

namespace hillshadow::cpu {

namespace {

/// The DNI energy of a sample at a node (whole metres): 0 with the frame's sun down.
double node_energy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double node_m) {
    if (f.canonical.below_horizon || !(f.light.altitude_deg > 0)) return 0.0;
    return p.dni_at(s, f.light.altitude_deg, node_m) * s.weight_hours;
}

}  // namespace

BeamEnergy::BeamEnergy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double lowest_m,
                       double highest_m)
    : first_(std::floor(lowest_m)) {
    const double last = std::ceil(highest_m) + 1.0;
    for (double node = first_; node <= last; node += 1.0) {
        table_.push_back(node_energy(s, f, p, node));
        any_ = any_ || table_.back() > 0;
    }
}

double beam_energy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double height_m) {
    const double node = std::floor(height_m);
    const double a = node_energy(s, f, p, node), b = node_energy(s, f, p, node + 1.0);
    return a + (height_m - node) * (b - a);
}

LightParams block_ground(const LightParams& ground, const EarthFrame& f) {
    LightParams g = ground;
    g.pixel_size_x = f.block_pixel_x;
    g.pixel_size_y = f.block_pixel_y;
    return g;
}

const EarthFrame* frame_holding(const std::vector<EarthFrame>& frames, int col, int row) {
    for (const EarthFrame& f : frames)
        if (f.block.contains({col, row, 1, 1})) return &f;
    return nullptr;
}

void block_normal(const std::vector<float>& heights, int width, int height, const EarthFrame& f,
                  const LightParams& ground, int col, int row, double out[3]) {
    sun::SurfaceNormal(heights, width, height, block_ground(ground, f)).at(row, col, out);
}

EarthBeam::EarthBeam(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                     const PixelWindow& target, const std::vector<EarthFrame>& frames, const SeriesProducts& products)
    : grid_x0_(grid_x0), grid_y0_(grid_y0), target_(target), products_(products) {
    const std::size_t n = target.pixel_count();
    east_.resize(n), north_.resize(n), up_.resize(n), weight_.assign(n, 0.0), node_.assign(n, 0);
    lowest_m_ = std::numeric_limits<double>::infinity();
    highest_m_ = -lowest_m_;
    for (const EarthFrame& f : frames) {
        const sun::SurfaceNormal normal(heights, width, height, block_ground(products.ground, f));
        const PixelWindow block{f.block.x0 - grid_x0, f.block.y0 - grid_y0, f.block.width, f.block.height};
#pragma omp parallel for schedule(static)
        for (int r = 0; r < block.height; ++r)
            for (int c = 0; c < block.width; ++c) {
                const std::size_t i = std::size_t(block.y0 + r - target.y0) * target.width + (block.x0 + c - target.x0);
                double v[3];
                normal.at(block.y0 + r, block.x0 + c, v);
                east_[i] = v[0], north_[i] = v[1], up_[i] = v[2];
            }
    }
    const auto metres = [&](std::size_t i) {
        const std::size_t r = i / std::size_t(target.width), c = i % std::size_t(target.width);
        return double(heights[(target.y0 + r) * std::size_t(width) + target.x0 + c]) * products.metres_per_height_unit;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const double z = metres(i);
        if (z == z) lowest_m_ = std::min(lowest_m_, z), highest_m_ = std::max(highest_m_, z);
    }
    // BeamEnergy::at(z): node floor(z), weight z - node, its table from floor(lowest_m).
    for (std::size_t i = 0; i < n; ++i) {
        const double z = metres(i);
        if (!(z == z)) continue;
        const double node = std::floor(z);
        node_[i] = std::int32_t(node - std::floor(lowest_m_));
        weight_[i] = z - node;
    }
}

void EarthBeam::add(const SeriesSample& s, const std::vector<std::uint8_t>& mask, SeriesResult& r, SkySums* sky) const {
    if (!(lowest_m_ <= highest_m_)) return;  // no valid pixel
    const bool incidence = !r.normal_sum.empty();
    for (const EarthFrame& f : s.frames) {
        const BeamEnergy energy(s, f, products_, lowest_m_, highest_m_);
        const bool sun_up = !f.canonical.below_horizon && f.light.altitude_deg > 0;
        const SkyTable* circumsolar = sky && sun_up ? sky->add(s, f.light.altitude_deg, &f.block) : nullptr;
        if (!energy.any() && !circumsolar) continue;
        double sun[3];
        sun_vector(f.light.azimuth_deg, f.light.altitude_deg, sun);
        const double* t = energy.nodes();
        const PixelWindow block{f.block.x0 - grid_x0_, f.block.y0 - grid_y0_, f.block.width, f.block.height};
#pragma omp parallel for schedule(static)
        for (int row = 0; row < block.height; ++row) {
            const std::size_t first = std::size_t(block.y0 + row - target_.y0) * target_.width + (block.x0 - target_.x0);
            // Without a branch (the loop runs on vectors): a pixel not lit adds e * 0 = +0, which
            // leaves its sums as they are (they start at +0; e is finite at every node).
            double* beam = r.beam_sum.data();
            for (std::size_t i = first; i < first + std::size_t(block.width); ++i) {
                const std::int32_t j = node_[i];
                const double lit = mask[i] == kMaskLit ? 1.0 : 0.0;
                const double e = (t[j] + weight_[i] * (t[j + 1] - t[j])) * lit;  // BeamEnergy::at
                const double cos_theta = east_[i] * sun[0] + north_[i] * sun[1] + up_[i] * sun[2];
                beam[i] += e * (cos_theta > 0 ? cos_theta : 0.0);
            }
            if (circumsolar) {
                // The circumsolar table at the pixel's height: the beam's nodes and weights (the
                // sky's nodes start at the same floor of the lowest height), or its one value.
                const std::vector<double>& c = circumsolar->circumsolar;
                double* circ = r.diffuse_sum.data();
                for (std::size_t i = first; i < first + std::size_t(block.width); ++i) {
                    const double cos_theta = east_[i] * sun[0] + north_[i] * sun[1] + up_[i] * sun[2];
                    if (mask[i] != kMaskLit || !(cos_theta > 0)) continue;
                    const std::size_t j = std::size_t(node_[i]);
                    const double k = c.size() == 1 ? c[0] : c[j] + weight_[i] * (c[j + 1] - c[j]);
                    circ[i] += k * cos_theta;
                }
            }
            if (incidence)
                for (std::size_t i = first; i < first + std::size_t(block.width); ++i)
                    if (mask[i] == kMaskLit) r.normal_sum[i] += t[node_[i]] + weight_[i] * (t[node_[i] + 1] - t[node_[i]]);
        }
    }
}

}  // namespace hillshadow::cpu
