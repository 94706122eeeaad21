#version 450
// The per-pixel query of the SMap (core::smap_is_shadowed with grid_point = true): every pixel
// centre at its own height, following the NextV links of its beam. One invocation writes four
// consecutive mask bytes of the original layout as one word.
#extension GL_EXT_buffer_reference : require
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Mirrors vulkan::QueryPush (shader_interface.hpp).
layout(push_constant, std430) uniform Push {
    Floats grid;    // canonical heights, W x N
    Ints floor_luv; // floor(Lu * v) per canonical row
    Ints next;      // the links, stride x N
    Words mask;     // original layout, 4 pixels per word (byte k = pixel 4 * word + k)
    Ints status;    // kStatusLoopCut
    double Lu, s, above_ground;  // above_ground: ShadowOptions::above_ground
    int width, height, W, N, stride;
    int transpose, flip_u, flip_v;
    uint words;
} pc;

// sample_height of core/ray.hpp at the sample (cell, frac) on canonical row `line` (inside
// the row), or `valid = false` when a touched cell is nodata (the CPU's NaN, which never
// occludes).
double sample_height(int line, int cell, double frac, out bool valid) {
    const uint row = uint(line) * uint(pc.W);
    const uint i = uint(cell);
    const float c0 = pc.grid.h[row + i];
    valid = !is_nodata(c0);
    precise double h0 = double(c0);
    if (frac == 0.0) return h0;
    const float c1 = pc.grid.h[row + i + 1];
    valid = valid && !is_nodata(c1);
    precise double h = h0 + frac * (double(c1) - h0);
    return h;
}

// The grid point (u, v) at height w: its own sample (T0) cannot be above it and is skipped.
// Sample positions as core::sample_position for a grid point: only the relative offset
// Lu * (v - line) is rounded (translation invariance, see core/ray.hpp SamplePos).
bool is_shadowed(int u, int v, double w) {
    precise double Pu = double(u);
    precise double Pv = double(v);
    precise double c = Pu - pc.Lu * Pv;
    const int beam = int(floor(c));
    int line = v;
    // Links go to strictly lower lines, so N steps always suffice: leaving the loop by its
    // bound means the device cut it short (kStatusLoopCut), never a legitimate end.
    for (int steps = 0; steps < pc.N; ++steps) {
        line = pc.next.i[uint(line) * uint(pc.stride) + uint(beam + pc.floor_luv.i[line] + kColumnOffset)];
        if (line == kNoLink) return false;
        precise double dv = double(v - line);
        precise double e = pc.Lu * dv;
        precise double up = ceil(e);
        const int cell = u - int(up);
        precise double frac = up - e;
        if (!(cell >= 0 && (cell < pc.W - 1 || (cell == pc.W - 1 && frac == 0.0)))) return false;  // inside_row
        precise double ws = w + pc.s * dv;  // ray_height
        bool valid;
        precise double hs = sample_height(line, cell, frac, valid);
        if (valid && hs > ws) return true;
    }
    atomicOr(pc.status.i[kStatusLoopCut], 1);
    return false;
}

uint pixel_value(uint index) {
    const int x = int(index % uint(pc.width)), y = int(index / uint(pc.width));
    const int uu = pc.transpose != 0 ? y : x;
    const int vv = pc.transpose != 0 ? x : y;
    const int u = pc.flip_u != 0 ? pc.W - 1 - uu : uu;
    const int v = pc.flip_v != 0 ? pc.N - 1 - vv : vv;
    const float h = pc.grid.h[uint(v) * uint(pc.W) + uint(u)];
    if (is_nodata(h)) return 255u;  // kMaskNodata
    precise double w = double(h) + pc.above_ground;
    return is_shadowed(u, v, w) ? 1u : 0u;  // kMaskShadow : kMaskLit
}

void main() {
    const uint word = linear_id();
    if (word >= pc.words) return;
    const uint pixels = uint(pc.width) * uint(pc.height);
    uint packed = 0u;
    for (uint k = 0u; k < uint(kPixelsPerQueryInvocation); ++k) {
        const uint index = word * uint(kPixelsPerQueryInvocation) + k;
        if (index < pixels) packed |= pixel_value(index) << (8u * k);
    }
    pc.mask.w[word] = packed;
}
