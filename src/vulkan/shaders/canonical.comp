#version 450
// The canonical-frame transform (core/canonical.hpp): canonical cell (u, v) takes the original
// cell (x, y) given by canonical_to_original. Copied as bits, so nodata NaNs stay untouched.
#extension GL_EXT_buffer_reference : require
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Mirrors vulkan::TransformPush (shader_interface.hpp).
layout(push_constant, std430) uniform Push {
    Words dem;   // original layout, width x height
    Words grid;  // canonical layout, W x N
    int width, height, W, N;
    int transpose, flip_u, flip_v;
} pc;

void main() {
    const uint id = linear_id();
    if (id >= uint(pc.W) * uint(pc.N)) return;
    const int u = int(id % uint(pc.W)), v = int(id / uint(pc.W));
    const int uu = pc.flip_u != 0 ? pc.W - 1 - u : u;
    const int vv = pc.flip_v != 0 ? pc.N - 1 - v : v;
    const int x = pc.transpose != 0 ? vv : uu;
    const int y = pc.transpose != 0 ? uu : vv;
    pc.grid.w[id] = pc.dem.w[uint(y) * uint(pc.width) + uint(x)];
}
