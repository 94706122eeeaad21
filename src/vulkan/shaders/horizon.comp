#version 450
// The horizon walk of a grid point (core::horizon_slope's samples, skipped as the CPU's
// grid_point_horizon skips them: by the sheared pyramid's runs and the lines' highest cells),
// one invocation per grid point of a canonical rectangle. core/horizon.hpp derives the walk;
// vulkan/horizon_device.hpp says what the host does with the answer.
//
// Exactness without the device's division. The shaders take the device's double-precision add,
// subtract and multiply to be correctly rounded (common.glsl), and nothing of its division,
// which Vulkan asks to be only as precise as single precision. So the device never decides
// with a quotient:
//  * which sample has the highest slope (h - w) / k is decided by the products a K and A k
//    (a = h - w, k > 0), each within 2^-53 of its value: a difference beyond 2^-50 of their
//    sizes is certain; anything closer is a tie, and the host casts that ray itself;
//  * the band's floor, a quotient, only prunes: it is lowered by 2^-18 of the slope (the device
//    may divide as badly as single precision does, 2^-22), so that every sample and run the
//    CPU's floor keeps is kept here too, and a run or sample is dropped only when a product
//    says it is below with certainty.
// The samples kept above the floor give the bounds of the candidates that the host's angle
// needs (their nearest line and highest |h|): a superset of the CPU's candidates, so bounds that
// are never tighter than the CPU's, and where they cannot decide the host casts the ray again.
// The highest sample's a = h - w is the CPU's own double (same samples, same operations): the
// host divides it by k as the CPU does.
#extension GL_EXT_buffer_reference : require
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Mirrors vulkan::HorizonPush (shader_interface.hpp).
layout(push_constant, std430) uniform Push {
    Floats grid;     // canonical heights, W x N
    Ints shift;      // core::LineSteps::shift, per distance d
    Doubles frac;    // core::LineSteps::frac
    Floats up_to;    // ShearedPyramid::up_to, per line (-FLT_MAX for no valid cell)
    Floats levels;   // ShearedPyramid::levels, one after another (-FLT_MAX for none)
    Ints offsets;    // per level from first_level: its first float in `levels`
    Doubles rays;    // 4 per point (vulkan::DeviceRay): a, k (negative: a tie), nearest candidate k, highest |h|
    Ints status;     // kStatusLoopCut
    double above_ground, highest;  // highest: the grid's highest valid cell (the band's)
    int W, N, u0, v0, rect_W, rect_N;
    int F, columns, stride, first_level_and_top;  // top level << 16 | first level
} pc;

const double kRelativeProduct = double(1) / double(1u << 25) / double(1u << 25);  // 2^-50
const double kFloorSlack = double(1) / double(1u << 18);                      // 2^-18

// The pyramid's value at level j, row r, sheared column col (kPad columns on either side).
float level_at(int j, int r, int col) {
    const int first = pc.first_level_and_top & 0xffff;
    return pc.levels.h[uint(pc.offsets.i[j - first]) + uint(r) * uint(pc.stride) + uint(col + kHorizonPad)];
}

// Whether every slope of a run whose cells are at most M lies certainly below the floor f:
// rise / k_near < f for a rise >= 0, rise / k_far < f below (core::horizon_walk::below_band).
bool certainly_below(double M, double w, double k_near, double k_far, double f) {
    precise double rise = M - w;
    if (rise >= 0.0) {
        if (!(f > 0.0)) return false;
        precise double line = f * k_near;
        return rise < line * (1.0 - kRelativeProduct);
    }
    if (f >= 0.0) return true;
    precise double line = f * k_far;
    return rise < line * (1.0 + kRelativeProduct);
}

// The band's floor below a best slope A / K (core::horizon_band), lowered by the slack of the
// device's division and constants: a quotient within 2^-22 of the CPU's, a band within 2^-10.
double floor_of(double A, double K, double w) {
    precise double t = A / K;
    precise double band = abs(t) * kBandOfSlope + (abs(w) + abs(pc.highest)) * kBandOfHeights + 1e-300lf;
    precise double lowered = t - band * (1.0 + double(1) / double(1024)) - abs(t) * kFloorSlack;
    return lowered;
}

// The sample of height h at line distance k: its interpolation as core::sample_height.
double sample_height(int line, int cell, double frac, out bool valid) {
    const uint row = uint(line) * uint(pc.W);
    const float c0 = pc.grid.h[row + uint(cell)];
    valid = !is_nodata(c0);
    precise double h0 = double(c0);
    if (frac == 0.0) return h0;
    const float c1 = pc.grid.h[row + uint(cell) + 1u];
    valid = valid && !is_nodata(c1);
    precise double h = h0 + frac * (double(c1) - h0);
    return h;
}

// The largest aligned run of lines from line vs (k steps from the point) in which no sample of
// the ray, whose sheared columns are lo .. hi, can reach the floor f; 0 for none (the CPU's
// skippable_run, with `reach` the level to try first, carried between calls).
int skippable_run(int vs, double k, double w, double f, int lo, int hi, inout int reach) {
    const int first = pc.first_level_and_top & 0xffff, top = pc.first_level_and_top >> 16;
    const int j_top = min(min(findLSB(uint(vs + 1)), top), reach);
    for (int j = j_top; j >= first; --j) {
        const int r = vs >> j;
        float M = level_at(j, r, lo);
        for (int col = lo + 1; col <= hi; ++col) M = max(M, level_at(j, r, col));
        if (certainly_below(double(M), w, k, k + double((1 << j) - 1), f)) {
            reach = j + 1;
            return 1 << j;
        }
    }
    reach = max(first, j_top);
    return 0;
}

// What a walk has found: the highest sample's rise A at distance K (have: one was kept), whether
// another came within the products' rounding of it, the floor, and the kept samples' bounds.
struct Best {
    bool have, tie;
    double A, K, f, nearest, tallest;
};

// Sample h at distance k into the walk (it is not certainly below the floor).
void take_sample(inout Best b, double h, double k, double w) {
    precise double a = h - w;
    if (!b.have) {
        b.have = true;
        b.A = a;
        b.K = k;
        b.f = floor_of(a, k, w);
    } else {
        precise double mine = a * b.K, best = b.A * k;
        precise double size = abs(mine) + abs(best);
        if (a == 0.0 && b.A == 0.0) {
            // both level with the point: the same slope, 0, exactly
        } else if (mine - best > size * kRelativeProduct) {
            b.A = a;
            b.K = k;
            b.f = max(b.f, floor_of(a, k, w));
        } else if (!(best - mine > size * kRelativeProduct)) {
            b.tie = true;
        }
    }
    b.nearest = min(b.nearest, k);
    b.tallest = max(b.tallest, abs(h));
}

void main() {
    const uint id = linear_id();
    if (id >= uint(pc.rect_W) * uint(pc.rect_N)) return;
    const int u = pc.u0 + int(id % uint(pc.rect_W)), v = pc.v0 + int(id / uint(pc.rect_W));
    const float own = pc.grid.h[uint(v) * uint(pc.W) + uint(u)];
    const uint slot = 4u * id;
    if (is_nodata(own)) {  // the host writes nodata
        for (uint i = 0u; i < 4u; ++i) pc.rays.d[slot + i] = 0.0;
        return;
    }
    precise double w = double(own) + pc.above_ground;
    const int centre = u + pc.F - pc.shift.i[v];
    const int lo = max(0, centre - 2), hi = min(pc.columns - 1, centre + 2);

    Best b = Best(false, false, 0.0, 0.0, 0.0, double(pc.N) + 1.0, 0.0);
    bool ended = false;
    int reach = (pc.first_level_and_top & 0xffff) + 2;
    int d = 1;
    // Each turn samples a line or skips a run, so N turns always suffice: leaving by the
    // bound means the device cut the loop short (kStatusLoopCut).
    for (int turn = 0; turn <= pc.N; ++turn) {
        if (d > v) { ended = true; break; }
        const int vs = v - d;
        const int cell = u - pc.shift.i[d];
        const double fr = pc.frac.d[d];
        if (!(cell >= 0 && (cell < pc.W - 1 || (cell == pc.W - 1 && fr == 0.0)))) {  // off the map (inside_row)
            ended = true;
            break;
        }
        const double k = double(d);
        if (b.have) {
            if (certainly_below(double(pc.up_to.h[vs]), w, k, double(v), b.f)) { ended = true; break; }
            const int run = skippable_run(vs, k, w, b.f, lo, hi, reach);
            if (run > 0) { d += run; continue; }
        }
        bool valid;
        precise double h = sample_height(vs, cell, fr, valid);
        if (valid && !(b.have && certainly_below(h, w, k, k, b.f))) take_sample(b, h, k, w);
        ++d;
    }
    if (!ended) atomicOr(pc.status.i[kStatusLoopCut], 1);
    pc.rays.d[slot] = b.A;
    pc.rays.d[slot + 1u] = b.have ? (b.tie ? -b.K : b.K) : 0.0;
    pc.rays.d[slot + 2u] = b.nearest;
    pc.rays.d[slot + 3u] = b.tallest;
}
