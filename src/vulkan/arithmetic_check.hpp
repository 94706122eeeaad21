// Whether a Vulkan device rounds double precision as the exact shaders need: add, subtract and
// multiply correctly rounded (IEEE-754, to nearest even), floor exact. Vulkan does not promise
// it (of doubles it asks only single precision's accuracy), and the masks and horizons are the
// CPU's bit for bit only where it holds, so each engine checks its device when it starts.
#pragma once

#include "vulkan/context.hpp"

namespace hillshadow::vulkan {

/// Runs a few thousand operand pairs (random full-mantissa values over many magnitudes, and
/// halfway cases of the rounding) on the device and compares every result's bits with the
/// CPU's. @exception Error naming the device and the first operation it rounded otherwise.
void check_double_arithmetic(Context& ctx);

}  // namespace hillshadow::vulkan
