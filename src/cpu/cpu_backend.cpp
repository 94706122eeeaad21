#include "cpu/cpu_backend.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/canonical.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::cpu {

namespace {

/// Beams per task of the fused Pass0/Pass1 sweep: their segments on one line are contiguous,
/// so one task reads three runs of each row instead of walking diagonals. Each line brings a
/// row the task has not read yet (8 KB away in a 2048-wide grid, so no hardware prefetcher
/// follows), and a wider task reads more of it at once: 512 beams built a 2048^2 SMap in 45 ms
/// where 64 took 50 (2 threads). Narrower when that would leave fewer than 4 tasks a thread.
int beams_per_task(int beams, int threads) {
    constexpr int kWidest = 512;
    const int fair = beams / (4 * std::max(1, threads));
    return std::clamp(fair - fair % core::kMaxBlock, core::kMaxBlock, kWidest);
}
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

/// The mask of rect, one row at a time in parallel: row(v, out, count) writes canonical row
/// v's rect.W states to out and adds the samples it tested to *count (count is null when
/// samples are not wanted). A reversed row is turned round where it lies, still in cache; a
/// transposed layout takes bands of rows, each queried into a buffer of the thread and
/// written out as columns while in cache.
template <typename RowFn>
void query_rows(const CanonicalRect& rect, int threads, const Progress& progress, std::size_t* samples,
                const MaskRows& mask, RowFn&& row) {
    std::atomic<std::size_t> total{0};
    const auto query = [&](int r, std::uint8_t* out) {
        std::size_t count = 0;
        row(rect.v0 + r, out, samples ? &count : nullptr);
        if (samples) total.fetch_add(count, std::memory_order_relaxed);
    };
    if (!mask.transposed) {
        for_each_row(rect.N, resolve_threads(threads), progress, [&](int r) {
            std::uint8_t* const out = mask.first + std::ptrdiff_t(r) * mask.step;
            query(r, out);
            if (mask.reversed) std::reverse(out, out + rect.W);
        });
    } else {
        const Octant& o = *mask.transposed;
        // The window whose canonical image rect is: its columns are rect's rows.
        const int window_width = rect.N, window_height = rect.W;
        const int bands = (rect.N + core::kTransposeBand - 1) / core::kTransposeBand;
        std::atomic<int> done{0};
#pragma omp parallel num_threads(resolve_threads(threads))
        {
            std::vector<std::uint8_t> band(std::size_t(core::kTransposeBand) * std::size_t(rect.W));
#pragma omp for schedule(dynamic, 1)
            for (int b = 0; b < bands; ++b) {
                const int first = b * core::kTransposeBand, end = std::min(rect.N, first + core::kTransposeBand);
                for (int r = first; r < end; ++r) query(r, band.data() + std::size_t(r - first) * rect.W);
                core::band_from_canonical(band.data(), first, end, window_width, window_height, o, mask.first);
                const int finished = done.fetch_add(end - first, std::memory_order_relaxed) + (end - first);
                if (progress && omp_get_thread_num() == 0) progress(double(finished) / rect.N);
            }
        }
        if (progress) progress(1.0);
    }
    if (samples) *samples = total.load();
}

/// query_rows with a per-pixel test shadowed(P, count) of the grid points at their heights.
template <typename PixelFn>
void query_grid(const core::CanonicalGrid& g, const CanonicalRect& rect, int threads, const Progress& progress,
                std::size_t* samples, double above_ground, const MaskRows& mask, PixelFn&& shadowed) {
    query_rows(rect, threads, progress, samples, mask, [&](int v, std::uint8_t* out, std::size_t* count) {
        const float* row = g.row(v);
        for (int i = 0; i < rect.W; ++i) {
            const int u = rect.u0 + i;
            if (std::isnan(row[u])) {
                out[i] = kMaskNodata;
                continue;
            }
            const core::QueryPoint P{double(u), double(v), double(row[u]) + above_ground};
            out[i] = shadowed(P, count) ? kMaskShadow : kMaskLit;
        }
    });
}

/// query_rows with the SMap's row kernel.
void query_rows_smap(const core::SMap& smap, const core::CanonicalGrid& g, const CanonicalRect& rect, int threads,
                     const Progress& progress, std::size_t* samples, double above_ground,
                     const MaskRows& mask) {
    query_rows(rect, threads, progress, samples, mask, [&](int v, std::uint8_t* out, std::size_t* count) {
        core::smap_query_row(smap, g, v, rect.u0, rect.u0 + rect.W, above_ground, out, count);
    });
}

}  // namespace

namespace {

/// More threads than a few per core only cost memory and start-up, and thousands can fail to
/// start at all (libgomp then aborts the process): capped at 4 per core.
int capped(int threads) { return std::min(threads, 4 * std::max(1, omp_get_num_procs())); }

}  // namespace

int resolve_threads(int threads) { return threads > 0 ? capped(threads) : omp_get_max_threads(); }

MaskRows canonical_rows(const CanonicalRect& rect, std::vector<std::uint8_t>& out) {
    out.resize(std::size_t(rect.W) * std::size_t(rect.N));
    return {out.data(), std::ptrdiff_t(rect.W), false};
}

MaskRows original_rows(const CanonicalRect& rect, const Octant& o, std::vector<std::uint8_t>& out) {
    out.resize(std::size_t(rect.W) * std::size_t(rect.N));
    if (o.transpose) return {out.data(), 0, false, &o};
    // Canonical row r is the window's row r, or N - 1 - r under flip_v (canonical_to_original).
    const std::ptrdiff_t W = rect.W;
    if (o.flip_v) return {out.data() + (rect.N - 1) * W, -W, o.flip_u};
    return {out.data(), W, o.flip_u};
}

CanonicalRect canonical_rect(int x0, int y0, int w, int h, int width, int height, const Octant& o) {
    // The canonical images of two opposite corners span the rectangle.
    int ua, va, ub, vb;
    core::original_to_canonical(x0, y0, width, height, o, ua, va);
    core::original_to_canonical(x0 + w - 1, y0 + h - 1, width, height, o, ub, vb);
    return {std::min(ua, ub), std::min(va, vb), std::abs(ub - ua) + 1, std::abs(vb - va) + 1};
}

core::CanonicalGrid make_canonical_grid(const std::vector<float>& heights, int width, int height,
                                        const Octant& octant, core::Buffer<float>* storage) {
    core::CanonicalGrid g;
    const core::CanonicalSize size = core::canonical_size(width, height, octant);
    g.W = size.W;
    g.N = size.N;
    // The height range, once per grid and octant instead of once per light (make_geometry),
    // in the pass that copies the cells when there is a copy.
    core::CellRange range;
    if (!octant.transpose && !octant.flip_u) {
        // Every canonical row is an original row (flip_v reverses their order only): a view.
        // On 2048^2 the copy took 6-20 ms of a 110 ms mask, most of it the first touch of its
        // 16 MB, where the range scan takes about 1 ms.
        g.view = heights.data() + (octant.flip_v ? std::ptrdiff_t(height - 1) * width : 0);
        g.view_step = octant.flip_v ? -std::ptrdiff_t(width) : std::ptrdiff_t(width);
        range = core::cell_range(heights.data(), heights.size());
    } else {
        if (storage) g.h = std::move(*storage);
        g.h.resize(heights.size());  // uninitialised: the copy writes every cell, on every thread
        range = octant.transpose ? core::to_canonical_transposed(heights.data(), width, height, octant, g.h.data())
                                 : core::to_canonical_rows_reversed(heights.data(), width, height, octant, g.h.data());
    }
    g.min_height = range.lo;
    g.max_height = range.hi;
    g.may_have_nodata = range.nodata > 0;
    return g;
}

core::SMap build_smap(const core::CanonicalGrid& g, const core::RayLight& light,
                      core::LinkKind kind, Pass1 pass1, int threads) {
    core::SMap smap;
    rebuild_smap(smap, g, light, kind, pass1, threads);
    return smap;
}

void rebuild_smap(core::SMap& smap, const core::CanonicalGrid& g, const core::RayLight& light,
                  core::LinkKind kind, Pass1 pass1, int threads, const CanonicalRect* focus, int first_line) {
    smap.geo = core::make_geometry(g, light, std::move(smap.geo));
    smap.kind = kind;
    const core::SMapGeometry& geo = smap.geo;
    const int nthreads = resolve_threads(threads);
    const int line_begin = focus ? std::clamp(first_line, 0, geo.N) : 0;
    // The sweep over every beam writes every link, so the buffer kept from the last light
    // needs no fill; a focus leaves links of its lines unwritten (kNoLink first) and those of
    // the lines before its first are never read; the doubling steps need kNoLink everywhere.
    if (pass1 == Pass1::Sweep && !focus) {
        smap.next.resize(std::size_t(geo.stride) * geo.N);
    } else if (pass1 == Pass1::Sweep) {
        smap.next.resize(std::size_t(geo.stride) * geo.N);
        const int line_end = focus->v0 + focus->N;
#pragma omp parallel for num_threads(nthreads) schedule(static)
        for (int v = line_begin; v < std::min(line_end, geo.N); ++v)
            std::fill_n(smap.next.data() + std::size_t(v) * geo.stride, geo.stride, core::kNoLink);
    } else {
        smap.next.assign(std::size_t(geo.stride) * geo.N, core::kNoLink);
    }

    if (pass1 == Pass1::Sweep) {
        int first = geo.min_beam(), last = geo.max_beam(), line_end = geo.N;
        if (focus) {
            // A query from (u, v) follows beam floor(u - Lu v) (smap_is_shadowed) over lines
            // <= v only. The beam is monotone in u and in -v, so the focus's corners bound
            // it; one beam of margin each side absorbs the rounding of u - Lu v.
            const auto beam_at = [&](int u, int v) { return int(std::floor(double(u) - light.Lu * double(v))); };
            first = std::max(first, beam_at(focus->u0, focus->v0 + focus->N - 1) - 1);
            last = std::min(last, beam_at(focus->u0 + focus->W - 1, focus->v0) + 1);
            line_end = focus->v0 + focus->N;
        }
        const int width = beams_per_task(last - first + 1, nthreads);
        const int tasks = (last - first + width) / width;
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 1)
        for (int task = 0; task < tasks; ++task) {
            const int begin = first + task * width;
            core::build_links_for_beams(g, smap, begin, std::min(last + 1, begin + width), line_end, line_begin);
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
    std::vector<std::uint8_t> mask;
    query_rows_smap(smap, g, whole(g), threads, progress, samples, 0.0, canonical_rows(whole(g), mask));
    return mask;
}

void query_rect_smap(const core::SMap& smap, const core::CanonicalGrid& g, const CanonicalRect& rect, int threads,
                     const Progress& progress, double above_ground, const MaskRows& out) {
    query_rows_smap(smap, g, rect, threads, progress, nullptr, above_ground, out);
}

void check_above_ground(const ShadowOptions& options) {
    if (!(options.above_ground >= 0.0 && std::isfinite(options.above_ground)))
        throw Error("shadow_mask: the height above ground must be finite and >= 0");
}

void below_horizon_mask(const std::vector<float>& heights, int width, const PixelWindow& window,
                        std::vector<std::uint8_t>& mask) {
    mask.resize(window.pixel_count());
    for (int r = 0; r < window.height; ++r)
        for (int c = 0; c < window.width; ++c) {
            const float h = heights[std::size_t(window.y0 + r) * std::size_t(width) + std::size_t(window.x0 + c)];
            mask[std::size_t(r) * window.width + c] = std::isnan(h) ? kMaskNodata : kMaskShadow;
        }
}

int FocusLines::first_line(const core::CanonicalGrid& grid, const Octant& octant, const CanonicalRect& rect,
                           const core::RayLight& ray) {
    if (!valid_ || octant_ != octant) maxima_ = core::line_chunk_maxima(grid);
    if (!valid_ || octant_ != octant || rect_ != rect) lowest_ = core::lowest_in_rect(grid, rect.u0, rect.v0, rect.W, rect.N);
    valid_ = true;
    octant_ = octant;
    rect_ = rect;
    return core::first_shadowing_line(maxima_, grid.W, ray, rect.u0, rect.v0, rect.W, rect.N, lowest_);
}

void mask_rect(const core::CanonicalGrid& grid, const CanonicalLight& light, const CanonicalRect& rect,
               const ShadowOptions& o, core::SMap& smap, FocusLines& focus, const MaskRows& rows) {
    const core::RayLight ray{light.Lu, light.s};
    if (o.backend == Backend::Brute) {
        query_rect_brute(grid, ray, rect, o.threads, o.progress, o.above_ground, rows);
        return;
    }
    const bool whole = rect == cpu::whole(grid);
    const core::LinkKind kind = o.backend == Backend::SMapPaper ? core::LinkKind::Plain : core::LinkKind::Improved;
    const int first_line = whole ? 0 : focus.first_line(grid, light.octant, rect, ray);
    rebuild_smap(smap, grid, ray, kind, Pass1::Sweep, o.threads, whole ? nullptr : &rect, first_line);
    query_rect_smap(smap, grid, rect, o.threads, o.progress, o.above_ground, rows);
}

namespace {

/// query_grid's per-pixel test for the reference ray cast.
auto brute_test(const core::CanonicalGrid& g, const core::RayLight& light) {
    return [&g, &light](const core::QueryPoint& P, std::size_t* samples) {
        return core::brute_is_shadowed(g, light, P, /*early_exit=*/true, samples);
    };
}

}  // namespace

void query_rect_brute(const core::CanonicalGrid& g, const core::RayLight& light, const CanonicalRect& rect,
                      int threads, const Progress& progress, double above_ground, const MaskRows& out) {
    query_grid(g, rect, threads, progress, nullptr, above_ground, out, brute_test(g, light));
}

std::vector<std::uint8_t> query_grid_brute(const core::CanonicalGrid& g, const core::RayLight& light,
                                           int threads, const Progress& progress,
                                           std::size_t* samples) {
    std::vector<std::uint8_t> mask;
    query_grid(g, whole(g), threads, progress, samples, 0.0, canonical_rows(whole(g), mask), brute_test(g, light));
    return mask;
}

}  // namespace hillshadow::cpu

namespace hillshadow {

void set_default_threads(int threads) {
    static const int initial = omp_get_max_threads();  // before the first change
    omp_set_num_threads(threads > 0 ? cpu::capped(threads) : initial);
}

}  // namespace hillshadow
