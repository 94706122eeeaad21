#version 450
// The device's double-precision add, subtract, multiply and floor on pairs the host chose
// (vulkan/arithmetic_check.hpp): each result is compared, bit for bit, with the CPU's IEEE-754
// one before any exact shader runs, since Vulkan itself asks of doubles only single precision.
#extension GL_EXT_buffer_reference : require
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Mirrors vulkan::ArithmeticPush (shader_interface.hpp).
layout(push_constant, std430) uniform Push {
    Doubles a, b;     // the operands, count of each
    Doubles results;  // 4 per pair: a + b, a - b, a * b, floor(a)
    uint count;
} pc;

void main() {
    const uint i = linear_id();
    if (i >= pc.count) return;
    precise double x = pc.a.d[i];
    precise double y = pc.b.d[i];
    precise double sum = x + y;
    precise double difference = x - y;
    precise double product = x * y;
    pc.results.d[4u * i] = sum;
    pc.results.d[4u * i + 1u] = difference;
    pc.results.d[4u * i + 2u] = product;
    pc.results.d[4u * i + 3u] = floor(x);
}
