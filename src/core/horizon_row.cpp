// The row sweep of the horizon (core/horizon.hpp derives it): a row's points take their near
// lines together, then walk the lines beyond together, by runs of the sheared pyramid.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "core/horizon.hpp"
#include "core/horizon_walk.hpp"
#include "core/smap.hpp"

namespace hillshadow::core {

using namespace horizon_walk;

namespace {

/// A cell index clamped into a row of W cells: where a prefetch may point (a ray that leaves
/// the map asks for its row's edge, never outside the grid).
inline std::ptrdiff_t cell_in_row(std::int64_t u, int W) { return std::ptrdiff_t(std::clamp<std::int64_t>(u, 0, W - 1)); }

/// The largest aligned run of lines from vs = v - d in which no sample of the ray can reach
/// its band (0: none), from the sheared columns [lo, hi] the ray stays in. `reach` carries the
/// level to try first between calls: one above the last run skipped (a ray that could not
/// skip 2^j lines here rarely can 2^(j+2) a line further), so that levels far above what the
/// terrain allows are not read at every line.
int skippable_run(const ShearedPyramid& pyramid, int v, int d, int lo, int hi, double w, double floor_of_band,
                  int& reach) {
    const int vs = v - d;
    const int top = std::min({std::countr_zero(unsigned(vs) + 1u), pyramid.top_level(), reach});
    for (int j = top; j >= pyramid.first_level; --j) {
        const float* line = pyramid.row(j, vs >> j);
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

constexpr int kNearLines = 16;  // the lines every point of a row samples together first, at least
constexpr int kNearAlign = 8;

/// Row v's near lines: kNearLines and the few after them that bring the far walk's first line
/// to a multiple of kNearAlign lines from the light's edge, where runs of the pyramid start
/// (lines one by one for all points cost less than a run's test for each).
int near_line_count(int v) {
    if (v <= kNearLines) return v;
    return kNearLines + (v - kNearLines) % kNearAlign;
}

/// What a row's points find on their near lines, all points at once.
struct NearLines {
    std::vector<double> w, best, best_h, best_k, floor;
    std::vector<double> second;  ///< the highest slope of the other near samples
    std::vector<double> h;       ///< one line's samples
};

/// The samples of the row's points [u0, u1) on line d into h (sample_height's arithmetic;
/// NaN for a point whose cell is below 0: it has left the map by then, a ray leaving through
/// the low-u edge only, its cells only decreasing). The line's weight is the row's, so the
/// loops have no branch and run on vectors.
[[gnu::always_inline]] inline void near_samples(const CanonicalGrid& g, const LineSteps& steps, int v, int d, int u0,
                                                int u1, double* __restrict h) {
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

/// Four lanes of doubles and their comparison masks (GCC's vector extension: the selects below
/// compile to blends, where the plain loop's three selects on one test became branches).
// Everything that takes or gives Lanes is inlined, so the ABI of passing 32 bytes in a register,
// which GCC warns about in the portable build, never applies.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
using Lanes = double __attribute__((vector_size(32)));
[[gnu::always_inline]] inline Lanes load(const double* p) {
    Lanes x;
    std::memcpy(&x, p, sizeof x);
    return x;
}
[[gnu::always_inline]] inline void store(double* p, Lanes x) { std::memcpy(p, &x, sizeof x); }

/// One near line's samples h taken into points [first, count)'s best slope, its sample, and the
/// best of their other samples (NaN, nodata or off the map, is never above either).
[[gnu::always_inline]] inline void take_near_line(const double* __restrict h, const double* __restrict w, double k,
                                                  std::size_t count, double* __restrict best,
                                                  double* __restrict best_h, double* __restrict best_k,
                                                  double* __restrict second) {
    std::size_t i = 0;
    const Lanes kk = {k, k, k, k};
    for (; i + 4 <= count; i += 4) {
        const Lanes hh = load(h + i), slope = (hh - load(w + i)) / kk;
        const Lanes b = load(best + i), s = load(second + i);
        const auto above = slope > b;
        const Lanes other = above ? b : slope;  // the one that is not the new best
        store(second + i, other > s ? other : s);
        store(best + i, above ? slope : b);
        store(best_h + i, above ? hh : load(best_h + i));
        store(best_k + i, above ? kk : load(best_k + i));
    }
    for (; i < count; ++i) {
        const double slope = (h[i] - w[i]) / k, b = best[i];
        const bool above = slope > b;
        const double other = above ? b : slope;
        second[i] = other > second[i] ? other : second[i];
        best[i] = above ? slope : b;
        best_h[i] = above ? h[i] : best_h[i];
        best_k[i] = above ? k : best_k[i];
    }
}

/// Each point's highest slope over its near lines (and that sample), its band's floor, and the
/// highest slope of its other near samples: below the floor, mostly, and then the highest is
/// the only candidate they leave (add_sample keeps exactly the samples at or above the floor).
[[gnu::always_inline]] inline void near_lines_body(const CanonicalGrid& g, const LineSteps& steps, int v, int u0,
                                                   int u1, NearLines& n) {
    const int lines = near_line_count(v);
    const std::size_t count = std::size_t(u1 - u0);
    n.h.resize(count);
    for (int d = 1; d <= lines; ++d) {
        near_samples(g, steps, v, d, u0, u1, n.h.data());
        take_near_line(n.h.data(), n.w.data(), double(d), count, n.best.data(), n.best_h.data(), n.best_k.data(),
                       n.second.data());
    }
    for (std::size_t i = 0; i < count; ++i)
        n.floor[i] = n.best[i] > -INFINITY ? n.best[i] - horizon_band(n.best[i], n.w[i], g.max_height) : -INFINITY;
}

void near_lines_portable(const CanonicalGrid& g, const LineSteps& steps, int v, int u0, int u1, NearLines& n) {
    near_lines_body(g, steps, v, u0, u1, n);
}
#pragma GCC diagnostic pop
#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("avx2")]] void near_lines_avx2(const CanonicalGrid& g, const LineSteps& steps, int v, int u0, int u1,
                                             NearLines& n) {
    near_lines_body(g, steps, v, u0, u1, n);
}
#else
void near_lines_avx2(const CanonicalGrid& g, const LineSteps& steps, int v, int u0, int u1, NearLines& n) {
    near_lines_body(g, steps, v, u0, u1, n);
}
#endif

/// near_lines_body's machine code as the SMap's pass 0 chooses it (the same bits either way:
/// no fused operations, the same divisions).
void near_lines(const CanonicalGrid& g, const LineSteps& steps, int v, int u0, int u1, NearLines& n) {
    (pass0_uses_avx2() ? near_lines_avx2 : near_lines_portable)(g, steps, v, u0, u1, n);
}

/// A higher floor from one sample of the ray: a line where a neighbouring point found its
/// horizon (the last row's point one line back along the ray crosses nearly the same
/// terrain), when it is beyond the near lines. The floor stays below the final one (it is a
/// sample's own), and that sample's run is never skipped (its bound is at least its slope), so
/// the walk still finds it.
double seeded_floor(const CanonicalGrid& g, const LineSteps& steps, int u, int v, double w, int d, double floor_of_band) {
    if (d <= kNearLines || d > v) return floor_of_band;
    const SamplePos pos{std::int64_t(u) - steps.shift[std::size_t(d)], steps.frac[std::size_t(d)]};
    if (!inside_row(pos, g.W)) return floor_of_band;
    const double slope = (sample_height(g.row(v - d), pos) - w) / double(d);
    const double seeded = slope - horizon_band(slope, w, g.max_height);
    return seeded > floor_of_band ? seeded : floor_of_band;  // NaN (nodata) seeds nothing
}

/// The lines (absolute, -1 for none) where the last row's points found their horizons: the
/// point one line back along a ray crosses nearly the same terrain beyond its near lines. A
/// stale memo (another grid at the same address) only seeds worse, never differently: a seed
/// is a sample of the point's own ray.
struct RowMemo {
    const CanonicalGrid* grid = nullptr;
    int v = -1, u0 = 0, u1 = 0;
    std::vector<int> line;
    bool follows(const CanonicalGrid& g, int row, int a, int b) const { return grid == &g && v == row - 1 && u0 == a && u1 == b; }
    int at(std::int64_t u) const { return u >= u0 && u < u1 ? line[std::size_t(u - u0)] : -1; }
};

/// The line (steps from the point) of a ray's horizon: its highest candidate's; 0 for none.
int horizon_line(const HorizonRay& r, double w) {
    double best = -INFINITY, k = 0;
    for (const HorizonCandidate& c : r.candidates)
        if ((c.h - w) / c.k > best) best = (c.h - w) / c.k, k = c.k;
    return int(k);
}

/// The sheared columns that row v's rays read on lines 0 .. last, relative to each ray's centre
/// column (core/horizon.hpp): the ray's cell on line l is in column centre - delta(l), delta(l)
/// = shift[v - l] + shift[l] - shift[v], and its right-hand neighbour is read where the weight
/// frac[v - l] is not 0. delta is 0 or 1 but where rounding puts a sum next to an integer,
/// so most rows read 3 columns, not the 5 of the general bound: a tighter bound, exactly.
struct RayColumns {
    int first = -2, count = 5;
};
RayColumns ray_columns(const LineSteps& steps, int v, int last) {
    std::int64_t lo = 2, hi = -1;
    bool neighbour = false;
    const std::int64_t own = steps.shift[std::size_t(v)];
    for (int l = 0; l <= last; ++l) {
        const std::int64_t delta = steps.shift[std::size_t(v - l)] + steps.shift[std::size_t(l)] - own;
        lo = std::min(lo, delta);
        hi = std::max(hi, delta);
        neighbour = neighbour || steps.frac[std::size_t(v - l)] != 0.0;
    }
    if (lo > hi) return {};
    return {int(-hi), int(hi - lo) + 1 + int(neighbour)};
}

/// A row's walk beyond the near lines, all its points at once: what each step reads. A point's
/// floor is kDone once its walk has ended (every run is below it).
constexpr double kDone = INFINITY;
struct RowWalk {
    const CanonicalGrid& g;
    const ShearedPyramid& pyramid;
    const LineSteps& steps;
    int v = 0, u0 = 0;
    int centre0 = 0;  ///< point i's rays stay in sheared columns centre0 + i + first .. + first + count - 1
    RayColumns columns;
    const double* w = nullptr;
    double* floor = nullptr;
    HorizonRay* rays = nullptr;
};

/// The highest of a ray's columns of the sheared pyramid (count from 1 to 5, 3 mostly).
inline float highest_of(const float* c, int count) {
    if (count == 3) return higher(higher(c[0], c[1]), c[2]);
    float m = c[0];
    for (int k = 1; k < count; ++k) m = higher(m, c[k]);
    return m;
}

/// Lines top .. bottom (absolute, toward the light) sampled for the listed points: the steps of
/// grid_point_horizon on lines it does not skip.
void sample_lines(const RowWalk& r, int top, int bottom, const int* list, std::size_t count) {
    // The lines are far from the row, mostly out of the caches: ask for every cell the loops
    // below will read first, so that the misses overlap instead of following one another.
    for (int vs = top; vs >= bottom; --vs) {
        const float* row = r.g.row(vs);
        const std::int64_t first = std::int64_t(r.u0) - r.steps.shift[std::size_t(r.v - vs)];
        for (std::size_t n = 0; n < count; ++n) __builtin_prefetch(row + cell_in_row(first + list[n], r.g.W));
    }
    for (int vs = top; vs >= bottom; --vs) {
        const int d = r.v - vs;
        const float* row = r.g.row(vs);
        const std::int64_t shift = r.steps.shift[std::size_t(d)];
        const double frac = r.steps.frac[std::size_t(d)], k = double(d);
        for (std::size_t n = 0; n < count; ++n) {
            const int i = list[n];
            double& floor_of_band = r.floor[i];
            if (floor_of_band == kDone) continue;
            const SamplePos pos{std::int64_t(r.u0 + i) - shift, frac};
            if (!inside_row(pos, r.g.W)) {  // the ray has left the map
                floor_of_band = kDone;
                continue;
            }
            const double h = sample_height(row, pos), w = r.w[i];
            if (!may_reach_band(h, w, k, floor_of_band)) continue;
            HorizonRay& ray = r.rays[i];
            add_sample(ray, h, k, (h - w) / k, w, r.g.max_height);
            floor_of_band = std::max(floor_of_band, ray.slope - horizon_band(ray.slope, w, r.g.max_height));
        }
    }
}

/// The listed points whose rays may reach their band on the lines of level j's run b, into out
/// (the others skip the run): skippable_run's test without a division where a product is
/// certain, and without branches but for floors within 1e-200 of 0.
///
/// The run's largest slope is t = rise / d_near where rise >= 0 and rise / d_far where below
/// (d_near < d_far), and it is skipped when fl(t) < floor. For floor f > 0 the run is skipped
/// when rise < fl(fl(f d_near) (1 - 2^-50)): the two roundings move the product by less than
/// 2^-52 of it, so then rise / d_near < f (1 - 2^-51) in real numbers and its rounding stays
/// below f (a negative rise is below that product anyway, and gives a negative t). For f < 0 a
/// run is skipped when rise < fl(fl(f d_far) (1 + 2^-50)) (only a negative rise, and then t =
/// rise / d_far < f (1 + 2^-51), which rounds below f). A skip this test makes, the division
/// makes too; the few it leaves to the walk (a rise within 2^-50 of the line) are sampled
/// below their floor and change nothing (core/horizon.hpp: any walk that skips only runs below
/// the floor gives the same bits). |f| <= 1e-200, where a product may be subnormal and lose
/// its relative precision, takes the division.
std::size_t may_reach_run(const RowWalk& r, int j, int b, const int* list, std::size_t count, int* out) {
    const float* cols = r.pyramid.row(j, b) + r.centre0 + r.columns.first;
    const double d_near = double(r.v - (((b + 1) << j) - 1)), d_far = double(r.v - (b << j));
    std::size_t kept = 0;
    for (std::size_t n = 0; n < count; ++n) {
        const int i = list[n];
        const float M = highest_of(cols + i, r.columns.count);
        const double rise = double(M) - r.w[i], f = r.floor[i];
        const bool above = f > 1e-200, below = f < -1e-200 && f > -INFINITY;  // -inf: no sample yet
        const double line = above ? (f * d_near) * (1 - 0x1p-50) : (f * d_far) * (1 + 0x1p-50);
        bool skip = (above || below) && rise < line;
        if (!above && !below && f > -INFINITY) [[unlikely]]
            skip = std::max(rise / d_near, rise / d_far) < f;
        out[kept] = i;
        kept += !skip;
    }
    return kept;
}

/// Level j's run b (j >= the pyramid's first level) walked for the points buf[0, count): a
/// run that a point may reach is split into its two halves, the near one first, down to the
/// first level, whose lines are sampled. Each split's points are kept after its parent's in
/// buf, so buf holds at most one list per level.
void walk_run(const RowWalk& r, int j, int b, std::size_t count, std::vector<int>& buf) {
    struct Run {
        int j, b;
        std::size_t begin, end;  ///< its points in buf
    };
    thread_local std::vector<Run> runs;
    runs.assign(1, Run{j, b, 0, count});
    buf.resize(count * std::size_t(j - r.pyramid.first_level + 2));
    while (!runs.empty()) {
        const Run run = runs.back();
        runs.pop_back();
        const std::size_t kept = may_reach_run(r, run.j, run.b, buf.data() + run.begin, run.end - run.begin, buf.data() + run.end);
        if (kept == 0) continue;
        if (run.j == r.pyramid.first_level) {
            sample_lines(r, ((run.b + 1) << run.j) - 1, run.b << run.j, buf.data() + run.end, kept);
            continue;
        }
        // The halves' rows are tested next, for these points: ask for their cells now (as
        // sample_lines does for its lines).
        for (const int half : {2 * run.b + 1, 2 * run.b}) {
            const float* cols = r.pyramid.row(run.j - 1, half) + r.centre0 + r.columns.first;
            for (std::size_t n = run.end; n < run.end + kept; ++n) __builtin_prefetch(cols + buf[n]);
        }
        runs.push_back({run.j - 1, 2 * run.b, run.end, run.end + kept});      // the far half, after
        runs.push_back({run.j - 1, 2 * run.b + 1, run.end, run.end + kept});  // the near half
    }
}

/// The points buf[0, count) walked from line `nearest` (absolute) toward the light, by the
/// aligned runs that tile the lines left (their sizes grow toward the light), each point
/// dropped once its ray has left the map or the highest cell of the lines left is below its
/// band (grid_point_horizon's exits).
void walk_far_lines(const RowWalk& r, int nearest, std::size_t count, std::vector<int>& buf) {
    std::vector<int> active(buf.begin(), buf.begin() + std::ptrdiff_t(count));
    for (int top = nearest; top >= 0 && !active.empty();) {
        const int j = std::min(std::countr_zero(unsigned(top) + 1u), r.pyramid.top_level());
        const int d = r.v - top;
        const std::int64_t shift = r.steps.shift[std::size_t(d)];
        const double frac = r.steps.frac[std::size_t(d)];
        // What the lines left can hold: the highest cell in the ray's own columns where the
        // lines left are whole rows of the pyramid's beyond level, else the highest of whole
        // lines.
        const int whole = r.pyramid.beyond_level;
        const bool by_columns = !r.pyramid.beyond.empty() && ((top + 1) & ((1 << whole) - 1)) == 0;
        const float* left = by_columns ? r.pyramid.beyond_row(((top + 1) >> whole) - 1) + r.centre0 + r.columns.first
                                       : nullptr;
        std::erase_if(active, [&](int i) {
            double& floor_of_band = r.floor[i];
            const float M = left ? highest_of(left + i, r.columns.count) : r.pyramid.up_to[std::size_t(top)];
            if (floor_of_band == kDone || !inside_row(SamplePos{std::int64_t(r.u0 + i) - shift, frac}, r.g.W) ||
                (floor_of_band > -INFINITY && below_band(M, r.w[i], double(d), double(r.v), floor_of_band)))
                floor_of_band = kDone;
            return floor_of_band == kDone;
        });
        if (j < r.pyramid.first_level) {
            sample_lines(r, top, top - (1 << j) + 1, active.data(), active.size());
        } else {
            buf.assign(active.begin(), active.end());
            walk_run(r, j, top >> j, active.size(), buf);
        }
        top -= 1 << j;
    }
}

}  // namespace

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
    near.second.assign(n, -INFINITY);
    for (int u = u0; u < u1; ++u) near.w[std::size_t(u - u0)] = double(cells[u]) + above_ground;
    thread_local RowMemo memo;
    const bool memo_usable = memo.follows(g, v, u0, u1);
    // The seeds' samples lie on far lines: asked for before the near lines, they arrive while
    // those are computed.
    if (memo_usable)
        for (int u = u0; u < u1; ++u)
            if (const int l = memo.at(u - steps.shift[1]); l >= 0 && l < v)
                __builtin_prefetch(g.row(l) + cell_in_row(u - steps.shift[std::size_t(v - l)], g.W));
    near_lines(g, steps, v, u0, u1, near);
    const int lines = near_line_count(v);
    thread_local std::vector<int> walkers;
    walkers.clear();
    double* floor = near.floor.data();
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
        if (near.best[i] > -INFINITY && near.second[i] >= floor[i]) {  // near ties (a plane): the near lines again, one by one
            grid_point_horizon(g, pyramid, steps, u, v, w, 1, -INFINITY, r);
            continue;
        }
        if (near.best[i] > -INFINITY) {
            r.slope = near.best[i];
            r.candidates.push_back({near.best_h[i], near.best_k[i]});
        }
        if (memo_usable) {
            const std::int64_t back = u - steps.shift[1];
            for (std::int64_t b = back; b <= back + 1; ++b)
                if (const int l = memo.at(b); l >= 0) floor[i] = seeded_floor(g, steps, u, v, w, v - l, floor[i]);
        }
        walkers.push_back(int(i));
    }
    if (const int nearest = v - lines - 1; nearest >= 0 && !walkers.empty()) {
        const RowWalk walk{g,     pyramid, steps, v, u0, u0 + pyramid.F - int(steps.shift[std::size_t(v)]),
                           ray_columns(steps, v, nearest), near.w.data(), floor, rays.data()};
        walk_far_lines(walk, nearest, walkers.size(), walkers);
    }
    // The seeds are taken: this row's lines replace the last row's in place.
    memo.line.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
        if (const int k = horizon_line(rays[i], near.w[i]); k > 0) memo.line[i] = v - k;
    memo.grid = &g;
    memo.v = v;
    memo.u0 = u0;
    memo.u1 = u1;
}

}  // namespace hillshadow::core
