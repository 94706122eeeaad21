// Pass0 of the SMap: the exact, conservative classification of core/smap_classify.cpp, element
// by element, with the same cut plans (the host uploads core::make_geometry's LinePlans), the
// same tolerances and the same double expressions in the same order. So every element gets
// the colour and the q bounds the CPU gives it, and the links built from them are the CPU's.
// (Only conservatism matters for the masks; equality makes the links checkable one by one.)
// Deviations, none of which changes a decision: +-kHuge stands in for +-infinity, and nodata
// is found from the cells' bits where the CPU watches NaN propagate.
//
// The including shader's push constants `pc` provide grid, lines, W, N, s and delta.
#ifndef HILLSHADOW_CLASSIFY_GLSL
#define HILLSHADOW_CLASSIFY_GLSL

struct ElementInfo {
    bool black;
    double q_hi;  // upper bound of q on the segment
    double q_lo;  // lower bound (-kHuge: nodata touched)
};

float cell_at(int line, int i) { return pc.grid.h[uint(line) * uint(pc.W) + uint(i)]; }

// std::min / std::max exactly as the CPU evaluates them (which argument wins a tie matters
// only for the sign of a zero, but costs nothing to keep).
double min_of(double a, double b) { return b < a ? b : a; }
double max_of(double a, double b) { return a < b ? b : a; }

// Linear interpolation restricted to cells i and i+1 of `line` (i+1 unused when u == i).
double interpolate_in_cell(int line, int i, double u) {
    precise double h0 = double(cell_at(line, i));
    precise double f = u - double(i);
    if (f == 0.0LF) return h0;
    precise double h = h0 + f * (double(cell_at(line, i + 1)) - h0);
    return h;
}

// Interpolated height at an interval end; valid = false when a touched cell is nodata.
double height_at(int line, double u, out bool valid) {
    const int i = clamp(int(floor(u)), 0, pc.W - 1);
    const float c0 = cell_at(line, i);
    valid = !is_nodata(c0);
    if (i == pc.W - 1) return double(c0);
    precise double f = u - double(i);
    if (f == 0.0LF) return double(c0);
    const float c1 = cell_at(line, i + 1);
    valid = valid && !is_nodata(c1);
    precise double h0 = double(c0);
    precise double h = h0 + f * (double(c1) - h0);
    return h;
}

// What one line's heights do over a u-interval [lo, hi] (already inside [0, W-1]).
struct RangeStats {
    bool any_valid;
    bool any_nodata;
    double cell_min, cell_max;  // of the valid touched cells
    double min_h, max_h;        // of the interpolated heights (min_h = -kHuge with nodata)
};

RangeStats range_stats(int line, double lo, double hi) {
    RangeStats r = RangeStats(false, false, kHuge, -kHuge, kHuge, -kHuge);
    const int first = max(0, int(floor(lo)));
    const int last = min(pc.W - 1, int(ceil(hi)));
    for (int i = first; i <= last; ++i) {
        const float c = cell_at(line, i);
        if (is_nodata(c)) {
            r.any_nodata = true;
            continue;
        }
        const double h = double(c);
        r.any_valid = true;
        r.cell_min = min_of(r.cell_min, h);
        r.cell_max = max_of(r.cell_max, h);
        // A piecewise-linear function takes its extremes at kinks or at the interval ends.
        if (double(i) > lo && double(i) < hi) {
            r.min_h = min_of(r.min_h, h);
            r.max_h = max_of(r.max_h, h);
        }
    }
    for (int end = 0; end < 2; ++end) {
        bool valid;
        const double h = height_at(line, end == 0 ? lo : hi, valid);
        if (!valid) continue;
        r.min_h = min_of(r.min_h, h);
        r.max_h = max_of(r.max_h, h);
    }
    if (r.any_nodata) r.min_h = -kHuge;
    return r;
}

// The interval [x, y] of lambda in [0, 1] where a + lambda (b - a) >= -delta (empty: x > y).
dvec2 feasible(double a, double b) {
    const bool ok_a = a >= -pc.delta, ok_b = b >= -pc.delta;
    if (ok_a && ok_b) return dvec2(0.0LF, 1.0LF);
    if (!ok_a && !ok_b) return dvec2(1.0LF, 0.0LF);
    precise double root = (-pc.delta - a) / (b - a);
    return ok_a ? dvec2(0.0LF, root) : dvec2(root, 1.0LF);
}

// Both conditions hold at a common lambda, with a small slack: Black when in doubt.
bool intervals_meet(dvec2 a, dvec2 b) {
    precise double upper = min_of(a.y, b.y) + kLambdaSlack;
    return max_of(a.x, b.x) <= upper;
}

// has_silhouette of the CPU, for an element whose three segments lie inside the map and touch
// no nodata: is there a t in [-eps, 1+eps] with A(t) = h1 - h0 + s >= -delta and
// B(t) = h1 - h2 - s >= -delta? The three heights are linear between kinks.
bool has_silhouette(int beam, int v) {
    precise double base[3];
    for (int k = 0; k < 3; ++k) base[k] = double(beam) + pc.lines.line[v - 1 + k].luv;
    double cuts[kMaxSilhouetteCuts];
    int n = 0;
    cuts[n++] = -kEpsilonU;
    cuts[n++] = 1.0LF + kEpsilonU;
    for (int k = 0; k < 3; ++k) {
        precise double m = ceil(base[k] - kEpsilonU);
        for (precise double end = base[k] + 1.0LF + kEpsilonU; m < end; m += 1.0LF) {
            precise double t = m - base[k];
            if (t > -kEpsilonU && t < 1.0LF + kEpsilonU) cuts[n++] = t;
        }
    }
    for (int i = 1; i < n; ++i)  // insertion sort: the same order as std::sort of the values
        for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) {
            const double swap = cuts[j];
            cuts[j] = cuts[j - 1];
            cuts[j - 1] = swap;
        }
    for (int k = 0; k + 1 < n; ++k) {
        const double ta = cuts[k], tb = cuts[k + 1];
        if (!(tb > ta)) continue;
        precise double tm = 0.5LF * (ta + tb);
        precise double ha[3], hb[3];
        for (int line = 0; line < 3; ++line) {
            const int cell = clamp(int(floor(base[line] + tm)), 0, pc.W - 2);
            ha[line] = interpolate_in_cell(v - 1 + line, cell, base[line] + ta);
            hb[line] = interpolate_in_cell(v - 1 + line, cell, base[line] + tb);
        }
        precise double a0 = ha[1] - ha[0] + pc.s, a1 = hb[1] - hb[0] + pc.s;
        precise double b0 = ha[1] - ha[2] - pc.s, b1 = hb[1] - hb[2] - pc.s;
        if (intervals_meet(feasible(a0, a1), feasible(b0, b1))) return true;
    }
    return false;
}

// classify_element_general: elements at the map edge or near nodata get the conservative
// rules, the others the exact test.
ElementInfo classify_general(int beam, int v) {
    ElementInfo info = ElementInfo(false, -kHuge, -kHuge);
    precise double lo = double(beam) + pc.lines.line[v].luv - kEpsilonU;
    precise double hi = double(beam) + pc.lines.line[v].luv + 1.0LF + kEpsilonU;
    const double edge = double(pc.W - 1);
    if (hi < 0.0LF || lo > edge) return info;  // segment off the map: never sampled
    const RangeStats own = range_stats(v, max_of(lo, 0.0LF), min_of(hi, edge));
    if (!own.any_valid) return info;  // every sample here touches nodata: none can occlude
    precise double sv = pc.s * double(v);
    precise double q_hi = own.max_h + sv, q_lo = own.min_h + sv;
    info.q_hi = q_hi;
    info.q_lo = q_lo;

    const int v_light = v > 0 ? v - 1 : v, v_p = v + 1 < pc.N ? v + 1 : v;
    precise double lo0 = double(beam) + pc.lines.line[v_light].luv - kEpsilonU;
    precise double lo2 = double(beam) + pc.lines.line[v_p].luv - kEpsilonU;
    precise double hi0 = lo0 + 1.0LF + 2.0LF * kEpsilonU;
    precise double hi2 = lo2 + 1.0LF + 2.0LF * kEpsilonU;
    if (v == 0 || v == pc.N - 1 || lo < 0.0LF || hi > edge || lo0 < 0.0LF || hi0 > edge ||
        lo2 < 0.0LF || hi2 > edge || own.any_nodata) {
        info.black = true;
        return info;
    }
    const RangeStats light_side = range_stats(v - 1, lo0, hi0);
    const RangeStats p_side = range_stats(v + 1, lo2, hi2);
    if (light_side.any_nodata || p_side.any_nodata) {
        info.black = true;
        return info;
    }
    // Quick rejections from cell bounds: A or B is below -delta everywhere.
    precise double a_bound = own.cell_max - light_side.cell_min + pc.s;
    precise double b_bound = own.cell_max - p_side.cell_min - pc.s;
    if (a_bound < -pc.delta || b_bound < -pc.delta) return info;
    info.black = has_silhouette(beam, v);
    return info;
}

// The fast path of core::classify_block for one element (three segments inside the map): A
// and B at the plan's cut points decide. Returns false when a touched cell is nodata (the CPU
// sees NaN in its sums and takes the general path).
bool classify_interior(int beam, int v, out ElementInfo info) {
    const int c0 = beam + pc.lines.line[v - 1].floor_luv;
    const int c1 = beam + pc.lines.line[v].floor_luv;
    const int c2 = beam + pc.lines.line[v + 1].floor_luv;
    const int cuts = pc.lines.line[v].cuts;
    precise double A[kMaxCuts], B[kMaxCuts];
    precise double own_min = kHuge, own_max = -kHuge, a_max = -kHuge, b_max = -kHuge;
    bool nodata = false;
    for (int j = 0; j < cuts; ++j) {
        const int i0 = c0 + pc.lines.line[v].cell[j * 3 + 0];
        const int i1 = c1 + pc.lines.line[v].cell[j * 3 + 1];
        const int i2 = c2 + pc.lines.line[v].cell[j * 3 + 2];
        const float fx0 = cell_at(v - 1, i0), fy0 = cell_at(v - 1, i0 + 1);
        const float fx1 = cell_at(v, i1), fy1 = cell_at(v, i1 + 1);
        const float fx2 = cell_at(v + 1, i2), fy2 = cell_at(v + 1, i2 + 1);
        nodata = nodata || is_nodata(fx0) || is_nodata(fy0) || is_nodata(fx1) || is_nodata(fy1) ||
                 is_nodata(fx2) || is_nodata(fy2);
        precise double x0 = double(fx0), y0 = double(fy0);
        precise double x1 = double(fx1), y1 = double(fy1);
        precise double x2 = double(fx2), y2 = double(fy2);
        precise double h0 = x0 + pc.lines.line[v].weight[j * 3 + 0] * (y0 - x0);
        precise double h1 = x1 + pc.lines.line[v].weight[j * 3 + 1] * (y1 - x1);
        precise double h2 = x2 + pc.lines.line[v].weight[j * 3 + 2] * (y2 - x2);
        precise double a = h1 - h0 + pc.s;
        precise double b = h1 - h2 - pc.s;
        A[j] = a;
        B[j] = b;
        own_min = h1 < own_min ? h1 : own_min;
        own_max = h1 > own_max ? h1 : own_max;
        a_max = a > a_max ? a : a_max;
        b_max = b > b_max ? b : b_max;
    }
    if (nodata) return false;
    precise double sv = pc.s * double(v);
    // The own line's kinks are all cuts, so its extremes over the segment are at cuts.
    precise double q_hi = own_max + sv, q_lo = own_min + sv;
    info = ElementInfo(false, q_hi, q_lo);
    if (a_max < -pc.delta || b_max < -pc.delta) return true;
    bool both = false;  // both conditions hold at some cut
    for (int j = 0; j < cuts && !both; ++j) both = A[j] >= -pc.delta && B[j] >= -pc.delta;
    for (int j = 0; j + 1 < cuts && !both; ++j)  // pieces_have_silhouette
        both = intervals_meet(feasible(A[j], A[j + 1]), feasible(B[j], B[j + 1]));
    info.black = both;
    return true;
}

// Pass0 for element (beam, v): the CPU's choice of path, then that path.
ElementInfo classify_element(int beam, int v) {
    ElementInfo info;
    if (beam >= pc.lines.line[v].interior_lo && beam < pc.lines.line[v].interior_hi &&
        classify_interior(beam, v, info))
        return info;
    return classify_general(beam, v);
}

#endif
