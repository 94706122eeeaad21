#version 450
// Pass0 + NextV: core::build_links_for_beams with LinkKind::Improved (section 9 of the paper),
// one invocation per beam. The invocation sweeps its beam in increasing v (toward P),
// classifies each element (classify.glsl) and keeps the beam's Black lines with strictly
// decreasing q_hi on a stack in device memory, exactly as the CPU's BlackLineStack: the link
// of (beam, v) is the nearest stacked line with q_hi > q_lo(v) - 2 delta. Beams are
// independent, so this computes the CPU's links one for one.
//
// One dispatch covers the lines [band_begin, band_end) of every beam; the host dispatches the
// bands in order with barriers between them, and each beam's stack depth carries over in
// `depth` (its stack entries are in memory already). Bands keep every invocation's loop
// iterations bounded, whatever the grid size (see kStatusLoopCut).
//
// The stack of slot i holds entry d at d * slots + i (neighbouring beams, neighbouring
// addresses). A beam whose stack would outgrow `capacity` appends itself to the overflow list,
// marks itself dead and stops; the host then sweeps the listed beams again (from_list = 1)
// with capacity N, which no beam can outgrow.
#extension GL_EXT_buffer_reference : require
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Mirrors vulkan::SweepPush (shader_interface.hpp).
layout(push_constant, std430) uniform Push {
    Floats grid;      // canonical heights, W x N
    Lines lines;      // per-line geometry (shader_constants.h)
    Ints floor_luv;   // floor(Lu * v) per line, compact for the searches
    Ints next;        // out: the links, stride x N
    Doubles stack_q;  // capacity x slots
    Ints stack_v;     // capacity x slots
    Ints depth;       // per slot, between bands (kDead: overflowed)
    Ints status;      // kStatus* words, then the overflow list
    double s, delta;
    int W, N, stride, min_beam;
    uint slots, capacity;
    int list_offset, from_list;
    int band_begin, band_end;
} pc;

#include "classify.glsl"

const int kDead = -1;

// First line v with floor_luv[v] >= value, or N: floor(Lu * v) never decreases, so the lines
// where a beam is stored form one run.
int first_line_at_least(int value) {
    int lo = 0, hi = pc.N;
    while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (pc.floor_luv.i[mid] < value) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

// The lines [x, y) where `beam` is stored.
ivec2 stored_lines(int beam) {
    return ivec2(first_line_at_least(-beam - kColumnOffset), first_line_at_least(pc.stride - beam - kColumnOffset));
}

uint stack_index(uint depth) { return depth * pc.slots + linear_id(); }

// The nearest stacked line with q_hi > threshold, given that the top one is not: the q_hi
// decrease from the bottom, so those above the threshold are a prefix (partition point).
int search_below_top(uint depth, double threshold) {
    uint lo = 0u, hi = depth - 1u;
    while (lo < hi) {
        const uint mid = (lo + hi) / 2u;
        if (pc.stack_q.d[stack_index(mid)] > threshold) lo = mid + 1u;
        else hi = mid;
    }
    return lo == 0u ? kNoLink : pc.stack_v.i[stack_index(lo - 1u)];
}

// The lines this invocation walks in this band. The first sweep walks the lines of its whole
// workgroup in step (consecutive beams, whose runs both start and end earlier as the beam
// grows), so that a workgroup reads one line record at a time and neighbouring beams read
// neighbouring cells; each beam still visits exactly its own lines, in increasing v.
ivec2 walked_lines(uint slot, ivec2 own) {
    ivec2 walk = own;
    if (pc.from_list == 0) {
        const uint group_first = slot - gl_LocalInvocationID.x;
        const uint group_last = min(group_first + gl_WorkGroupSize.x, pc.slots) - 1u;
        walk = ivec2(stored_lines(pc.min_beam + int(group_last)).x, stored_lines(pc.min_beam + int(group_first)).y);
    }
    return ivec2(max(walk.x, pc.band_begin), min(walk.y, pc.band_end));
}

void main() {
    const uint slot = linear_id();
    if (slot >= pc.slots) return;
    uint depth = 0u;
    if (pc.band_begin > 0) {
        const int saved = pc.depth.i[slot];
        if (saved == kDead) return;
        depth = uint(saved);
    }
    const int beam = pc.from_list != 0 ? pc.status.i[kStatusOverflowList + pc.list_offset + int(slot)]
                                       : pc.min_beam + int(slot);
    const ivec2 own = stored_lines(beam);
    const ivec2 walk = walked_lines(slot, own);
    precise double slack = 2.0LF * pc.delta;

    double top_q = 0.0LF;  // the top entry, kept in registers
    int top_v = kNoLink;
    if (depth > 0u) {
        top_q = pc.stack_q.d[stack_index(depth - 1u)];
        top_v = pc.stack_v.i[stack_index(depth - 1u)];
    }
    int v = walk.x;
    for (; v < walk.y; ++v) {
        if (v < own.x || v >= own.y) continue;
        const ElementInfo info = classify_element(beam, v);
        precise double threshold = info.q_lo - slack;
        int link = kNoLink;
        if (depth > 0u) link = top_q > threshold ? top_v : search_below_top(depth, threshold);
        pc.next.i[uint(v) * uint(pc.stride) + uint(beam + pc.floor_luv.i[v] + kColumnOffset)] = link;
        if (!info.black) continue;
        // A line with a nearer line at least as high above it can never be a link target.
        while (depth > 0u && top_q <= info.q_hi) {
            --depth;
            if (depth > 0u) {
                top_q = pc.stack_q.d[stack_index(depth - 1u)];
                top_v = pc.stack_v.i[stack_index(depth - 1u)];
            }
        }
        if (depth == pc.capacity) {
            pc.depth.i[slot] = kDead;
            if (pc.from_list == 0)
                pc.status.i[kStatusOverflowList + atomicAdd(pc.status.i[kStatusOverflowCount], 1)] = beam;
            return;
        }
        pc.stack_q.d[stack_index(depth)] = info.q_hi;
        pc.stack_v.i[stack_index(depth)] = v;
        ++depth;
        top_q = info.q_hi;
        top_v = v;
    }
    if (v < walk.y) atomicOr(pc.status.i[kStatusLoopCut], 1);  // the device ended the loop early
    pc.depth.i[slot] = int(depth);
}
