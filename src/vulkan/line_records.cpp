#include "vulkan/line_records.hpp"

#include <algorithm>
#include <limits>

namespace hillshadow::vulkan {

namespace {

/// The beams b whose three segments on lines v-1, v, v+1 lie inside the map with the +1 cell
/// the interpolation reads: core's interior_beams without the block clamp.
void interior_range(const core::SMapGeometry& geo, const core::LinePlan& plan, int v, shader::LineRecord& r) {
    int lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
    for (int k = 0; k < 3; ++k) {
        const int f = geo.floor_luv[v - 1 + k];
        lo = std::max(lo, -f - plan.first_cell[k]);
        hi = std::min(hi, geo.W - 1 - f - plan.last_cell[k] + 1);
    }
    r.interior_lo = lo;
    r.interior_hi = hi;
}

}  // namespace

core::SMapGeometry geometry_for_range(int W, int N, bool has_valid, float lo, float hi, const core::RayLight& light) {
    core::CanonicalGrid range;
    range.W = W;
    range.N = N;
    // A grid without cells: make_geometry takes the range as recorded (none: no valid cell).
    if (has_valid) {
        range.min_height = lo;
        range.max_height = hi;
    }
    return core::make_geometry(range, light);
}

std::vector<shader::LineRecord> line_records(const core::SMapGeometry& geo) {
    std::vector<shader::LineRecord> records(std::size_t(geo.N));
    for (int v = 0; v < geo.N; ++v) {
        shader::LineRecord& r = records[std::size_t(v)];
        r = shader::LineRecord{};
        r.luv = geo.luv[v];
        r.floor_luv = geo.floor_luv[v];
        r.interior_lo = 1;  // empty: the first and last lines take the general path
        r.interior_hi = 0;
        if (v < 1 || v > geo.N - 2) continue;
        const core::LinePlan& plan = geo.plans[v];
        r.cuts = plan.cuts;
        for (int j = 0; j < plan.cuts; ++j) {
            r.t[j] = plan.t[j];
            for (int k = 0; k < 3; ++k) {
                r.weight[j * 3 + k] = plan.weight[j][k];
                r.cell[j * 3 + k] = plan.cell[j][k];
            }
        }
        interior_range(geo, plan, v, r);
    }
    return records;
}

}  // namespace hillshadow::vulkan
