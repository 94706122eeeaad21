// Declarations shared by the hillshadow compute shaders. Every buffer is reached through a
// device address held in the push constants (no descriptor sets, and no per-binding size
// limit: a DEM of any size the device can allocate works).
//
// Exactness: the sample arithmetic is done in double precision on `precise` variables (SPIR-V
// NoContraction: no fused multiply-add), with the expressions of core/ray.hpp in the same
// order, so that a sample gives the same double here as on the CPU. That rests on the device's
// double-precision add, subtract and multiply being IEEE-754's correctly rounded ones (floor
// is exact): what GPUs with shaderFloat64 and llvmpipe do, though Vulkan itself asks of double
// precision only that it be at least as precise as single. So every engine first checks its
// device (vulkan/arithmetic_check.hpp) and refuses one that rounds otherwise; the tests compare
// the device's bits with the CPU's. Division is never relied on (shaders/horizon.comp).
// Nodata is recognised from the bits of the stored float, never from NaN arithmetic, which
// Vulkan does not require to follow IEEE-754.
#ifndef HILLSHADOW_COMMON_GLSL
#define HILLSHADOW_COMMON_GLSL

#include "shader_constants.h"

layout(buffer_reference, std430, buffer_reference_align = 4) buffer Floats { float h[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Words { uint w[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Ints { int i[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) buffer Doubles { double d[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) buffer Lines { LineRecord line[]; };

// The workgroup size is specialization constant 0 (set by the host from shader_constants.h).
layout(local_size_x_id = 0) in;

// Invocation index over a 2-D dispatch (the host splits large dispatches over y because
// maxComputeWorkGroupCount[0] can be as low as 65535).
uint linear_id() {
    return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * gl_WorkGroupSize.x +
           gl_LocalInvocationID.x;
}

// NaN test on the stored bits: true for the nodata cells of the DEM.
bool is_nodata(float x) { return (floatBitsToUint(x) & 0x7fffffffu) > 0x7f800000u; }

#endif
