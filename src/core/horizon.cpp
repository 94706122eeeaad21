// The horizon of the reference ray cast: the brute force and the fast sweep (core/horizon.hpp
// derives both and why they agree bit for bit).
#include "core/horizon.hpp"
#include "core/horizon_walk.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace hillshadow::core {

namespace {

using namespace horizon_walk;

/// The next of the spare buffers (a reused pyramid's, in order), or a new one: its memory.
std::vector<float> spare_buffer(std::vector<std::vector<float>>& spare, std::size_t& next) {
    return next < spare.size() ? std::move(spare[next++]) : std::vector<float>();
}

/// A buffer of n values v, from the spare buffers' next one where there is one.
std::vector<float> filled(std::vector<std::vector<float>>& spare, std::size_t& next, std::size_t n, float v) {
    std::vector<float> b = spare_buffer(spare, next);
    b.assign(n, v);
    return b;
}

MaxPyramid::Level first_level(const CanonicalGrid& g, std::vector<float> storage) {
    MaxPyramid::Level l{(g.W + 1) / 2, (g.N + 1) / 2, std::move(storage)};
    l.max.assign(std::size_t(l.W) * std::size_t(l.N), -INFINITY);
#pragma omp parallel for schedule(static)
    for (int bv = 0; bv < l.N; ++bv)
        for (int v = 2 * bv; v < std::min(g.N, 2 * bv + 2); ++v) {
            const float* row = g.row(v);
            float* out = l.max.data() + std::size_t(bv) * std::size_t(l.W);
            for (int u = 0; u < g.W; ++u) out[u / 2] = higher(out[u / 2], row[u]);
        }
    return l;
}

MaxPyramid::Level next_level(const MaxPyramid::Level& below, std::vector<float> storage) {
    MaxPyramid::Level l{(below.W + 1) / 2, (below.N + 1) / 2, std::move(storage)};
    l.max.assign(std::size_t(l.W) * std::size_t(l.N), -INFINITY);
    for (int v = 0; v < below.N; ++v)
        for (int u = 0; u < below.W; ++u) {
            float& m = l.max[std::size_t(v / 2) * std::size_t(l.W) + std::size_t(u / 2)];
            m = higher(m, below.at(u, v));
        }
    return l;
}

/// The highest cell that the samples of lines [vs - 2^j + 1, vs] can read, from level j:
/// their cells run from the far line's floor to the near line's floor + 1 (u' only decreases
/// toward the light), clipped to the row.
float run_bound(const MaxPyramid::Level& level, int j, const QueryPoint& P, double Lu, int vs, std::int64_t near_cell,
                int W) {
    const SamplePos far = sample_position(P, RayLight{Lu, 0.0}, vs - (1 << j) + 1);
    const std::int64_t lo = std::clamp<std::int64_t>(far.cell, 0, W - 1);
    const std::int64_t hi = std::clamp<std::int64_t>(near_cell + 1, 0, W - 1);
    float m = -INFINITY;
    for (std::int64_t bu = lo >> j; bu <= hi >> j; ++bu) m = higher(m, level.at(int(bu), vs >> j));
    return m;
}

/// Per line v, the highest valid cell of lines 0 .. v: the lines' own in parallel, then their
/// running maximum (the same floats in any order: a maximum is exact).
std::vector<float> lines_up_to(const CanonicalGrid& g) {
    std::vector<float> up_to(std::size_t(g.N));
#pragma omp parallel for schedule(static)
    for (int v = 0; v < g.N; ++v) {
        const float* row = g.row(v);
        float highest = -INFINITY;
        for (int u = 0; u < g.W; ++u) highest = higher(highest, row[u]);
        up_to[std::size_t(v)] = highest;
    }
    float running = -INFINITY;
    for (float& m : up_to) m = running = higher(running, m);
    return up_to;
}

}  // namespace

MaxPyramid build_max_pyramid(const CanonicalGrid& g, MaxPyramid* reuse) {
    std::vector<std::vector<float>> spare;  // the reused pyramid's levels, in order
    if (reuse)
        for (MaxPyramid::Level& l : reuse->levels) spare.push_back(std::move(l.max));
    std::size_t next_buffer = 0;
    MaxPyramid p;
    p.up_to = lines_up_to(g);
    if (g.W <= 1 && g.N <= 1) return p;
    p.levels.push_back(first_level(g, spare_buffer(spare, next_buffer)));
    while ((p.levels.back().W > 1 || p.levels.back().N > 1) && p.levels.size() < 30)
        p.levels.push_back(next_level(p.levels.back(), spare_buffer(spare, next_buffer)));
    return p;
}

/// The sweep's two economies, neither of which changes a bit (core/horizon.hpp: a walk may
/// sample any line it likes and skip only runs below the floor):
/// - lines this near the point are sampled without a run's test: a run there rarely lies
///   below the floor that only the first samples have set;
/// - a run is tried first at one level above the last run skipped (a ray that could not skip
///   2^j lines here rarely can 2^(j+2) a line further), as horizon_row's walk does, so that
///   levels far above what the terrain allows are not tested at every line.
/// Together: 10 000 points x 48 directions on the 2048^2 bench DEM, 1.23 -> 1.11 s (best of 5,
/// interleaved runs; 0 or 16 near lines: 1.17 s). Walking several points in turns, each
/// asking for its next line's cells while the others work, was slower: walks taken in the
/// order of their rays already find their cells in the caches.
constexpr double kNearSteps = 8;

void horizon_slope(const CanonicalGrid& g, const MaxPyramid* pyramid, double Lu, const QueryPoint& P, HorizonRay& ray,
                   std::size_t* samples) {
    ray.slope = -INFINITY;
    ray.candidates.clear();
    const double v0 = std::floor(P.v);
    if (!(v0 <= double(g.N - 1))) return;  // the first sample is already off the map
    const RayLight L{Lu, 0.0};
    const double highest = g.max_height;
    const double k_last = steps_to_line(P, 0);
    int reach = 2;  // the level a run is tried from first
    for (int vs = int(v0); vs >= 0; --vs) {
        const SamplePos u = sample_position(P, L, vs);
        if (!inside_row(u, g.W)) return;
        const double k = steps_to_line(P, vs);
        if (ray.slope > -INFINITY && k > 0) {
            const double floor_of_band = ray.slope - horizon_band(ray.slope, P.w, highest);
            // Nothing left toward the light can reach the band (the brute force's early exit).
            const double left = pyramid ? double(pyramid->up_to[std::size_t(vs)]) : double(g.max_height);
            if (below_band(float(left), P.w, k, k_last, floor_of_band)) return;
            if (pyramid && k > kNearSteps) {
                const int top = std::min({std::countr_zero(unsigned(vs) + 1u), int(pyramid->levels.size()), reach});
                int j = top;
                for (; j >= 1; --j)
                    if (below_band(run_bound(pyramid->levels[std::size_t(j - 1)], j, P, Lu, vs, u.cell, g.W), P.w, k,
                                   steps_to_line(P, vs - (1 << j) + 1), floor_of_band))
                        break;
                reach = j >= 1 ? j + 1 : std::max(1, top);
                if (j >= 1) {
                    vs -= (1 << j) - 1;  // lines vs .. vs - 2^j + 1 are skipped; the loop steps past them
                    continue;
                }
            }
        }
        if (samples) ++*samples;
        const double h = sample_height(g.row(vs), u);
        if (std::isnan(h)) continue;
        if (k == 0) {
            if (h > P.w) {  // the terrain at P itself is above P: blocked at every slope
                ray.slope = INFINITY;
                ray.candidates.clear();
                return;
            }
            continue;
        }
        add_sample(ray, h, k, (h - P.w) / k, P.w, highest);
    }
}

LineSteps line_steps(double Lu, int lines) {
    LineSteps t;
    t.shift.resize(std::size_t(std::max(lines, 1)));
    t.frac.resize(t.shift.size());
    for (std::size_t d = 0; d < t.shift.size(); ++d) {
        // sample_position for a grid point: e = Lu * k - (P.u - iu) with P.u - iu = 0.
        const double e = Lu * double(d) - 0.0, c = std::ceil(e);
        t.shift[d] = std::int64_t(c);
        t.frac[d] = c - e;
    }
    return t;
}

ShearedPyramid build_sheared_pyramid(const CanonicalGrid& g, const LineSteps& steps, ShearedPyramid* reuse) {
    std::vector<std::vector<float>> spare;  // the reused pyramid's levels, in order
    std::vector<float> beyond;
    if (reuse) spare = std::move(reuse->levels), beyond = std::move(reuse->beyond);
    std::size_t next_buffer = 0;
    ShearedPyramid p;
    p.F = int(steps.shift[std::size_t(std::max(g.N - 1, 0))]);
    p.columns = g.W + p.F;
    p.stride = p.columns + 2 * ShearedPyramid::kPad;
    p.up_to = lines_up_to(g);
    const std::size_t C = std::size_t(p.stride);
    // The first level straight from the lines, each shifted by its own offset.
    const int j0 = p.first_level, rows0 = (g.N + (1 << j0) - 1) >> j0;
    std::vector<float> first = filled(spare, next_buffer, std::size_t(rows0) * C, -INFINITY);
#pragma omp parallel for schedule(static)
    for (int b = 0; b < rows0; ++b)
        for (int l = b << j0; l < std::min(g.N, (b + 1) << j0); ++l) {
            const float* row = g.row(l);
            float* out = first.data() + std::size_t(b) * C + std::size_t(ShearedPyramid::kPad + p.F - steps.shift[std::size_t(l)]);
            for (int u = 0; u < g.W; ++u) out[u] = higher(out[u], row[u]);
        }
    p.levels.push_back(std::move(first));
    for (int rows = rows0; rows > 1;) {
        const std::vector<float>& below = p.levels.back();
        const int next = (rows + 1) / 2;
        std::vector<float> up = filled(spare, next_buffer, std::size_t(next) * C, -INFINITY);
        for (int b = 0; b < rows; ++b) {
            const float* from = below.data() + std::size_t(b) * C;
            float* to = up.data() + std::size_t(b / 2) * C;
            for (std::size_t c = 0; c < C; ++c) to[c] = higher(to[c], from[c]);
        }
        p.levels.push_back(std::move(up));
        rows = next;
    }
    if (p.beyond_level <= p.top_level()) {
        const std::vector<float>& whole = p.levels[std::size_t(p.beyond_level - p.first_level)];
        p.beyond = std::move(beyond);
        p.beyond.assign(whole.begin(), whole.end());
        const std::size_t rows = p.beyond.size() / C;
        for (std::size_t b = 1; b < rows; ++b) {
            const float* before = p.beyond.data() + (b - 1) * C;
            float* row = p.beyond.data() + b * C;
            for (std::size_t c = 0; c < C; ++c) row[c] = higher(row[c], before[c]);
        }
    }
    return p;
}

}  // namespace hillshadow::core
