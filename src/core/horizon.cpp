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

/// Per line v, the highest valid cell of lines 0 .. v (-inf for none).
std::vector<float> lines_up_to(const CanonicalGrid& g) {
    std::vector<float> up_to(std::size_t(g.N));
    float running = -INFINITY;
    for (int v = 0; v < g.N; ++v) {
        const float* row = g.row(v);
        for (int u = 0; u < g.W; ++u) running = higher(running, row[u]);
        up_to[std::size_t(v)] = running;
    }
    return up_to;
}

/// Whether no sample of the run can reach the band: (M - w) / k is the largest t any of them
/// can have (k the nearest line's distance when M is above P, the farthest's when below).
inline bool below_band(float M, double w, double k_near, double k_far, double floor_of_band) {
    if (M == -INFINITY) return true;
    const double rise = double(M) - w;
    // The division's answer without dividing, where it is certain: for a floor above 0, a rise
    // below floor k (1 - 4 eps) gives rise / k below the floor after rounding, and one above
    // floor k (1 + 4 eps) above it.
    if (rise >= 0 && floor_of_band > 0) {
        const double line = floor_of_band * k_near;
        if (rise < line * (1 - 0x1p-50)) return true;
        if (rise > line * (1 + 0x1p-50)) return false;
    }
    return (rise >= 0 ? rise / k_near : rise / k_far) < floor_of_band;
}

/// Whether a sample of height h at distance k may reach the band (slope >= floor): the same
/// shortcut, the division only where the product cannot tell.
inline bool may_reach_band(double h, double w, double k, double floor_of_band) {
    const double rise = h - w;
    if (floor_of_band > 0 && rise < floor_of_band * k * (1 - 0x1p-50)) return false;
    return rise / k >= floor_of_band;  // NaN (nodata) never reaches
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
    p.up_to = lines_up_to(g);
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
            const double left = pyramid ? double(pyramid->up_to[std::size_t(vs)]) : double(g.max_height);
            if (below_band(float(left), P.w, k, k_last, floor_of_band)) return;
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

namespace {

/// The largest aligned run of lines from vs = v - d in which no sample of the ray can reach
/// its band (0: none), from the sheared columns [lo, hi] the ray stays in. `reach` carries the
/// level to try first between calls: one above the last run skipped (a ray that could not
/// skip 2^j lines here rarely can 2^(j+2) a line further), so that levels far above what the
/// terrain allows are not read at every line.
int skippable_run(const ShearedPyramid& pyramid, int v, int d, int lo, int hi, double w, double floor_of_band,
                  int& reach) {
    const int vs = v - d;
    const int top = std::min({std::countr_zero(unsigned(vs) + 1u), pyramid.first_level + int(pyramid.levels.size()) - 1, reach});
    for (int j = top; j >= pyramid.first_level; --j) {
        const float* line = pyramid.levels[std::size_t(j - pyramid.first_level)].data() +
                            std::size_t(vs >> j) * std::size_t(pyramid.columns);
        float M = -INFINITY;
        for (int col = lo; col <= hi; ++col) M = higher(M, line[col]);
        if (below_band(M, w, double(d), double(d + (1 << j) - 1), floor_of_band)) {
            reach = j + 1;
            return 1 << j;
        }
    }
    reach = std::max(pyramid.first_level, top);
    return 0;
}

/// horizon_slope of grid point (u, v) at height w from line d_first on, the ray's slope and
/// candidates so far in `ray` and floor_of_band its band's floor (-inf before any sample), its
/// lines' positions from the table.
void grid_point_horizon(const CanonicalGrid& g, const ShearedPyramid& pyramid, const LineSteps& steps, int u, int v,
                        double w, int d_first, double floor_of_band, HorizonRay& ray) {
    const double highest = g.max_height, k_last = double(v);
    const int centre = u + pyramid.F - int(steps.shift[std::size_t(v)]);
    const int lo = std::max(0, centre - 2), hi = std::min(pyramid.columns - 1, centre + 2);
    int reach = pyramid.first_level + 2;
    for (int d = d_first; d <= v;) {
        const int vs = v - d;
        const SamplePos pos{std::int64_t(u) - steps.shift[std::size_t(d)], steps.frac[std::size_t(d)]};
        if (!inside_row(pos, g.W)) return;  // the ray has left the map
        const double k = double(d);  // steps_to_line of a grid point
        if (floor_of_band > -INFINITY) {
            if (below_band(pyramid.up_to[std::size_t(vs)], w, k, k_last, floor_of_band)) return;
            if (const int run = skippable_run(pyramid, v, d, lo, hi, w, floor_of_band, reach)) {
                d += run;
                continue;
            }
        }
        const double h = sample_height(g.row(vs), pos);
        if (may_reach_band(h, w, k, floor_of_band)) {
            add_sample(ray, h, k, (h - w) / k, w, highest);
            // Never below a seeded floor: the seed's sample is met on the way (seeded_floor).
            floor_of_band = std::max(floor_of_band, ray.slope - horizon_band(ray.slope, w, highest));
        }
        ++d;
    }
}

constexpr int kNearLines = 16;  // the lines every point of a row samples together first

/// What a row's points find on their near lines, all points at once.
struct NearLines {
    std::vector<double> w, best, best_h, best_k, floor;
    std::vector<double> within;  ///< samples with a slope at or above the floor (a count)
    std::vector<double> h;       ///< the near lines' samples, line by line
};

/// The samples of the row's points [u0, u1) on line d into h (sample_height's arithmetic;
/// NaN for a point whose cell is below 0: it has left the map by then, a ray leaving through
/// the low-u edge only, its cells only decreasing). The line's weight is the row's, so the
/// loops have no branch and run on vectors.
void near_samples(const CanonicalGrid& g, const LineSteps& steps, int v, int d, int u0, int u1, double* __restrict h) {
    const float* __restrict row = g.row(v - d);
    const std::int64_t shift = steps.shift[std::size_t(d)];
    const double frac = steps.frac[std::size_t(d)];
    const int first = int(std::clamp<std::int64_t>(shift, u0, u1));
    for (int u = u0; u < first; ++u) h[u - u0] = NAN;
    const float* __restrict cell = row - shift;
    if (frac == 0.0) {
        for (int u = first; u < u1; ++u) h[u - u0] = double(cell[u]);
    } else {
        for (int u = first; u < u1; ++u) {
            const double h0 = cell[u];
            h[u - u0] = h0 + frac * (double(cell[u + 1]) - h0);
        }
    }
}

/// Each point's highest slope over its near lines (and that sample), its band's floor, and how
/// many near samples reach that floor: one, mostly, the highest itself, which is then the only
/// candidate they leave (add_sample would keep exactly the samples at or above the floor).
void near_lines(const CanonicalGrid& g, const LineSteps& steps, int v, int u0, int u1, NearLines& n) {
    const int lines = std::min(kNearLines, v);
    const std::size_t count = std::size_t(u1 - u0);
    n.h.resize(count * std::size_t(std::max(lines, 1)));
    const double* __restrict w = n.w.data();
    double* __restrict best = n.best.data();
    double* __restrict best_h = n.best_h.data();
    double* __restrict best_k = n.best_k.data();
    for (int d = 1; d <= lines; ++d) {
        double* __restrict h = n.h.data() + std::size_t(d - 1) * count;
        near_samples(g, steps, v, d, u0, u1, h);
        const double k = double(d);
        for (std::size_t i = 0; i < count; ++i) {
            const double slope = (h[i] - w[i]) / k;  // NaN (nodata, off the map) is never above
            const double b = best[i], bh = best_h[i], bk = best_k[i];
            const bool above = slope > b;
            best[i] = above ? slope : b;
            best_h[i] = above ? h[i] : bh;
            best_k[i] = above ? k : bk;
        }
    }
    double* __restrict floor = n.floor.data();
    double* __restrict within = n.within.data();
    for (std::size_t i = 0; i < count; ++i)
        floor[i] = best[i] > -INFINITY ? best[i] - horizon_band(best[i], w[i], g.max_height) : -INFINITY;
    for (int d = 1; d <= lines; ++d) {
        const double* __restrict h = n.h.data() + std::size_t(d - 1) * count;
        const double k = double(d);
        for (std::size_t i = 0; i < count; ++i) within[i] += (h[i] - w[i]) / k >= floor[i] ? 1.0 : 0.0;
    }
}

/// A higher floor from one sample of the ray: the line where the neighbouring point found its
/// horizon (the two rays run a cell apart, over the same terrain), when it is beyond the near
/// lines. The floor stays below the final one (it is a sample's own), and that sample's run
/// is never skipped (its bound is at least its slope), so the walk still finds it.
double seeded_floor(const CanonicalGrid& g, const LineSteps& steps, int u, int v, double w, int d, double floor_of_band) {
    if (d <= kNearLines || d > v) return floor_of_band;
    const SamplePos pos{std::int64_t(u) - steps.shift[std::size_t(d)], steps.frac[std::size_t(d)]};
    if (!inside_row(pos, g.W)) return floor_of_band;
    const double h = sample_height(g.row(v - d), pos);
    const double slope = (h - w) / double(d);
    if (!(slope - horizon_band(slope, w, g.max_height) > floor_of_band)) return floor_of_band;
    return slope - horizon_band(slope, w, g.max_height);
}

/// The line (steps from the point) of a ray's horizon: its highest candidate's; 0 for none.
int horizon_line(const HorizonRay& r, double w) {
    double best = -INFINITY, k = 0;
    for (const HorizonCandidate& c : r.candidates)
        if ((c.h - w) / c.k > best) best = (c.h - w) / c.k, k = c.k;
    return int(k);
}

}  // namespace

ShearedPyramid build_sheared_pyramid(const CanonicalGrid& g, const LineSteps& steps) {
    ShearedPyramid p;
    p.F = int(steps.shift[std::size_t(std::max(g.N - 1, 0))]);
    p.columns = g.W + p.F;
    p.up_to = lines_up_to(g);
    const std::size_t C = std::size_t(p.columns);
    // The first level straight from the lines, each shifted by its own offset.
    const int j0 = p.first_level, rows0 = (g.N + (1 << j0) - 1) >> j0;
    std::vector<float> first(std::size_t(rows0) * C, -INFINITY);
#pragma omp parallel for schedule(static)
    for (int b = 0; b < rows0; ++b)
        for (int l = b << j0; l < std::min(g.N, (b + 1) << j0); ++l) {
            const float* row = g.row(l);
            float* out = first.data() + std::size_t(b) * C + std::size_t(p.F - steps.shift[std::size_t(l)]);
            for (int u = 0; u < g.W; ++u) out[u] = higher(out[u], row[u]);
        }
    p.levels.push_back(std::move(first));
    for (int rows = rows0; rows > 1;) {
        const std::vector<float>& below = p.levels.back();
        const int next = (rows + 1) / 2;
        std::vector<float> up(std::size_t(next) * C, -INFINITY);
        for (int b = 0; b < rows; ++b) {
            const float* from = below.data() + std::size_t(b) * C;
            float* to = up.data() + std::size_t(b / 2) * C;
            for (std::size_t c = 0; c < C; ++c) to[c] = higher(to[c], from[c]);
        }
        p.levels.push_back(std::move(up));
        rows = next;
    }
    return p;
}

void horizon_row(const CanonicalGrid& g, const ShearedPyramid& pyramid, const LineSteps& steps, int v, int u0, int u1,
                 double above_ground, std::vector<HorizonRay>& rays) {
    const std::size_t n = std::size_t(u1 - u0);
    rays.resize(n);
    const float* cells = g.row(v);
    thread_local NearLines near;
    near.w.resize(n);
    near.best.assign(n, -INFINITY);
    near.best_h.assign(n, 0.0);
    near.best_k.assign(n, 0.0);
    near.floor.resize(n);
    near.within.assign(n, 0.0);
    for (int u = u0; u < u1; ++u) near.w[std::size_t(u - u0)] = double(cells[u]) + above_ground;
    near_lines(g, steps, v, u0, u1, near);
    const int lines = std::min(kNearLines, v);
    int seed = 0;  // the line of the previous point's horizon, when beyond the near lines
    for (std::size_t i = 0; i < n; ++i) {
        HorizonRay& r = rays[i];
        r.candidates.clear();
        r.slope = -INFINITY;
        const double w = near.w[i];
        if (std::isnan(w)) {
            r.slope = NAN;
            continue;
        }
        const int u = u0 + int(i);
        if (near.within[i] > 1.0) {  // near ties (a plane): the near lines again, one by one
            grid_point_horizon(g, pyramid, steps, u, v, w, 1, -INFINITY, r);
            continue;
        }
        if (near.best[i] > -INFINITY) {
            r.slope = near.best[i];
            r.candidates.push_back({near.best_h[i], near.best_k[i]});
        }
        grid_point_horizon(g, pyramid, steps, u, v, w, lines + 1, seeded_floor(g, steps, u, v, w, seed, near.floor[i]), r);
        seed = horizon_line(r, w);
    }
}

}  // namespace hillshadow::core
