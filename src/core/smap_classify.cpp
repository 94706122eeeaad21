// Pass0 of the SMap (Sakalauskas, "Hybrid Terrain Shadow Ray Casting", section 5,
// HasSilhouette), exact and conservative; see core/smap.hpp for the argument.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>

#include "core/smap.hpp"

#pragma GCC diagnostic ignored "-Wpsabi"  // see V4 below

namespace hillshadow::core {

ElementInfo classify_element_general(const CanonicalGrid& g, const SMapGeometry& geo, int beam, int v);

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Four doubles (the GCC/Clang vector extension): SSE2 pairs in the portable build, one AVX
/// register in classify_block's AVX2 build. The helpers below are always inlined, so no
/// vector crosses a call (GCC's -Wpsabi note about AVX argument passing, emitted for this
/// file's portable code, does not apply; it is silenced at the top of the file).
using V4 = double __attribute__((vector_size(32)));
using F4 = float __attribute__((vector_size(16)));
[[gnu::always_inline]] inline V4 load4(const float* p) {
    F4 f;
    std::memcpy(&f, p, sizeof f);
    return __builtin_convertvector(f, V4);
}
[[gnu::always_inline]] inline V4 load4(const double* p) {
    V4 x;
    std::memcpy(&x, p, sizeof x);
    return x;
}
[[gnu::always_inline]] inline void store4(double* p, V4 x) { std::memcpy(p, &x, sizeof x); }
[[gnu::always_inline]] inline V4 splat(double x) { return V4{x, x, x, x}; }
// The scalar code's selects, lane by lane (NaN handling included).
[[gnu::always_inline]] inline V4 vmin(V4 a, V4 b) { return a < b ? a : b; }
[[gnu::always_inline]] inline V4 vmax(V4 a, V4 b) { return a > b ? a : b; }

/// What one line's heights do over a u-interval [lo, hi] (already inside [0, W-1]).
struct RangeStats {
    bool any_valid = false;   ///< some position of the interval has a valid sample
    bool any_nodata = false;  ///< some cell touched by the interval is nodata
    double cell_min = kInf;   ///< min of the valid touched cells (for quick bounds)
    double cell_max = -kInf;  ///< max of the valid touched cells
    double min = kInf;        ///< min of the interpolated heights over the interval (no nodata)
    double max = -kInf;       ///< max of the valid interpolated heights over the interval
};

/// Linear interpolation restricted to cells i and i+1 (i+1 unused when u == i).
double interpolate_in_cell(const float* row, int i, double u) {
    const double h0 = row[i];
    const double f = u - double(i);
    if (f == 0.0) return h0;
    return h0 + f * (double(row[i + 1]) - h0);
}

/// Interpolated height at an interval end, or NaN when a touched cell is nodata.
double height_at(const float* row, int W, double u) {
    int i = int(std::floor(u));
    i = std::clamp(i, 0, W - 1);
    if (i == W - 1) return row[i];
    return interpolate_in_cell(row, i, u);
}

RangeStats range_stats(const float* row, int W, double lo, double hi) {
    RangeStats r;
    const int first = std::max(0, int(std::floor(lo)));
    const int last = std::min(W - 1, int(std::ceil(hi)));
    for (int i = first; i <= last; ++i) {
        const double h = row[i];
        if (std::isnan(h)) {
            r.any_nodata = true;
            continue;
        }
        r.any_valid = true;
        r.cell_min = std::min(r.cell_min, h);
        r.cell_max = std::max(r.cell_max, h);
        // A piecewise-linear function takes its extremes at kinks or at the interval ends.
        if (double(i) > lo && double(i) < hi) {
            r.min = std::min(r.min, h);
            r.max = std::max(r.max, h);
        }
    }
    for (double u : {lo, hi}) {
        const double h = height_at(row, W, u);
        if (std::isnan(h)) continue;
        r.min = std::min(r.min, h);
        r.max = std::max(r.max, h);
    }
    if (r.any_nodata) r.min = -kInf;
    return r;
}

/// The feasible parameter interval [lo, hi] of lambda in [0, 1] where the linear function
/// a + lambda (b - a) is >= -delta; empty when lo > hi.
struct Interval {
    double lo, hi;
};
Interval feasible(double a, double b, double delta) {
    const bool ok_a = a >= -delta, ok_b = b >= -delta;
    if (ok_a && ok_b) return {0.0, 1.0};
    if (!ok_a && !ok_b) return {1.0, 0.0};
    const double root = (-delta - a) / (b - a);
    return ok_a ? Interval{0.0, root} : Interval{root, 1.0};
}

/// Exact test of one element whose three segments lie inside the map and touch no nodata:
/// is there a t in [-eps, 1+eps] with A(t) = h1 - h0 + s >= -delta (light side, non-strict)
/// and B(t) = h1 - h2 - s >= -delta (P side)? The three heights are linear between kinks.
bool has_silhouette(const CanonicalGrid& g, const SMapGeometry& geo, int beam, int v) {
    const double s = geo.light.s, delta = geo.delta;
    const std::array<double, 3> base = {beam + geo.luv[v - 1], beam + geo.luv[v], beam + geo.luv[v + 1]};
    const std::array<const float*, 3> rows = {g.row(v - 1), g.row(v), g.row(v + 1)};

    std::array<double, 11> cuts;
    int n = 0;
    cuts[n++] = -kEpsilonU;
    cuts[n++] = 1.0 + kEpsilonU;
    for (double b : base)
        for (double m = std::ceil(b - kEpsilonU); m < b + 1.0 + kEpsilonU; m += 1.0) {
            const double t = m - b;
            if (t > -kEpsilonU && t < 1.0 + kEpsilonU) cuts[n++] = t;
        }
    std::sort(cuts.begin(), cuts.begin() + n);

    for (int k = 0; k + 1 < n; ++k) {
        const double ta = cuts[k], tb = cuts[k + 1];
        if (!(tb > ta)) continue;
        const double tm = 0.5 * (ta + tb);
        std::array<double, 3> ha, hb;
        for (int line = 0; line < 3; ++line) {
            const int cell = std::clamp(int(std::floor(base[line] + tm)), 0, geo.W - 2);
            ha[line] = interpolate_in_cell(rows[line], cell, base[line] + ta);
            hb[line] = interpolate_in_cell(rows[line], cell, base[line] + tb);
        }
        const Interval a = feasible(ha[1] - ha[0] + s, hb[1] - hb[0] + s, delta);
        const Interval b = feasible(ha[1] - ha[2] - s, hb[1] - hb[2] - s, delta);
        // A small slack in lambda: Black when in doubt.
        if (std::max(a.lo, b.lo) <= std::min(a.hi, b.hi) + 1e-9) return true;
    }
    return false;
}

LinePlan make_line_plan(const SMapGeometry& geo, int v) {
    LinePlan plan;
    const std::array<double, 3> frac = {geo.luv[v - 1] - geo.floor_luv[v - 1], geo.luv[v] - geo.floor_luv[v],
                                        geo.luv[v + 1] - geo.floor_luv[v + 1]};
    // Cut points: the segment ends and every t where one of the three lines crosses a cell
    // boundary; `origin` remembers which line (and which integer) made the cut.
    struct Cut {
        double t;
        int line, integer;
    };
    std::array<Cut, LinePlan::kMaxCuts> cuts;
    int n = 0;
    cuts[n++] = {-kEpsilonU, -1, 0};
    cuts[n++] = {1.0 + kEpsilonU, -1, 0};
    for (int k = 0; k < 3; ++k)
        for (int m = int(std::ceil(frac[k] - kEpsilonU)); m < frac[k] + 1.0 + kEpsilonU; ++m) {
            const double t = m - frac[k];
            if (t > -kEpsilonU && t < 1.0 + kEpsilonU) cuts[n++] = {t, k, m};
        }
    for (int i = 1; i < n; ++i)  // insertion sort of at most 8 cuts (at most 2 per line)
        for (int j = i; j > 0 && cuts[j].t < cuts[j - 1].t; --j) std::swap(cuts[j], cuts[j - 1]);
    plan.cuts = 0;
    plan.first_cell.fill(1 << 30);
    plan.last_cell.fill(-(1 << 30));
    for (int j = 0; j < n; ++j) {
        const int at = plan.cuts;
        plan.t[at] = cuts[j].t;
        for (int k = 0; k < 3; ++k) {
            const double pos = frac[k] + cuts[j].t;
            int cell = int(std::floor(pos));
            double w = pos - cell;
            if (cuts[j].line == k) {  // exactly on this line's kink: the cell value itself
                cell = cuts[j].integer;
                w = 0.0;
            }
            plan.cell[at][k] = cell;
            plan.weight[at][k] = w;
            plan.first_cell[k] = std::min(plan.first_cell[k], cell);
            plan.last_cell[k] = std::max(plan.last_cell[k], cell + 1);
        }
        // A cut that reads the very cells at the very weights of the one before it gives the
        // same heights, so the same A and B, on every beam: a zero-length piece whose only
        // point is already a cut, which changes no decision and no extreme (the sums only
        // detect NaN). Such twins appear where several lines cross an integer at the same t:
        // every line at Lu = 0 (a light along a grid axis), which made 8 cuts of 4.
        if (at == 0 || plan.cell[at] != plan.cell[at - 1] || plan.weight[at] != plan.weight[at - 1]) ++plan.cuts;
    }
    return plan;
}

/// Whether some t has A(t) >= -delta and B(t) >= -delta, given A and B at the cut points
/// (entry j at A[j * stride]) and linear in between: the exact piecewise test.
bool pieces_have_silhouette(const double* A, const double* B, int cuts, std::size_t stride, double delta) {
    for (int j = 0; j + 1 < cuts; ++j) {
        const Interval a = feasible(A[j * stride], A[(j + 1) * stride], delta);
        const Interval b = feasible(B[j * stride], B[(j + 1) * stride], delta);
        if (std::max(a.lo, b.lo) <= std::min(a.hi, b.hi) + 1e-9) return true;  // Black when in doubt
    }
    return false;
}

/// Whether every cell that the own-line segments of n consecutive beams can touch is nodata
/// (row = the first beam's cell ib'): then classify_element_general finds no valid sample
/// and gives ElementInfo{} (White, no bounds), which a void's interior gets here without its
/// scalar scans. The plan's cells include every cell range_stats reads (floor(lo) .. ceil(hi)).
bool run_all_nodata(const float* row, int n, const LinePlan& plan) {
    for (int c = plan.first_cell[1]; c <= plan.last_cell[1] + n - 1; ++c)
        if (!std::isnan(row[c])) return false;
    return true;
}

/// Beams of [begin, end) whose three segments on lines v-1, v, v+1 lie inside the map (with
/// the +1 cell the interpolation reads), as a sub-range [lo, hi).
void interior_beams(const SMapGeometry& geo, const LinePlan& plan, int v, int begin, int end, int& lo, int& hi) {
    lo = begin;
    hi = end;
    for (int k = 0; k < 3; ++k) {
        const int f = geo.floor_luv[v - 1 + k];
        lo = std::max(lo, -f - plan.first_cell[k]);
        hi = std::min(hi, geo.W - 1 - f - plan.last_cell[k] + 1);
    }
    hi = std::max(hi, lo);
}

}  // namespace

// The common case, for a run of consecutive beams at once: line v strictly inside the map,
// the three segments inside the map and no nodata. A = h1 - h0 + s and B = h1 - h2 - s are
// linear between consecutive cut points, so their values at the cuts decide everything:
// White when A or B stays below -delta at every cut, Black when both are >= -delta at one
// cut, otherwise the exact piecewise test. Consecutive beams read consecutive cells at the
// same weights, so the heights at the cuts are computed four beams at a time. Compiled twice
// (below): for AVX2 and for the portable x86-64 baseline; both give the same bits (no FMA:
// -ffp-contract=off), which Pass0Kernels.* checks.
namespace {

template <bool kNodata>
[[gnu::always_inline]] inline void classify_block_body(const CanonicalGrid& g, const SMapGeometry& geo, int v,
                                                       int beam_begin, int beam_end, ElementInfo* info) {
    int lo = beam_begin, hi = beam_begin;
    if (v >= 1 && v <= geo.N - 2) interior_beams(geo, geo.plans[v], v, beam_begin, beam_end, lo, hi);
    for (int b = beam_begin; b < beam_end; ++b)
        if (b < lo || b >= hi) info[b - beam_begin] = classify_element_general(g, geo, b, v);
    const int n = hi - lo;
    if (n <= 0) return;

    const LinePlan& plan = geo.plans[v];
    // Inside a void (every own-line cell of the run nodata): White, no bounds, at once.
    const float* const own_row = g.row(v) + (lo + geo.floor_luv[v]);  // cell ib' of beam lo
    if (run_all_nodata(own_row, n, plan)) {
        std::fill(info + (lo - beam_begin), info + (hi - beam_begin), ElementInfo{});
        return;
    }
    const double s = geo.light.s, delta = geo.delta, sv = s * double(v);
    constexpr std::size_t M = kMaxBlock;
    double A[LinePlan::kMaxCuts][M], B[LinePlan::kMaxCuts][M];
    double own_min[M], own_max[M], a_max[M], b_max[M], sums[M];
    // The cells the run reads on each line, converted to double once (exactly): the cuts read
    // each cell several times, and a float load with its conversion costs the arithmetic's
    // ports what a double load does not. SMap build of a 2048^2 Int16 DEM, 2 threads, best of
    // 4: 44.8 -> 40.5 ms at azimuth 100, 37.7 -> 32.5 ms at 315. (Also keeping the differences
    // of neighbouring cells, to save a subtraction per lerp, was slower: 41.1 ms.)
    // Line k reads cells first_cell .. last_cell + n - 1 from beam lo's ib': at most n + 4 of
    // them, since each cut's cell is -1 .. 2 from ib' (make_line_plan).
    double cells[3][M + 8];
    const double* p0[LinePlan::kMaxCuts];
    const double* p1[LinePlan::kMaxCuts];
    const double* p2[LinePlan::kMaxCuts];
    for (int k = 0; k < 3; ++k) {
        const float* from = g.row(v - 1 + k) + (lo + geo.floor_luv[v - 1 + k] + plan.first_cell[k]);
        const int count = n + plan.last_cell[k] - plan.first_cell[k];
        for (int c = 0; c < count; ++c) cells[k][c] = from[c];
    }
    for (int j = 0; j < plan.cuts; ++j) {
        p0[j] = cells[0] + (plan.cell[j][0] - plan.first_cell[0]);
        p1[j] = cells[1] + (plan.cell[j][1] - plan.first_cell[1]);
        p2[j] = cells[2] + (plan.cell[j][2] - plan.first_cell[2]);
    }
    // Four beams at a time in explicit vectors, then one at a time, the cuts innermost so that
    // the running extremes stay in registers: per lane the very same IEEE operations in the
    // same order (no contraction), so every value equals the scalar formula's. A NaN anywhere
    // (nodata touched) propagates into sums[i]; a grid without nodata (kNodata false) needs no
    // sums, which were an eighth of the loop's arithmetic.
    const int n4 = n - n % 4;
    const V4 vs = splat(s);
    for (int i = 0; i < n4; i += 4) {
        V4 omin = splat(kInf), omax = splat(-kInf), amax = splat(-kInf), bmax = splat(-kInf), sum = splat(0.0);
        for (int j = 0; j < plan.cuts; ++j) {
            const V4 x0 = load4(p0[j] + i), y0 = load4(p0[j] + i + 1), x1 = load4(p1[j] + i), y1 = load4(p1[j] + i + 1);
            const V4 x2 = load4(p2[j] + i), y2 = load4(p2[j] + i + 1);
            const V4 h0 = x0 + splat(plan.weight[j][0]) * (y0 - x0), h1 = x1 + splat(plan.weight[j][1]) * (y1 - x1),
                     h2 = x2 + splat(plan.weight[j][2]) * (y2 - x2);
            const V4 a = h1 - h0 + vs, bb = h1 - h2 - vs;
            store4(A[j] + i, a);
            store4(B[j] + i, bb);
            if (kNodata) sum = sum + (h0 + h1 + h2);
            omin = vmin(h1, omin);
            omax = vmax(h1, omax);
            amax = vmax(a, amax);
            bmax = vmax(bb, bmax);
        }
        store4(sums + i, sum);
        store4(own_min + i, omin);
        store4(own_max + i, omax);
        store4(a_max + i, amax);
        store4(b_max + i, bmax);
    }
    for (int i = n4; i < n; ++i) {
        double omin = kInf, omax = -kInf, amax = -kInf, bmax = -kInf, sum = 0.0;
        for (int j = 0; j < plan.cuts; ++j) {
            const double x0 = p0[j][i], y0 = p0[j][i + 1], x1 = p1[j][i], y1 = p1[j][i + 1], x2 = p2[j][i],
                         y2 = p2[j][i + 1];
            const double h0 = x0 + plan.weight[j][0] * (y0 - x0);
            const double h1 = x1 + plan.weight[j][1] * (y1 - x1);
            const double h2 = x2 + plan.weight[j][2] * (y2 - x2);
            const double a = h1 - h0 + s, bb = h1 - h2 - s;
            A[j][i] = a;
            B[j][i] = bb;
            if (kNodata) sum = sum + (h0 + h1 + h2);
            omin = h1 < omin ? h1 : omin;
            omax = h1 > omax ? h1 : omax;
            amax = a > amax ? a : amax;
            bmax = bb > bmax ? bb : bmax;
        }
        sums[i] = sum;
        own_min[i] = omin;
        own_max[i] = omax;
        a_max[i] = amax;
        b_max[i] = bmax;
    }
    for (int i = 0; i < n; ++i) {
        const int b = lo + i;
        ElementInfo& e = info[b - beam_begin];
        if (kNodata && std::isnan(sums[i])) {  // nodata touched: the conservative rules
            e = run_all_nodata(own_row + i, 1, plan) ? ElementInfo{} : classify_element_general(g, geo, b, v);
            continue;
        }
        // The own line's kinks are all cuts, so its extremes over the segment are at cuts.
        e.q_hi = own_max[i] + sv;
        e.q_lo = own_min[i] + sv;
        if (a_max[i] < -delta || b_max[i] < -delta) {
            e.black = false;
            continue;
        }
        bool both = false;  // both conditions hold at some cut
        for (int j = 0; j < plan.cuts && !both; ++j) both = A[j][i] >= -delta && B[j][i] >= -delta;
        e.black = both || pieces_have_silhouette(&A[0][i], &B[0][i], plan.cuts, M, delta);
    }
}

/// classify_block_body with or without its nodata test, as the grid needs.
[[gnu::always_inline]] inline void classify_block_any(const CanonicalGrid& g, const SMapGeometry& geo, int v,
                                                      int beam_begin, int beam_end, ElementInfo* info) {
    if (g.may_have_nodata) classify_block_body<true>(g, geo, v, beam_begin, beam_end, info);
    else classify_block_body<false>(g, geo, v, beam_begin, beam_end, info);
}

void classify_block_portable(const CanonicalGrid& g, const SMapGeometry& geo, int v, int beam_begin, int beam_end,
                             ElementInfo* info) {
    classify_block_any(g, geo, v, beam_begin, beam_end, info);
}

#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("avx2")]] void classify_block_avx2(const CanonicalGrid& g, const SMapGeometry& geo, int v,
                                                 int beam_begin, int beam_end, ElementInfo* info) {
    classify_block_any(g, geo, v, beam_begin, beam_end, info);
}
bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }
#else
void classify_block_avx2(const CanonicalGrid& g, const SMapGeometry& geo, int v, int beam_begin, int beam_end,
                         ElementInfo* info) {
    classify_block_portable(g, geo, v, beam_begin, beam_end, info);
}
bool cpu_has_avx2() { return false; }
#endif

std::atomic<bool> g_force_portable{false};

}  // namespace

void set_pass0_kernel(Pass0Kernel kernel) { g_force_portable.store(kernel == Pass0Kernel::Portable); }

bool pass0_uses_avx2() {
    static const bool has_avx2 = cpu_has_avx2();
    return has_avx2 && !g_force_portable.load(std::memory_order_relaxed);
}

void classify_block(const CanonicalGrid& g, const SMapGeometry& geo, int v, int beam_begin, int beam_end,
                    ElementInfo* info) {
    (pass0_uses_avx2() ? classify_block_avx2 : classify_block_portable)(g, geo, v, beam_begin, beam_end, info);
}

ElementInfo classify_element(const CanonicalGrid& g, const SMapGeometry& geo, int beam, int v) {
    ElementInfo info;
    classify_block(g, geo, v, beam, beam + 1, &info);
    return info;
}

SMapGeometry make_geometry(const CanonicalGrid& g, const RayLight& light, SMapGeometry&& reuse) {
    SMapGeometry geo = std::move(reuse);  // every field below is set anew
    geo.W = g.W;
    geo.N = g.N;
    geo.light = light;
    geo.stride = g.W + kExtraColumns;
    geo.luv.resize(g.N);
    geo.floor_luv.resize(g.N);
    for (int v = 0; v < g.N; ++v) {
        geo.luv[v] = light.Lu * double(v);
        geo.floor_luv[v] = int(std::floor(geo.luv[v]));
    }
    double lo = g.min_height, hi = g.max_height;
    const bool has_cells = g.view || g.h.size() == std::size_t(g.W) * std::size_t(g.N);
    if (!(lo <= hi) && has_cells) {  // the grid's maker did not record its range
        lo = kInf;
        hi = -kInf;
        for (int v = 0; v < g.N; ++v)
            for (int u = 0; u < g.W; ++u) {
                const float h = g.row(v)[u];
                if (std::isnan(h)) continue;
                lo = std::min(lo, double(h));
                hi = std::max(hi, double(h));
            }
    }
    const double magnitude = std::isfinite(lo) ? std::max(std::abs(lo), std::abs(hi)) + (hi - lo) : 0.0;
    // About 1e6 times the rounding error of any q value: see the argument in core/smap.hpp.
    geo.delta = 1e-9 * (1.0 + magnitude + light.s * double(g.N));
    geo.plans.resize(g.N);
    if (g.N > 0) geo.plans.front() = geo.plans.back() = LinePlan{};  // lines 0 and N - 1 have none
    for (int v = 1; v + 1 < g.N; ++v) geo.plans[v] = make_line_plan(geo, v);
    // sample_position's expressions for a grid point k lines back (see smap_query.cpp).
    geo.grid_shift.resize(g.N);
    geo.grid_frac.resize(g.N);
    for (int k = 0; k < g.N; ++k) {
        const double e = light.Lu * double(k) - 0.0, c = std::ceil(e);
        geo.grid_shift[k] = std::int64_t(c);
        geo.grid_frac[k] = c - e;
    }
    return geo;
}

/// Elements at the map edge or near nodata: conservative rules, then the exact test.
ElementInfo classify_element_general(const CanonicalGrid& g, const SMapGeometry& geo, int beam, int v) {
    ElementInfo info;
    const double lo = beam + geo.luv[v] - kEpsilonU, hi = beam + geo.luv[v] + 1.0 + kEpsilonU;
    if (hi < 0.0 || lo > double(g.W - 1)) return info;  // segment off the map: never sampled
    const RangeStats own = range_stats(g.row(v), g.W, std::max(lo, 0.0), std::min(hi, double(g.W - 1)));
    if (!own.any_valid) return info;  // every sample here touches nodata: none can occlude
    const double sv = geo.light.s * double(v);
    info.q_hi = own.max + sv;
    info.q_lo = own.min + sv;  // -inf when nodata is touched

    // First and last lines, segments reaching the map edge (their neighbours may be off the
    // map, i.e. -inf), and nodata anywhere in the 3-line window: Black, conservatively.
    const double lo0 = beam + geo.luv[v > 0 ? v - 1 : v] - kEpsilonU;
    const double lo2 = beam + geo.luv[v + 1 < g.N ? v + 1 : v] - kEpsilonU;
    const double edge = double(g.W - 1);
    if (v == 0 || v == g.N - 1 || lo < 0.0 || hi > edge || lo0 < 0.0 || lo0 + 1.0 + 2 * kEpsilonU > edge ||
        lo2 < 0.0 || lo2 + 1.0 + 2 * kEpsilonU > edge || own.any_nodata) {
        info.black = true;
        return info;
    }
    const RangeStats light_side = range_stats(g.row(v - 1), g.W, lo0, lo0 + 1.0 + 2 * kEpsilonU);
    const RangeStats p_side = range_stats(g.row(v + 1), g.W, lo2, lo2 + 1.0 + 2 * kEpsilonU);
    if (light_side.any_nodata || p_side.any_nodata) {
        info.black = true;
        return info;
    }
    // Quick rejections from cell bounds: A or B is below -delta everywhere.
    const double s = geo.light.s;
    if (own.cell_max - light_side.cell_min + s < -geo.delta ||
        own.cell_max - p_side.cell_min - s < -geo.delta)
        return info;
    info.black = has_silhouette(g, geo, beam, v);
    return info;
}

void classify_line(const CanonicalGrid& g, const SMapGeometry& geo, int v, std::uint8_t* colour) {
    for (int t = 0; t < geo.stride; ++t) {
        const int beam = t - geo.floor_luv[v] - kColumnOffset;
        colour[t] = classify_element(g, geo, beam, v).black ? 1 : 0;
    }
}

}  // namespace hillshadow::core
