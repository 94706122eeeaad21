// Per-line geometry of one light for the sweep shader, taken from core::make_geometry so that
// the device classifies with exactly the CPU's cut plans and tolerance.
#pragma once

#include <vector>

#include "core/smap.hpp"
#include "vulkan/shader_constants.h"

namespace hillshadow::vulkan {

/// The geometry core::make_geometry gives a W x N canonical grid whose valid heights span
/// [lo, hi] (has_valid = false: all nodata). make_geometry reads the heights only for their
/// range (the tolerance delta), so the two extremes stand in for the grid: the device holds
/// the grid and the host needs no canonical copy.
core::SMapGeometry geometry_for_range(int W, int N, bool has_valid, float lo, float hi, const core::RayLight& light);

/// One record per canonical line (shader_constants.h), with the beams classify_block sends to
/// its fast path.
std::vector<shader::LineRecord> line_records(const core::SMapGeometry& geo);

}  // namespace hillshadow::vulkan
