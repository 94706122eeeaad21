// run_series: one ShadowEngine for the whole day; hours and clock times accumulated per
// sample, beam and incidence per batch of samples.
#include "hillshadow/series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hillshadow/error.hpp"
#include "hillshadow/irradiance.hpp"

namespace hillshadow {

std::vector<SampleTime> sample_times(double from, double to, double step) {
    if (!(step > 0)) throw UsageError("the step must be > 0");
    if (!(to >= from)) throw UsageError("the window ends before it starts");
    std::vector<SampleTime> out;
    // Integer multiples of the step, so that a long day accumulates no rounding drift.
    const long count = long(std::floor((to - from) / step + 1e-9)) + 1;
    for (long i = 0; i < count; ++i) {
        const double t = from + double(i) * step;
        const double lo = std::max(from, t - step / 2);
        const double hi = i + 1 == count ? to : std::min(to, t + step / 2);
        out.push_back({t, (hi - lo) / 3600.0});
    }
    return out;
}

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Hours, first and last light of one mask. Selects instead of branches, so that the loops
/// vectorise (the lit pattern mispredicted): an unlit pixel adds +0.0 hours, which leaves the
/// sum (>= +0.0) bit for bit unchanged, and keeps its clock times.
void accumulate_hours(const std::vector<std::uint8_t>& mask, const SeriesSample& s, SeriesResult& r) {
    const std::ptrdiff_t n = std::ptrdiff_t(mask.size());
    const float w = float(s.weight_hours), clock = float(s.local_clock_hours);
    const std::uint8_t* const m = mask.data();
    float* const hours = r.sunhours.empty() ? nullptr : r.sunhours.data();
    float* const first = r.firstlight.empty() ? nullptr : r.firstlight.data();
    float* const last = r.lastlight.empty() ? nullptr : r.lastlight.data();
#pragma omp parallel
    {
        if (hours) {
#pragma omp for schedule(static) nowait
            for (std::ptrdiff_t i = 0; i < n; ++i) hours[i] += w * float(m[i] == kMaskLit);
        }
        if (first) {
#pragma omp for schedule(static) nowait
            for (std::ptrdiff_t i = 0; i < n; ++i)  // first[i] != first[i]: NaN, never lit yet
                first[i] = m[i] == kMaskLit && first[i] != first[i] ? clock : first[i];
        }
        if (last) {
#pragma omp for schedule(static) nowait
            for (std::ptrdiff_t i = 0; i < n; ++i) last[i] = m[i] == kMaskLit ? clock : last[i];
        }
    }
}

/// Beam and incidence add up masks in batches: each pixel's normal (24 bytes) and sums (16)
/// are then read and written once per batch instead of once per sample. The sums are still
/// added sample by sample in time order, so the products are bit-identical to adding each
/// mask on its own. The batch's masks cost kBeamBatch bytes per pixel. With the loop below,
/// beam went from +19% to +9% of a day's series on 2048^2 (2-core Xeon).
constexpr int kBeamBatch = 8;

/// The per-sample constants of one mask of a batch.
struct BatchedSample {
    const std::uint8_t* mask;
    double sun[3];  // unit vector toward the sun (x east, y north, z up)
    double energy;  // dni_wm2 * weight_hours; 0 when the sample brings no beam
};

BatchedSample batched(const std::vector<std::uint8_t>& mask, const SeriesSample& s) {
    BatchedSample b{mask.data(), {}, 0.0};
    if (s.dni_wm2 > 0) {
        sun_vector(s.grid_azimuth_deg, s.altitude_deg, b.sun);
        b.energy = s.dni_wm2 * s.weight_hours;
    }
    return b;
}

/// Adds a batch of masks, in time order, to beam_sum and normal_sum: lit pixels only, beam
/// only where the surface faces the sun, incidence's weight wherever the sample has DNI.
/// By chunks of pixels that stay in L1 (their normals and sums), samples outside and pixels
/// inside, so that the compiler vectorises across pixels: each pixel's sums still get the
/// same additions in the same order. Without branches (which the lit pattern mispredicts): an
/// unlit sample, or a surface facing away, adds +0.0, which leaves a sum >= +0.0 unchanged.
void accumulate_beam(const std::vector<BatchedSample>& batch, std::size_t pixels, const std::vector<double>& normals,
                     SeriesResult& r) {
    constexpr std::ptrdiff_t kChunk = 256;
    const std::ptrdiff_t n = std::ptrdiff_t(pixels);
    const bool incidence = !r.normal_sum.empty();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t first = 0; first < n; first += kChunk) {
        const std::ptrdiff_t count = std::min(kChunk, n - first);
        double beam_sum[kChunk], normal_sum[kChunk];
        std::copy_n(r.beam_sum.data() + first, count, beam_sum);
        if (incidence) std::copy_n(r.normal_sum.data() + first, count, normal_sum);
        const double* const nv = normals.data() + 3 * first;
        for (const BatchedSample& s : batch) {
            if (!(s.energy > 0)) continue;  // it would add +0.0 everywhere
            const std::uint8_t* const mask = s.mask + first;
            const double sx = s.sun[0], sy = s.sun[1], sz = s.sun[2], e = s.energy;
            for (std::ptrdiff_t i = 0; i < count; ++i) {
                const double energy = e * double(mask[i] == kMaskLit);  // e or +0.0
                const double c = nv[3 * i] * sx + nv[3 * i + 1] * sy + nv[3 * i + 2] * sz;
                const double facing = c > 0 ? c : 0.0;  // a select of values, no arithmetic in it
                beam_sum[i] += energy * facing;
                normal_sum[i] += energy;
            }
        }
        std::copy_n(beam_sum, count, r.beam_sum.data() + first);
        if (incidence) std::copy_n(normal_sum, count, r.normal_sum.data() + first);
    }
}

void mark_nodata(const std::vector<std::uint8_t>& nodata, std::vector<float>& product) {
    if (product.empty()) return;
    for (std::size_t i = 0; i < nodata.size(); ++i)
        if (nodata[i]) product[i] = kNaN;
}

}  // namespace

std::vector<float> incidence_of(const std::vector<double>& beam_sum, const std::vector<double>& normal_sum) {
    std::vector<float> out(beam_sum.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = normal_sum[i] > 0 ? float(beam_sum[i] / normal_sum[i]) : kNaN;
    return out;
}

SeriesResult run_series(const std::vector<float>& heights, int width, int height, const PixelWindow& target,
                        const std::vector<SeriesSample>& samples, const SeriesProducts& products,
                        const ShadowOptions& options,
                        const std::function<void(int, const std::vector<std::uint8_t>&)>& on_mask,
                        const std::function<void(int, int)>& progress) {
    SeriesResult r;
    const std::size_t n = target.pixel_count();
    if (products.sunhours) r.sunhours.assign(n, 0.0f);
    if (products.firstlight) r.firstlight.assign(n, kNaN);
    if (products.lastlight) r.lastlight.assign(n, kNaN);
    const bool beam = products.beam || products.incidence;
    std::vector<double> normals;
    if (beam) {
        normals = surface_normals(heights, width, height, target, products.ground);
        r.beam_sum.assign(n, 0.0);
        if (products.incidence) r.normal_sum.assign(n, 0.0);
    }
    ShadowOptions quiet = options;
    quiet.progress = nullptr;  // progress is per sample here
    ShadowEngine engine(heights, width, height, quiet);
    const int total = int(samples.size());
    std::vector<std::vector<std::uint8_t>> masks(beam ? kBeamBatch : 1);
    std::vector<BatchedSample> batch;
    for (int k = 0; k < total; ++k) {
        std::vector<std::uint8_t>& mask = masks[batch.size()];
        engine.compute(samples[k].light, target, mask);
        if (on_mask) on_mask(k, mask);
        accumulate_hours(mask, samples[k], r);
        if (beam) batch.push_back(batched(mask, samples[k]));
        if (beam && (batch.size() == masks.size() || k + 1 == total)) {
            accumulate_beam(batch, n, normals, r);
            batch.clear();
        }
        if (progress) progress(k + 1, total);
    }
    std::vector<std::uint8_t> nodata(n);
    for (int row = 0; row < target.height; ++row)
        for (int col = 0; col < target.width; ++col)
            nodata[std::size_t(row) * target.width + col] =
                std::isnan(heights[std::size_t(target.y0 + row) * width + target.x0 + col]);
    mark_nodata(nodata, r.sunhours);
    mark_nodata(nodata, r.firstlight);
    mark_nodata(nodata, r.lastlight);
    if (products.beam) r.beam.assign(r.beam_sum.begin(), r.beam_sum.end());
    if (products.incidence) r.incidence = incidence_of(r.beam_sum, r.normal_sum);
    mark_nodata(nodata, r.beam);
    mark_nodata(nodata, r.incidence);
    return r;
}

}  // namespace hillshadow
