// The real Earth's beam (cpu/earth_beam.hpp).
#include "cpu/earth_beam.hpp"

#include <algorithm>
#include <limits>

#include "hillshadow/irradiance.hpp"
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

void block_normal(const std::vector<float>& heights, int width, int height, const EarthFrame& f,
                  const LightParams& ground, int col, int row, double out[3]) {
    LightParams g = ground;
    g.pixel_size_x = f.block_pixel_x;
    g.pixel_size_y = f.block_pixel_y;
    sun::SurfaceNormal(heights, width, height, g).at(row, col, out);
}

EarthBeam::EarthBeam(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                     const PixelWindow& target, const std::vector<EarthFrame>& frames, const SeriesProducts& products)
    : heights_(heights), width_(width), grid_x0_(grid_x0), grid_y0_(grid_y0), target_(target), products_(products),
      normals_(3 * target.pixel_count()) {
    lowest_m_ = std::numeric_limits<double>::infinity();
    highest_m_ = -lowest_m_;
    for (const EarthFrame& f : frames) {
        LightParams ground = products.ground;
        ground.pixel_size_x = f.block_pixel_x;
        ground.pixel_size_y = f.block_pixel_y;
        const sun::SurfaceNormal normal(heights, width, height, ground);
        const PixelWindow block{f.block.x0 - grid_x0, f.block.y0 - grid_y0, f.block.width, f.block.height};
#pragma omp parallel for schedule(static)
        for (int r = 0; r < block.height; ++r)
            for (int c = 0; c < block.width; ++c) {
                const std::size_t i = std::size_t(block.y0 + r - target.y0) * target.width + (block.x0 + c - target.x0);
                normal.at(block.y0 + r, block.x0 + c, normals_.data() + 3 * i);
            }
    }
    for (int r = 0; r < target.height; ++r)
        for (int c = 0; c < target.width; ++c) {
            const double z = double(heights[std::size_t(target.y0 + r) * width + target.x0 + c]) * products.metres_per_height_unit;
            if (z == z) lowest_m_ = std::min(lowest_m_, z), highest_m_ = std::max(highest_m_, z);
        }
}

void EarthBeam::add(const SeriesSample& s, const std::vector<std::uint8_t>& mask, SeriesResult& r) const {
    if (!(lowest_m_ <= highest_m_)) return;  // no valid pixel
    const bool incidence = !r.normal_sum.empty();
    for (const EarthFrame& f : s.frames) {
        const BeamEnergy energy(s, f, products_, lowest_m_, highest_m_);
        if (!energy.any()) continue;
        double sun[3];
        sun_vector(f.light.azimuth_deg, f.light.altitude_deg, sun);
        const PixelWindow block{f.block.x0 - grid_x0_, f.block.y0 - grid_y0_, f.block.width, f.block.height};
#pragma omp parallel for schedule(static)
        for (int row = 0; row < block.height; ++row)
            for (int c = 0; c < block.width; ++c) {
                const std::size_t i = std::size_t(block.y0 + row - target_.y0) * target_.width + (block.x0 + c - target_.x0);
                if (mask[i] != kMaskLit) continue;
                const double z = double(heights_[std::size_t(block.y0 + row) * width_ + block.x0 + c]) *
                                 products_.metres_per_height_unit;
                const double e = energy.at(z);
                const double* n = normals_.data() + 3 * i;
                const double cos_theta = n[0] * sun[0] + n[1] * sun[1] + n[2] * sun[2];
                r.beam_sum[i] += e * (cos_theta > 0 ? cos_theta : 0.0);
                if (incidence) r.normal_sum[i] += e;
            }
    }
}

}  // namespace hillshadow::cpu
