// The horizon of the reference ray cast: the brute force and the fast sweep (core/horizon.hpp
// derives both and why they agree bit for bit).
#include "core/horizon.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace hillshadow::core {

namespace {

/// The larger of two heights, NaN ignored (a NaN never occludes, so it never bounds).
inline float higher(float a, float b) { return b > a ? b : a; }

MaxPyramid::Level first_level(const CanonicalGrid& g) {
    MaxPyramid::Level l{(g.W + 1) / 2, (g.N + 1) / 2, {}};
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

MaxPyramid::Level next_level(const MaxPyramid::Level& below) {
    MaxPyramid::Level l{(below.W + 1) / 2, (below.N + 1) / 2, {}};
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

/// Whether no sample of the run can reach the band: (M - w) / k is the largest t any of them
/// can have (k the nearest line's distance when M is above P, the farthest's when below).
inline bool below_band(float M, double w, double k_near, double k_far, double floor_of_band) {
    if (M == -INFINITY) return true;
    const double rise = double(M) - w;
    return (rise >= 0 ? rise / k_near : rise / k_far) < floor_of_band;
}

/// Adds a sample's slope to the ray: a new maximum drops the candidates it leaves behind.
void add_sample(HorizonRay& ray, double h, double k, double t, double w, double highest) {
    if (t > ray.slope) {
        ray.slope = t;
        const double floor_of_band = t - horizon_band(t, w, highest);
        std::erase_if(ray.candidates, [&](const HorizonCandidate& c) { return (c.h - w) / c.k < floor_of_band; });
    }
    if (t >= ray.slope - horizon_band(ray.slope, w, highest)) ray.candidates.push_back({h, k});
}

}  // namespace

MaxPyramid build_max_pyramid(const CanonicalGrid& g) {
    MaxPyramid p;
    if (g.W <= 1 && g.N <= 1) return p;
    p.levels.push_back(first_level(g));
    while ((p.levels.back().W > 1 || p.levels.back().N > 1) && p.levels.size() < 30)
        p.levels.push_back(next_level(p.levels.back()));
    return p;
}

void horizon_slope(const CanonicalGrid& g, const MaxPyramid* pyramid, double Lu, const QueryPoint& P, HorizonRay& ray,
                   std::size_t* samples) {
    ray.slope = -INFINITY;
    ray.candidates.clear();
    const double v0 = std::floor(P.v);
    if (!(v0 <= double(g.N - 1))) return;  // the first sample is already off the map
    const RayLight L{Lu, 0.0};
    const double highest = g.max_height;
    const double k_last = steps_to_line(P, 0);
    for (int vs = int(v0); vs >= 0; --vs) {
        const SamplePos u = sample_position(P, L, vs);
        if (!inside_row(u, g.W)) return;
        const double k = steps_to_line(P, vs);
        if (ray.slope > -INFINITY && k > 0) {
            const double floor_of_band = ray.slope - horizon_band(ray.slope, P.w, highest);
            // Nothing left toward the light can reach the band (the brute force's early exit).
            if (below_band(g.max_height, P.w, k, k_last, floor_of_band)) return;
            if (pyramid) {
                const int levels = int(pyramid->levels.size());
                int j = std::min(std::countr_zero(unsigned(vs) + 1u), levels);
                for (; j >= 1; --j)
                    if (below_band(run_bound(pyramid->levels[std::size_t(j - 1)], j, P, Lu, vs, u.cell, g.W), P.w, k,
                                   steps_to_line(P, vs - (1 << j) + 1), floor_of_band))
                        break;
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

}  // namespace hillshadow::core
