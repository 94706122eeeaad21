// run_series: one ShadowEngine for the whole day, products accumulated in one pass per sample.
#include "hillshadow/series.hpp"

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

/// Hours, first and last light of one mask.
void accumulate_hours(const std::vector<std::uint8_t>& mask, const SeriesSample& s, SeriesResult& r) {
    const std::size_t n = mask.size();
    const float w = float(s.weight_hours), clock = float(s.local_clock_hours);
    const bool hours = !r.sunhours.empty(), first = !r.firstlight.empty(), last = !r.lastlight.empty();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (mask[i] != kMaskLit) continue;
        if (hours) r.sunhours[i] += w;
        if (first && std::isnan(r.firstlight[i])) r.firstlight[i] = clock;
        if (last) r.lastlight[i] = clock;
    }
}

/// Beam and incidence add up masks in batches: each pixel's sums are then read and written
/// once per batch instead of once per sample, and its normal read once per batch. On 2048^2
/// the per-sample pass read 24 bytes of normal and 16 of sums per pixel, ~170 MB a sample,
/// and was memory-bound. The sums are still added sample by sample in time order, so the
/// products are bit-identical to adding each mask on its own. The batch's masks cost
/// kBeamBatch bytes per pixel, less than the 24 of the normals.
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
void accumulate_beam(const std::vector<BatchedSample>& batch, std::size_t pixels, const std::vector<double>& normals,
                     SeriesResult& r) {
    const std::ptrdiff_t n = std::ptrdiff_t(pixels);
    const bool incidence = !r.normal_sum.empty();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::size_t p = std::size_t(i);
        bool lit = false;
        for (const BatchedSample& s : batch) lit |= s.mask[p] == kMaskLit && s.energy > 0;
        if (!lit) continue;  // no sample of the batch brings it beam: its sums stay as they are
        const double* nv = normals.data() + 3 * p;
        double beam_sum = r.beam_sum[p], normal_sum = incidence ? r.normal_sum[p] : 0;
        for (const BatchedSample& s : batch) {
            if (s.mask[p] != kMaskLit || !(s.energy > 0)) continue;
            const double c = nv[0] * s.sun[0] + nv[1] * s.sun[1] + nv[2] * s.sun[2];
            if (c > 0) beam_sum += s.energy * c;
            normal_sum += s.energy;
        }
        r.beam_sum[p] = beam_sum;
        if (incidence) r.normal_sum[p] = normal_sum;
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
