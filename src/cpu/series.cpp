// run_series: one ShadowEngine for the whole day; hours and clock times accumulated per
// sample, beam and incidence per batch of samples.
#include "hillshadow/series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "hillshadow/error.hpp"
#include "hillshadow/irradiance.hpp"
#include "core/buffer.hpp"
#include "core/smap.hpp"
#include "cpu/earth_beam.hpp"
#include "cpu/sky_sums.hpp"
#include "sun/surface_normal.hpp"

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
/// mask on its own. The batch's masks cost kBeamBatch bytes per pixel; 16 instead of 8 was
/// within noise (+7.0% against +8.2% of a day's series on 2048^2, 2-core Xeon) for 8 more
/// bytes per pixel.
constexpr int kBeamBatch = 8;

/// The pixels are worked by chunks that stay in L1 with their normals and sums.
constexpr std::ptrdiff_t kChunk = 256;

/// The target's surface normals (sun/surface_normal.hpp) laid out for the beam loop: by chunks
/// of kChunk pixels, each chunk its pixels' east, then north, then up components. The loop
/// then reads three contiguous runs, which vectorise, where three doubles per pixel took
/// shuffles. Written whole before it is read, by the threads that later read the same chunks
/// (the same static schedule over the same chunks).
class ChunkedNormals {
public:
    ChunkedNormals(const std::vector<float>& heights, int width, int height, const PixelWindow& target,
                   const LightParams& ground)
        : pixels_(std::ptrdiff_t(target.pixel_count())), chunks_((pixels_ + kChunk - 1) / kChunk) {
        const sun::SurfaceNormal normal(heights, width, height, ground);
        v_.resize(std::size_t(3 * kChunk * chunks_));
        const std::ptrdiff_t tw = target.width;
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t chunk = 0; chunk < chunks_; ++chunk) {
            double* const x = v_.data() + 3 * kChunk * chunk;
            for (std::ptrdiff_t i = 0; i < count(chunk); ++i) {
                const std::ptrdiff_t p = chunk * kChunk + i;
                double n[3];
                normal.at(target.y0 + int(p / tw), target.x0 + int(p % tw), n);
                x[i] = n[0];
                x[kChunk + i] = n[1];
                x[2 * kChunk + i] = n[2];
            }
        }
    }
    std::ptrdiff_t chunks() const { return chunks_; }
    std::ptrdiff_t count(std::ptrdiff_t chunk) const { return std::min(kChunk, pixels_ - chunk * kChunk); }
    const double* chunk(std::ptrdiff_t c) const { return v_.data() + 3 * kChunk * c; }

private:
    std::ptrdiff_t pixels_, chunks_;
    core::Buffer<double> v_;
};

/// The per-sample constants of one mask of a batch.
struct BatchedSample {
    const std::uint8_t* mask;
    double sun[3];       // unit vector toward the sun (x east, y north, z up)
    double energy;       // dni_wm2 * weight_hours; 0 when the sample brings no beam
    double circumsolar;  // the sky's circumsolar energy per unit max(0, cos theta) (SkySums)
};

BatchedSample batched(const std::vector<std::uint8_t>& mask, const SeriesSample& s, cpu::SkySums* sky) {
    const cpu::SkyTable* table = sky ? sky->add(s, s.altitude_deg) : nullptr;  // one node: a flat frame's
    BatchedSample b{mask.data(), {}, 0.0, table ? table->circumsolar[0] : 0.0};
    if (s.dni_wm2 > 0) b.energy = s.dni_wm2 * s.weight_hours;
    if (b.energy > 0 || b.circumsolar > 0) sun_vector(s.grid_azimuth_deg, s.altitude_deg, b.sun);
    return b;
}

/// Where a batch's sums go: beam_sum always, normal_sum (incidence) and circumsolar (the sky's
/// circumsolar part, SkySums) when their kernels ask for them.
struct BatchSums {
    double* beam;
    double* normal;
    double* circumsolar;
};

/// Adds a batch of masks, in time order, to one chunk's sums (count values from pixel first):
/// lit pixels only, beam and circumsolar only where the surface faces the sun, incidence's
/// weight wherever the sample has DNI (normal_sum, when kIncidence). Samples outside and
/// pixels inside, so that the compiler vectorises across pixels (__restrict: the sums alias
/// nothing else): each pixel's sums still get the same additions in the same order. Without
/// branches (which the lit pattern mispredicts): an unlit sample, or a surface facing away,
/// adds +0.0, which leaves a sum >= +0.0 unchanged.
template <bool kIncidence, bool kCircumsolar>
[[gnu::always_inline]] inline void add_batch_body(const BatchedSample* batch, int samples, std::ptrdiff_t first,
                                                  std::ptrdiff_t count, const double* normals, BatchSums sums) {
    const double *const nx = normals, *const ny = normals + kChunk, *const nz = normals + 2 * kChunk;
    double* __restrict const beam = sums.beam + first;
    double* __restrict const normal = kIncidence ? sums.normal + first : nullptr;
    double* __restrict const circumsolar = kCircumsolar ? sums.circumsolar + first : nullptr;
    for (int k = 0; k < samples; ++k) {
        const BatchedSample& s = batch[k];
        if (!(s.energy > 0) && !(kCircumsolar && s.circumsolar > 0)) continue;  // it would add +0.0 everywhere
        const std::uint8_t* const mask = s.mask + first;
        const double sx = s.sun[0], sy = s.sun[1], sz = s.sun[2], e = s.energy, sc = s.circumsolar;
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            const double lit = double(mask[i] == kMaskLit);  // 1 or +0.0
            const double c = nx[i] * sx + ny[i] * sy + nz[i] * sz;
            const double facing = (c > 0 ? c : 0.0) * lit;  // a select of values, no arithmetic in it
            beam[i] += e * facing;
            if (kIncidence) normal[i] += e * lit;
            if (kCircumsolar) circumsolar[i] += sc * facing;
        }
    }
}

// Compiled for AVX2 and for the portable x86-64 baseline, as Pass0 is (core/smap_classify.cpp),
// chosen by the same switch (core::pass0_uses_avx2, which tests force to the portable one). No
// FMA (-ffp-contract=off): both give the same bits, which Beam.* checks.
using AddBatch = void (*)(const BatchedSample*, int, std::ptrdiff_t, std::ptrdiff_t, const double*, BatchSums);
template <bool kIncidence, bool kCircumsolar>
void add_batch_portable(const BatchedSample* batch, int samples, std::ptrdiff_t first, std::ptrdiff_t count,
                        const double* normals, BatchSums sums) {
    add_batch_body<kIncidence, kCircumsolar>(batch, samples, first, count, normals, sums);
}
#if defined(__x86_64__) || defined(__i386__)
template <bool kIncidence, bool kCircumsolar>
[[gnu::target("avx2")]] void add_batch_avx2(const BatchedSample* batch, int samples, std::ptrdiff_t first,
                                            std::ptrdiff_t count, const double* normals, BatchSums sums) {
    add_batch_body<kIncidence, kCircumsolar>(batch, samples, first, count, normals, sums);
}
#endif
template <bool kIncidence, bool kCircumsolar>
AddBatch add_batch_variant() {
#if defined(__x86_64__) || defined(__i386__)
    if (core::pass0_uses_avx2()) return add_batch_avx2<kIncidence, kCircumsolar>;
#endif
    return add_batch_portable<kIncidence, kCircumsolar>;
}
AddBatch add_batch_kernel(bool incidence, bool circumsolar) {
    if (incidence) return circumsolar ? add_batch_variant<true, true>() : add_batch_variant<true, false>();
    return circumsolar ? add_batch_variant<false, true>() : add_batch_variant<false, false>();
}

/// Adds a batch of masks to the sums, chunk by chunk.
void accumulate_beam(const std::vector<BatchedSample>& batch, const ChunkedNormals& normals, SeriesResult& r) {
    const bool incidence = !r.normal_sum.empty(), circumsolar = !r.diffuse_sum.empty();
    const AddBatch add_batch = add_batch_kernel(incidence, circumsolar);
    const BatchSums sums{r.beam_sum.data(), incidence ? r.normal_sum.data() : nullptr,
                         circumsolar ? r.diffuse_sum.data() : nullptr};
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t chunk = 0; chunk < normals.chunks(); ++chunk)
        add_batch(batch.data(), int(batch.size()), chunk * kChunk, normals.count(chunk), normals.chunk(chunk), sums);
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

std::vector<float> global_of(const std::vector<double>& beam_sum, const std::vector<double>& diffuse_sum,
                             const std::vector<double>& reflected_sum) {
    std::vector<float> out(beam_sum.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(beam_sum[i] + diffuse_sum[i] + reflected_sum[i]);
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
    // The sky's circumsolar part is shadowed like the beam: it rides the beam's loops.
    const bool sky = products.any_sky();
    const bool beam = products.beam || products.incidence || sky;
    // The real Earth's samples carry frames: each pixel's sun and DNI are its frame's (EarthBeam).
    const bool earth_beam = beam && !samples.empty() && !samples.front().frames.empty();
    std::optional<ChunkedNormals> normals;
    std::optional<cpu::EarthBeam> earth_sums;
    if (beam) {
        if (earth_beam)
            earth_sums.emplace(heights, width, height, samples.front().grid_x0, samples.front().grid_y0, target,
                               samples.front().frames, products);
        else
            normals.emplace(heights, width, height, target, products.ground);
        r.beam_sum.assign(n, 0.0);
        if (products.incidence) r.normal_sum.assign(n, 0.0);
    }
    std::optional<cpu::SkySums> sky_sums;
    if (sky) {
        sky_sums.emplace(products, heights, width, target, samples.empty() ? 0 : samples.front().grid_x0,
                         samples.empty() ? 0 : samples.front().grid_y0);
        r.diffuse_sum.assign(n, 0.0);
    }
    ShadowOptions quiet = options;
    quiet.progress = nullptr;  // progress is per sample here
    // Built when a sample first needs one: the flat model's engine (which may open a Vulkan
    // device), or the real Earth's for samples with frames.
    std::unique_ptr<ShadowEngine> engine;
    std::unique_ptr<EarthShadowEngine> earth;
    const int total = int(samples.size());
    std::vector<std::vector<std::uint8_t>> masks(beam ? kBeamBatch : 1);
    std::vector<BatchedSample> batch;
    for (int k = 0; k < total; ++k) {
        std::vector<std::uint8_t>& mask = masks[earth_beam ? earth_sums->queued() : batch.size()];
        const SeriesSample& s = samples[k];
        if (!s.frames.empty()) {
            if (!earth) earth = std::make_unique<EarthShadowEngine>(heights, width, height, s.grid_x0, s.grid_y0, quiet);
            earth->compute(s.frames, target, mask);
        } else {
            if (!engine) engine = std::make_unique<ShadowEngine>(heights, width, height, quiet);
            engine->compute(s.light, target, mask);
        }
        if (on_mask) on_mask(k, mask);
        accumulate_hours(mask, samples[k], r);
        cpu::SkySums* const sky_of_sample = sky_sums ? &*sky_sums : nullptr;
        if (earth_beam) earth_sums->queue(s, mask, sky_of_sample);
        if (earth_beam && (earth_sums->queued() == masks.size() || k + 1 == total)) earth_sums->flush(r);
        if (beam && !earth_beam) batch.push_back(batched(mask, samples[k], sky_of_sample));
        if (beam && !earth_beam && (batch.size() == masks.size() || k + 1 == total)) {
            accumulate_beam(batch, *normals, r);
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
    if (sky) {
        sky_sums->finish(r);
        if (products.diffuse) r.diffuse.assign(r.diffuse_sum.begin(), r.diffuse_sum.end());
        if (products.reflected) r.reflected.assign(r.reflected_sum.begin(), r.reflected_sum.end());
        if (products.global) r.global = global_of(r.beam_sum, r.diffuse_sum, r.reflected_sum);
        mark_nodata(nodata, r.diffuse);
        mark_nodata(nodata, r.reflected);
        mark_nodata(nodata, r.global);
    }
    return r;
}

}  // namespace hillshadow
