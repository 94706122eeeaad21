// hillshadow::earth_shadow_mask: one SMap run per frame of the real Earth (earth.hpp), each on
// its region's heights lowered by the frame's drop, its block's pixels written into the mask.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/earth_frame.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/points.hpp"
#include "hillshadow/tiles.hpp"

namespace hillshadow {

namespace {

PixelWindow moved(const PixelWindow& w, int dx, int dy) { return {w.x0 + dx, w.y0 + dy, w.width, w.height}; }

/// One canonical v-step toward the light in original pixels: (u, v) moves by (-Lu, -1), undone
/// through the octant's flips and transposition (light.hpp).
core::PixelStep light_step(const CanonicalLight& l) {
    const double du = l.octant.flip_u ? l.Lu : -l.Lu, dv = l.octant.flip_v ? 1.0 : -1.0;
    return l.octant.transpose ? core::PixelStep{dv, du} : core::PixelStep{du, dv};
}

/// Shadow wherever the sun is below the pixel's own horizon (core::sun_above_horizon): near
/// sunrise a frame's anchor may see the sun while pixels of its block do not.
void shade_below_horizon(const EarthFrame& f, const PixelWindow& block_in_input, std::vector<std::uint8_t>& part) {
    if (f.canonical.below_horizon) return;
    const core::PixelStep st = light_step(f.canonical);
    const core::DropForm drop{f.drop_cc, f.drop_cr, f.drop_rr};
    for (int r = 0; r < block_in_input.height; ++r)
        for (int c = 0; c < block_in_input.width; ++c) {
            std::uint8_t& m = part[std::size_t(r) * block_in_input.width + c];
            const double dc = double(block_in_input.x0 + c) - f.anchor_col, dr = double(block_in_input.y0 + r) - f.anchor_row;
            if (m == kMaskLit && !core::sun_above_horizon(drop, dc, dr, st.dx, st.dy, f.canonical.s)) m = kMaskShadow;
        }
}

/// One frame's part of the mask: its block's pixels, computed on its lowered region.
void frame_mask(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                const EarthFrame& f, const ShadowOptions& options, std::vector<std::uint8_t>& out) {
    const PixelWindow block = moved(f.block, -grid_x0, -grid_y0);
    const PixelWindow region = window_intersection(window_union(moved(f.region, -grid_x0, -grid_y0), block),
                                                   PixelWindow{0, 0, width, height});
    if (!region.contains(block)) throw Error("earth_shadow_mask: a frame's block is not inside the height grid");
    const core::DropForm drop{f.drop_cc, f.drop_cr, f.drop_rr};
    const std::vector<float> lowered = core::lowered_region(heights, width, region, std::int64_t(f.anchor_col) - grid_x0,
                                                            std::int64_t(f.anchor_row) - grid_y0, drop);
    ShadowEngine engine(lowered, region.width, region.height, options);
    engine.compute(f.canonical, moved(block, -region.x0, -region.y0), out);
    shade_below_horizon(f, f.block, out);
}

}  // namespace

void earth_shadow_mask(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                       const PixelWindow& target, const std::vector<EarthFrame>& frames, const ShadowOptions& options,
                       std::vector<std::uint8_t>& mask) {
    mask.assign(target.pixel_count(), kMaskNodata);
    std::size_t done = 0, total = 0;
    for (const EarthFrame& f : frames) total += f.block.pixel_count();
    std::vector<std::uint8_t> part;
    for (const EarthFrame& f : frames) {
        const PixelWindow block = moved(f.block, -grid_x0, -grid_y0);
        if (!target.contains(block)) throw Error("earth_shadow_mask: a frame's block is not inside the target");
        ShadowOptions o = options;
        if (options.progress)
            o.progress = [&, n = f.block.pixel_count()](double x) {
                options.progress((double(done) + x * double(n)) / double(std::max<std::size_t>(total, 1)));
            };
        frame_mask(heights, width, height, grid_x0, grid_y0, f, o, part);
        for (int r = 0; r < block.height; ++r)
            std::copy_n(part.data() + std::size_t(r) * block.width, block.width,
                        mask.data() + std::size_t(block.y0 - target.y0 + r) * target.width + (block.x0 - target.x0));
        done += f.block.pixel_count();
    }
    if (options.progress) options.progress(1.0);
}

void earth_point_states(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                        const std::vector<GroundPoint>& points, const std::vector<PointStatus>& status,
                        const std::vector<EarthFrame>& frames, const ShadowOptions& options, PointEngine engine,
                        std::vector<std::uint8_t>& states) {
    states.assign(points.size(), kMaskNodata);
    std::vector<std::uint8_t> part;
    for (const EarthFrame& f : frames) {
        const PixelWindow block = moved(f.block, -grid_x0, -grid_y0);
        std::vector<std::size_t> mine;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (status[i] == PointStatus::Ok &&
                block.contains({int(std::lround(points[i].col)), int(std::lround(points[i].row)), 1, 1}))
                mine.push_back(i);
        if (mine.empty()) continue;
        // A pixel more on every side: a point up to half a pixel beyond the block's centres
        // interpolates its ground from the cells there, as in the whole grid.
        const PixelWindow region = window_intersection(
            window_grown(window_union(moved(f.region, -grid_x0, -grid_y0), block), 1), PixelWindow{0, 0, width, height});
        const std::vector<float> lowered =
            core::lowered_region(heights, width, region, std::int64_t(f.anchor_col) - grid_x0,
                                 std::int64_t(f.anchor_row) - grid_y0, {f.drop_cc, f.drop_cr, f.drop_rr});
        std::vector<GroundPoint> local;
        for (std::size_t i : mine)
            local.push_back({points[i].col - region.x0, points[i].row - region.y0, points[i].above_ground});
        PointShadowEngine e(lowered, region.width, region.height, local, options, engine);
        e.compute(f.canonical, part);
        const core::PixelStep st = light_step(f.canonical);
        const core::DropForm drop{f.drop_cc, f.drop_cr, f.drop_rr};
        for (std::size_t k = 0; k < mine.size(); ++k) {
            const GroundPoint& p = points[mine[k]];
            const double dc = p.col + grid_x0 - f.anchor_col, dr = p.row + grid_y0 - f.anchor_row;
            const bool up = f.canonical.below_horizon || core::sun_above_horizon(drop, dc, dr, st.dx, st.dy, f.canonical.s);
            states[mine[k]] = part[k] == kMaskLit && !up ? kMaskShadow : part[k];
        }
    }
}

}  // namespace hillshadow
