#include "cpu/cpu_backend.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/canonical.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::cpu {

namespace {

/// Beams per task of the fused Pass0/Pass1 sweep: their segments on one line are contiguous,
/// so one task reads three short runs of each row instead of walking diagonals.
constexpr int kBeamsPerTask = core::kMaxBlock;
constexpr int kRowsPerChunk = 8;

/// Runs row(v) for every canonical row in parallel, reporting progress from thread 0.
template <typename RowFn>
void for_each_row(int N, int threads, const Progress& progress, RowFn&& row) {
    std::atomic<int> done{0};
#pragma omp parallel for num_threads(threads) schedule(dynamic, kRowsPerChunk)
    for (int v = 0; v < N; ++v) {
        row(v);
        const int finished = done.fetch_add(1, std::memory_order_relaxed) + 1;
        if (progress && omp_get_thread_num() == 0) progress(double(finished) / N);
    }
    if (progress) progress(1.0);
}

template <typename PixelFn>
std::vector<std::uint8_t> query_grid(const core::CanonicalGrid& g, int threads,
                                     const Progress& progress, std::size_t* samples,
                                     PixelFn&& shadowed) {
    std::vector<std::uint8_t> mask(g.h.size());  // every element is written below
    std::atomic<std::size_t> total{0};
    for_each_row(g.N, resolve_threads(threads), progress, [&](int v) {
        std::size_t count = 0;
        const float* row = g.row(v);
        std::uint8_t* out = mask.data() + std::size_t(v) * g.W;
        for (int u = 0; u < g.W; ++u) {
            if (std::isnan(row[u])) {
                out[u] = kMaskNodata;
                continue;
            }
            const core::QueryPoint P{double(u), double(v), double(row[u])};
            out[u] = shadowed(P, samples ? &count : nullptr) ? kMaskShadow : kMaskLit;
        }
        if (samples) total.fetch_add(count, std::memory_order_relaxed);
    });
    if (samples) *samples = total.load();
    return mask;
}

}  // namespace

int resolve_threads(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

core::CanonicalGrid make_canonical_grid(const std::vector<float>& heights, int width, int height,
                                        const Octant& octant) {
    core::CanonicalGrid g;
    const core::CanonicalSize size = core::canonical_size(width, height, octant);
    g.W = size.W;
    g.N = size.N;
    g.h = core::to_canonical(heights, width, height, octant);
    for (float h : g.h)
        if (h > g.max_height) g.max_height = h;  // NaN compares false
    return g;
}

core::SMap build_smap(const core::CanonicalGrid& g, const core::RayLight& light,
                      core::LinkKind kind, Pass1 pass1, int threads) {
    core::SMap smap;
    rebuild_smap(smap, g, light, kind, pass1, threads);
    return smap;
}

void rebuild_smap(core::SMap& smap, const core::CanonicalGrid& g, const core::RayLight& light,
                  core::LinkKind kind, Pass1 pass1, int threads) {
    smap.geo = core::make_geometry(g, light);
    smap.kind = kind;
    const core::SMapGeometry& geo = smap.geo;
    smap.next.assign(std::size_t(geo.stride) * geo.N, core::kNoLink);
    const int nthreads = resolve_threads(threads);

    if (pass1 == Pass1::Sweep) {
        const int first = geo.min_beam(), last = geo.max_beam();
        const int tasks = (last - first + kBeamsPerTask) / kBeamsPerTask;
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 1)
        for (int task = 0; task < tasks; ++task) {
            const int begin = first + task * kBeamsPerTask;
            core::build_links_for_beams(g, smap, begin, std::min(last + 1, begin + kBeamsPerTask));
        }
        return;
    }
    // The paper's way: Pass0 into a colour texture, then log2(N) doubling steps.
    std::vector<std::uint8_t> colour(smap.next.size());
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, kRowsPerChunk)
    for (int v = 0; v < geo.N; ++v) core::classify_line(g, geo, v, colour.data() + std::size_t(v) * geo.stride);
    for (int dist = 1; dist < geo.N; dist *= 2) {
#pragma omp parallel for num_threads(nthreads) schedule(static)
        for (int v = 0; v < geo.N; ++v) core::doubling_step_line(geo, colour.data(), dist, v, smap.next.data());
    }
}

std::vector<std::uint8_t> query_grid_smap(const core::SMap& smap, const core::CanonicalGrid& g,
                                          int threads, const Progress& progress,
                                          std::size_t* samples) {
    return query_grid(g, threads, progress, samples, [&](const core::QueryPoint& P, std::size_t* n) {
        return core::smap_is_shadowed(smap, g, P, /*grid_point=*/true, n);
    });
}

std::vector<std::uint8_t> query_grid_brute(const core::CanonicalGrid& g, const core::RayLight& light,
                                           int threads, const Progress& progress,
                                           std::size_t* samples) {
    return query_grid(g, threads, progress, samples, [&](const core::QueryPoint& P, std::size_t* n) {
        return core::brute_is_shadowed(g, light, P, /*early_exit=*/true, n);
    });
}

}  // namespace hillshadow::cpu
