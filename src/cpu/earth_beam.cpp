// The real Earth's beam (cpu/earth_beam.hpp).
#include "cpu/earth_beam.hpp"

#include <algorithm>
#include <limits>

#include "hillshadow/irradiance.hpp"
#include "core/smap.hpp"
#include "cpu/sky_sums.hpp"
#include "sun/surface_normal.hpp"

namespace hillshadow::cpu {

double node_energy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double node_m) {
    if (f.canonical.below_horizon || !(f.light.altitude_deg > 0)) return 0.0;
    return p.dni_at(s, f.light.altitude_deg, node_m) * s.weight_hours;
}

BeamEnergy::BeamEnergy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double lowest_m,
                       double highest_m)
    : first_(std::floor(lowest_m)) {
    const double last = std::ceil(highest_m) + 1.0;
    for (double node = first_; node <= last; node += 1.0) {
        table_.push_back(node_energy(s, f, p, node));
        any_ = any_ || table_.back() > 0;
    }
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
    : target_(target), products_(products) {
    const std::size_t n = target.pixel_count();
    east_.resize(n), north_.resize(n), up_.resize(n), weight_.resize(n), node_.resize(n);
    lowest_m_ = std::numeric_limits<double>::infinity();
    highest_m_ = -lowest_m_;
    for (const EarthFrame& f : frames) {
        const sun::SurfaceNormal normal(heights, width, height, block_ground(products.ground, f));
        const PixelWindow block{f.block.x0 - grid_x0, f.block.y0 - grid_y0, f.block.width, f.block.height};
        blocks_.push_back(block);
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
    // BeamEnergy::at(z): node floor(z), weight z - node, its table from floor(lowest_m); a
    // nodata pixel gets node 0 and weight 0 (its mask is never lit).
    const double first_node = std::floor(lowest_m_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(n); ++k) {
        const std::size_t i = std::size_t(k);
        const double z = metres(i);
        const double node = std::floor(z);
        node_[i] = z == z ? std::int32_t(node - first_node) : 0;
        weight_[i] = z == z ? z - node : 0.0;
    }
}

void EarthBeam::queue(const SeriesSample& s, const std::vector<std::uint8_t>& mask, SkySums* sky) {
    if (!(lowest_m_ <= highest_m_)) return;  // no valid pixel
    Queued q{mask.data(), std::vector<FrameTerms>(s.frames.size())};
    for (std::size_t fi = 0; fi < s.frames.size(); ++fi) {
        const EarthFrame& f = s.frames[fi];
        const BeamEnergy energy(s, f, products_, lowest_m_, highest_m_);
        const bool sun_up = !f.canonical.below_horizon && f.light.altitude_deg > 0;
        const SkyTable* circumsolar = sky && sun_up ? sky->add(s, f.light.altitude_deg, &f.block) : nullptr;
        FrameTerms& t = q.frames[fi];
        if (!energy.any() && !circumsolar) continue;
        t.energy.assign(energy.nodes(), energy.nodes() + energy.size());
        if (circumsolar) t.circumsolar = circumsolar->circumsolar;
        sun_vector(f.light.azimuth_deg, f.light.altitude_deg, t.sun);
    }
    batch_.push_back(std::move(q));
}

namespace {

/// What a row's loop reads per pixel: its normal, node and weight, its mask, and the sum it
/// adds to.
struct BeamRow {
    const double *east, *north, *up, *weight;
    const std::int32_t* node;
    const std::uint8_t* mask;
    double* sum;
};

/// A row's sums of a table's value at the pixel's height (BeamEnergy::at's interpolation, or
/// the table's one value when kSingle) times max(0, cos theta) where lit: the beam with the
/// DNI energies, the sky's circumsolar part with its table. Without a branch (the loop runs
/// on vectors, AVX2 gathering the nodes where the CPU has it): elsewhere it adds the table's
/// value times 0, a zero, which leaves a sum as it is (sums start at +0 and only grow; the
/// tables are finite). No FMA (-ffp-contract=off): both builds give the same bits.
template <bool kSingle>
[[gnu::always_inline]] inline void add_row_body(const BeamRow& row, std::size_t count, const double* __restrict t,
                                                const double sun[3]) {
    const double *__restrict east = row.east, *__restrict north = row.north, *__restrict up = row.up;
    const double* __restrict weight = row.weight;
    const std::int32_t* __restrict node = row.node;
    const std::uint8_t* __restrict mask = row.mask;
    double* __restrict sum = row.sum;
    const double sx = sun[0], sy = sun[1], sz = sun[2];
    for (std::size_t i = 0; i < count; ++i) {
        const double lit = mask[i] == kMaskLit ? 1.0 : 0.0;
        const double cos_theta = east[i] * sx + north[i] * sy + up[i] * sz;
        const std::int32_t j = kSingle ? 0 : node[i];
        const double value = kSingle ? t[0] : t[j] + weight[i] * (t[j + 1] - t[j]);
        sum[i] += value * ((cos_theta > 0 ? cos_theta : 0.0) * lit);
    }
}
template <bool kSingle>
void add_row_portable(const BeamRow& row, std::size_t count, const double* t, const double sun[3]) {
    add_row_body<kSingle>(row, count, t, sun);
}
template <bool kSingle>
#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("avx2")]]
#endif
void add_row_avx2(const BeamRow& row, std::size_t count, const double* t, const double sun[3]) {
    add_row_body<kSingle>(row, count, t, sun);
}

/// add_row_body's machine code as the SMap's pass 0 chooses it, for a table of nodes or of one
/// value.
using AddRow = void (*)(const BeamRow&, std::size_t, const double*, const double*);
AddRow row_kernel(bool single) {
    if (core::pass0_uses_avx2()) return single ? add_row_avx2<true> : add_row_avx2<false>;
    return single ? add_row_portable<true> : add_row_portable<false>;
}

}  // namespace

void EarthBeam::add_row(const FrameTerms& terms, const std::uint8_t* mask, std::size_t first, std::size_t count,
                        SeriesResult& r) const {
    const double* t = terms.energy.data();
    const double* sun = terms.sun;
    BeamRow row{east_.data() + first, north_.data() + first, up_.data() + first, weight_.data() + first,
                node_.data() + first, mask + first,      r.beam_sum.data() + first};
    row_kernel(false)(row, count, t, sun);
    if (!terms.circumsolar.empty()) {
        // The circumsolar table at the pixel's height: the beam's nodes and weights (the
        // sky's nodes start at the same floor of the lowest height), or its one value.
        row.sum = r.diffuse_sum.data() + first;
        row_kernel(terms.circumsolar.size() == 1)(row, count, terms.circumsolar.data(), sun);
    }
    if (!r.normal_sum.empty())
        for (std::size_t i = first; i < first + count; ++i)
            if (mask[i] == kMaskLit) r.normal_sum[i] += t[node_[i]] + weight_[i] * (t[node_[i] + 1] - t[node_[i]]);
}

void EarthBeam::flush(SeriesResult& r) {
    for (std::size_t fi = 0; fi < blocks_.size(); ++fi) {
        const PixelWindow& block = blocks_[fi];
#pragma omp parallel for schedule(static)
        for (int row = 0; row < block.height; ++row) {
            const std::size_t first = std::size_t(block.y0 + row - target_.y0) * target_.width + (block.x0 - target_.x0);
            for (const Queued& q : batch_)  // time order, as the samples came
                if (fi < q.frames.size() && !q.frames[fi].energy.empty())
                    add_row(q.frames[fi], q.mask, first, std::size_t(block.width), r);
        }
    }
    batch_.clear();
}

}  // namespace hillshadow::cpu
