// Horizons on the CPU (include/hillshadow/horizon.hpp): the core's ray horizon for every pixel of
// a window or every point, in one flat frame or in the real Earth's frames, and the angle each
// is written as.
#include "hillshadow/horizon.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

#include "core/canonical.hpp"
#include "core/earth_frame.hpp"
#include "core/horizon.hpp"
#include "cpu/cpu_backend.hpp"
#include "cpu/horizon_angle.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/points.hpp"
#include "hillshadow/tiles.hpp"
#include "vulkan/horizon_device.hpp"

namespace hillshadow {

namespace {

using cpu::AngleRule;
using cpu::angle_rule;
using cpu::exact_angle;
using cpu::settled_angle;
using cpu::tilted_angle;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

PixelWindow moved(const PixelWindow& w, int dx, int dy) { return {w.x0 + dx, w.y0 + dy, w.width, w.height}; }

/// A flat frame's direction: its canonical light (any altitude above the horizon gives the
/// same octant and Lu; the search replaces it) and the rule of its angles.
struct FlatDirection {
    CanonicalLight light;
    AngleRule rule;
    explicit FlatDirection(LightParams direction) {
        direction.altitude_deg = 45.0;
        light = canonical_light(direction);
        rule = angle_rule(direction, light);
    }
};

}  // namespace

/// The buffers a workspace keeps: the point queries' last lowered region (with what it was
/// lowered from; grid rows lower where they copy, FrameLowering) and the memory of the last
/// canonical copy, sheared pyramid and point queries' pyramid; and a Vulkan device.
struct HorizonWorkspace {
    struct Lowered {
        const float* grid = nullptr;
        int width = 0, height = 0, anchor_col = 0, anchor_row = 0;
        double drop[3] = {0, 0, 0};
        PixelWindow region;
        std::vector<float> heights;
        std::uint64_t generation = 0;  ///< counts the lowerings: heights' content changes with it
    } lowered;
    core::Buffer<float> canonical;
    core::ShearedPyramid sheared;
    /// HorizonEngine::Vulkan's device, made at the first frame that needs it.
    std::unique_ptr<vulkan::HorizonDevice> device;
    /// The point queries' canonical grid and square blocks. They depend on the grid and the
    /// octant alone, not on the direction within it, so the next direction of the same octant
    /// takes them as they are (16 directions: 8 copies and pyramids instead of 16).
    struct PointsKey {
        const float* source = nullptr;
        int width = 0, height = 0;
        Octant octant;
        std::uint64_t generation = 0;
        bool operator==(const PointsKey&) const = default;
    };
    std::optional<PointsKey> points_key;
    core::CanonicalGrid points_grid;
    core::MaxPyramid points;
};

std::shared_ptr<HorizonWorkspace> make_horizon_workspace() { return std::make_shared<HorizonWorkspace>(); }

namespace {
std::size_t device_band_points = std::size_t(1) << 22;  // 128 MB of the device's rays a band
}  // namespace

void cpu::set_horizon_device_band_points(std::size_t points) { device_band_points = std::max<std::size_t>(points, 1); }

namespace {

/// A real-Earth frame's terrain for its grid rows: the heights' region lowered by the frame's
/// drop from its anchor (region coordinates in the width-wide grid).
struct FrameLowering {
    const std::vector<float>& heights;
    int width;
    PixelWindow region;
    std::int64_t anchor_col, anchor_row;
    core::DropForm drop;
};

/// One frame's grid: the canonical copy of a grid for a direction, and for the sweep the
/// pyramid of its kind of queries (grid rows: the sheared one; points: square blocks). With a
/// workspace, its buffers come from there and go back when it is done.
struct FrameGrid {
    HorizonWorkspace* workspace;
    std::optional<HorizonWorkspace::PointsKey> points_key;  ///< set: the grid and pyramid go back to the workspace whole
    core::CanonicalGrid canonical;
    core::LineSteps steps;
    core::ShearedPyramid sheared;
    core::MaxPyramid pyramid;
    FrameGrid(const std::vector<float>& heights, int width, int height, const CanonicalLight& light, HorizonEngine e,
              bool grid_rows, HorizonWorkspace* ws = nullptr)
        : workspace(ws) {
        const bool sweep = e != HorizonEngine::Brute;  // the device walks the sweep's pyramid
        if (ws && sweep && !grid_rows) {
            points_key = HorizonWorkspace::PointsKey{heights.data(), width, height, light.octant, ws->lowered.generation};
            if (ws->points_key == points_key) {  // the last direction's octant, on the same grid
                canonical = std::move(ws->points_grid);
                pyramid = std::move(ws->points);
                return;
            }
            canonical = cpu::make_canonical_grid(heights, width, height, light.octant, &ws->points_grid.h);
            pyramid = core::build_max_pyramid(canonical, &ws->points);
            return;
        }
        canonical = cpu::make_canonical_grid(heights, width, height, light.octant, ws ? &ws->canonical : nullptr);
        if (!sweep) return;
        if (grid_rows) {
            steps = core::line_steps(light.Lu, canonical.N);
            sheared = core::build_sheared_pyramid(canonical, steps, ws ? &ws->sheared : nullptr);
        } else {
            pyramid = core::build_max_pyramid(canonical, nullptr);
        }
    }
    /// Grid rows of a real-Earth frame: the canonical copy made from the heights with the
    /// lowering computed where it is copied (core::lowered_canonical, as LoweredFrameMask does
    /// for masks), so that no lowered grid in the original layout is written and read again.
    /// The same cells bit for bit as the copy of a lowered region.
    FrameGrid(const FrameLowering& l, const CanonicalLight& light, HorizonEngine e, HorizonWorkspace* ws)
        : workspace(ws) {
        const core::CanonicalSize size = core::canonical_size(l.region.width, l.region.height, light.octant);
        canonical.W = size.W;
        canonical.N = size.N;
        if (ws) canonical.h = std::move(ws->canonical);
        canonical.h.resize(l.region.pixel_count());  // uninitialised: the copy writes every cell
        const core::CellRange range = core::lowered_canonical(l.heights, l.width, l.region, l.anchor_col, l.anchor_row,
                                                              l.drop, light.octant, canonical.h.data());
        canonical.min_height = range.lo;
        canonical.max_height = range.hi;
        canonical.may_have_nodata = range.nodata > 0;
        if (e == HorizonEngine::Brute) return;
        steps = core::line_steps(light.Lu, canonical.N);
        sheared = core::build_sheared_pyramid(canonical, steps, ws ? &ws->sheared : nullptr);
    }
    ~FrameGrid() {
        if (!workspace) return;
        if (points_key) {
            workspace->points_grid = std::move(canonical);
            workspace->points = std::move(pyramid);
            workspace->points_key = points_key;
            return;
        }
        if (!canonical.h.empty()) workspace->canonical = std::move(canonical.h);
        if (!sheared.levels.empty()) workspace->sheared = std::move(sheared);
    }
    FrameGrid(const FrameGrid&) = delete;
    FrameGrid& operator=(const FrameGrid&) = delete;
    /// The points' pyramid, null for the brute force (points take the CPU's sweep on Vulkan).
    const core::MaxPyramid* sweep(HorizonEngine e) const { return e != HorizonEngine::Brute ? &pyramid : nullptr; }
};

/// The tilt of a pixel's horizontal in a real-Earth frame (0 in a flat one): what the drop's
/// gradient adds to the ray's slope measured from the pixel (core::horizon_clearance at s = 0).
struct Tilt {
    bool earth = false;
    core::DropForm drop;
    core::PixelStep step;
    double anchor_col = 0, anchor_row = 0;  ///< in the grid's own coordinates
    double at(double col, double row) const {
        return earth ? core::horizon_clearance(drop, col - anchor_col, row - anchor_row, step.dx, step.dy, 0.0) : 0.0;
    }
};

/// The device of HorizonEngine::Vulkan, the workspace's (made there at first use).
vulkan::HorizonDevice& horizon_device(const HorizonOptions& options) {
    HorizonWorkspace* ws = options.workspace.get();
    if (!ws) throw Error("horizon: the Vulkan engine needs a workspace");  // horizon_angles gives one
    if (!ws->device) {
        cpu::require_vulkan_device();
        ws->device = std::make_unique<vulkan::HorizonDevice>(options.device);
    }
    return *ws->device;
}

/// options with a workspace where the Vulkan engine needs one to keep its device.
HorizonOptions with_device_workspace(const HorizonOptions& options) {
    HorizonOptions o = options;
    if (o.engine == HorizonEngine::Vulkan && !o.workspace) o.workspace = make_horizon_workspace();
    return o;
}

/// Grid point (u, v)'s ray cast on the CPU, as the sweep casts it (a row of one point).
core::HorizonRay host_ray(const FrameGrid& fg, int u, int v, double above_ground) {
    thread_local std::vector<core::HorizonRay> one;
    core::horizon_row(fg.canonical, fg.sheared, fg.steps, v, u, u + 1, above_ground, one);
    return one.front();
}

/// Row v's rays on the CPU for the points [u0, u0 + W) of rect: the sweep's row at once, or
/// the brute force point by point (a nodata point's slope NaN).
void cpu_row_rays(const FrameGrid& fg, double Lu, HorizonEngine engine, int v, const cpu::CanonicalRect& rect,
                  double above_ground, std::vector<core::HorizonRay>& rays) {
    if (engine == HorizonEngine::Sweep) {
        core::horizon_row(fg.canonical, fg.sheared, fg.steps, v, rect.u0, rect.u0 + rect.W, above_ground, rays);
        return;
    }
    for (int i = 0; i < rect.W; ++i) {
        const float h = fg.canonical.row(v)[rect.u0 + i];
        const core::QueryPoint P{double(rect.u0 + i), double(v), double(h) + above_ground};
        core::horizon_slope(fg.canonical, nullptr, Lu, P, rays[std::size_t(i)]);
        if (std::isnan(h)) rays[std::size_t(i)].slope = NAN;
    }
}

/// A ray's angle as written: NaN for nodata, the tilted angle on the real Earth, the flat one
/// (the query height w) otherwise.
float ray_angle(const core::HorizonRay& ray, const Tilt& tilt, double x, double y, double w, const AngleRule& rule) {
    if (std::isnan(ray.slope)) return kNaNf;
    return tilt.earth ? tilted_angle(ray.slope, tilt.at(x, y), rule) : exact_angle(ray, w, rule);
}

/// The horizons of `block` (a window of the width x height grid whose canonical copy fg
/// holds) into out, row r of the block at out + r * stride: canonical rows in parallel, each a
/// row at once (core::horizon_row) or, for the brute force, point by point, or on the Vulkan
/// device first, a band of rows at a time (its rays are 32 bytes a point); progress from the
/// calling thread. heights: the grid in its own layout, for the flat angle's query heights
/// (a real-Earth frame, whose angle is tilted_angle, needs none).
void block_horizons(const FrameGrid& fg, const float* heights, int width, int height, const CanonicalLight& light,
                    const AngleRule& rule, const Tilt& tilt, const PixelWindow& block, const HorizonOptions& options,
                    float* out, std::size_t stride, const std::function<void(double)>& progress) {
    if (!tilt.earth && !heights) throw Error("horizon: a flat frame's angles need its heights");
    const cpu::CanonicalRect rect =
        cpu::canonical_rect(block.x0, block.y0, block.width, block.height, width, height, light.octant);
    vulkan::HorizonDevice* device = nullptr;
    if (options.engine == HorizonEngine::Vulkan) {
        device = &horizon_device(options);
        device->load(fg.canonical, fg.steps, fg.sheared);
    }
    const int band = device ? int(std::clamp<std::size_t>(device_band_points / std::size_t(rect.W), 1, std::size_t(rect.N)))
                            : rect.N;
    std::vector<vulkan::DeviceRay> on_device;
    std::atomic<int> done{0};
    for (int r0 = 0; r0 < rect.N; r0 += band) {
        const int r1 = std::min(rect.N, r0 + band);
        if (device) device->rays({rect.u0, rect.v0 + r0, rect.W, r1 - r0}, options.above_ground, on_device);
#pragma omp parallel num_threads(cpu::resolve_threads(options.threads))
        {
            std::vector<core::HorizonRay> rays(std::size_t(rect.W));
#pragma omp for schedule(dynamic, 16)
            for (int r = r0; r < r1; ++r) {
                const int v = rect.v0 + r;
                if (!device) cpu_row_rays(fg, light.Lu, options.engine, v, rect, options.above_ground, rays);
                for (int i = 0; i < rect.W; ++i) {
                    int x = 0, y = 0;
                    core::canonical_to_original(rect.u0 + i, v, width, height, light.octant, x, y);
                    float& angle = out[std::size_t(y - block.y0) * stride + std::size_t(x - block.x0)];
                    const double w = tilt.earth ? 0.0
                                                : double(heights[std::size_t(y) * std::size_t(width) + std::size_t(x)]) +
                                                      options.above_ground;
                    if (device) {  // the device's ray where it settles the angle, else the CPU's cast
                        const vulkan::DeviceRay& d = on_device[std::size_t(r - r0) * std::size_t(rect.W) + std::size_t(i)];
                        std::optional<float> settled;
                        if (std::isnan(fg.canonical.row(v)[rect.u0 + i])) settled = kNaNf;
                        else settled = settled_angle(d, tilt.at(x, y), w, tilt.earth, rule);
                        if (settled) {
                            angle = *settled;
                            continue;
                        }
                        rays[std::size_t(i)] = host_ray(fg, rect.u0 + i, v, options.above_ground);
                    }
                    angle = ray_angle(rays[std::size_t(i)], tilt, x, y, w, rule);
                }
                const int finished = done.fetch_add(1, std::memory_order_relaxed) + 1;
                if (progress && omp_get_thread_num() == 0) progress(double(finished) / rect.N);
            }
        }
    }
}

void check_grid(const std::vector<float>& heights, int width, int height, double above_ground) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("horizon: the height grid does not match its size");
    if (!(above_ground >= 0 && std::isfinite(above_ground)))
        throw Error("horizon: the height above ground must be finite and >= 0");
}

/// A frame's terrain: its region (grid coordinates, clipped, the block included) lowered by
/// its drop, as EarthShadowEngine prepares it.
struct LoweredRegion {
    PixelWindow region;
    std::vector<float> heights;
    Tilt tilt;
};
/// A frame's region in the grid: its region and block, grown by margin, clipped.
PixelWindow frame_window(const EarthFrame& f, int width, int height, int grid_x0, int grid_y0, int margin) {
    const PixelWindow block = moved(f.block, -grid_x0, -grid_y0);
    const PixelWindow region = window_intersection(
        window_grown(window_union(moved(f.region, -grid_x0, -grid_y0), block), margin), PixelWindow{0, 0, width, height});
    if (!region.contains(block)) throw Error("horizon: a frame's block is not inside the height grid");
    return region;
}

core::DropForm drop_of(const EarthFrame& f) { return {f.drop_cc, f.drop_cr, f.drop_rr}; }

/// A frame's tilt over its region (the anchor in the region's coordinates).
Tilt frame_tilt(const EarthFrame& f, int grid_x0, int grid_y0, const PixelWindow& region) {
    return {true, drop_of(f), core::light_step(f.canonical),
            double(f.anchor_col - grid_x0 - region.x0), double(f.anchor_row - grid_y0 - region.y0)};
}

LoweredRegion lowered(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                      const EarthFrame& f, int margin) {
    LoweredRegion l;
    l.region = frame_window(f, width, height, grid_x0, grid_y0, margin);
    l.heights = core::lowered_region(heights, width, l.region, std::int64_t(f.anchor_col) - grid_x0,
                                     std::int64_t(f.anchor_row) - grid_y0, drop_of(f));
    l.tilt = frame_tilt(f, grid_x0, grid_y0, l.region);
    return l;
}

/// lowered(), its heights taken from the workspace where the last frame lowered the same
/// region of the same grid from the same anchor (the lowering depends on nothing else: on a
/// DEM of one block, every direction's), and left there for the next (keep_lowered).
LoweredRegion lowered_shared(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                             const EarthFrame& f, int margin, HorizonWorkspace* ws) {
    if (!ws) return lowered(heights, width, height, grid_x0, grid_y0, f, margin);
    HorizonWorkspace::Lowered& c = ws->lowered;
    const PixelWindow region = frame_window(f, width, height, grid_x0, grid_y0, margin);
    const int anchor_col = f.anchor_col - grid_x0, anchor_row = f.anchor_row - grid_y0;
    const bool same = c.grid == heights.data() && c.width == width && c.height == height && c.anchor_col == anchor_col &&
                      c.anchor_row == anchor_row && c.drop[0] == f.drop_cc && c.drop[1] == f.drop_cr &&
                      c.drop[2] == f.drop_rr && c.region == region && c.heights.size() == region.pixel_count();
    LoweredRegion l;
    if (same) {
        l.region = region;
        l.heights = std::move(c.heights);
        l.tilt = frame_tilt(f, grid_x0, grid_y0, region);
    } else {
        l = lowered(heights, width, height, grid_x0, grid_y0, f, margin);
    }
    c = {heights.data(), width, height, anchor_col, anchor_row, {f.drop_cc, f.drop_cr, f.drop_rr}, l.region, {},
         c.generation + (same ? 0 : 1)};
    return l;
}

/// Gives a frame's lowered heights back to the workspace (after lowered_shared).
void keep_lowered(LoweredRegion& l, HorizonWorkspace* ws) {
    if (ws) ws->lowered.heights = std::move(l.heights);
}

}  // namespace

void horizon_angles(const std::vector<float>& heights, int width, int height, const LightParams& direction,
                    const PixelWindow& target, const HorizonOptions& given, std::vector<float>& out) {
    const HorizonOptions options = with_device_workspace(given);
    check_grid(heights, width, height, options.above_ground);
    if (target.empty() || !PixelWindow{0, 0, width, height}.contains(target))
        throw Error("horizon: the target is not inside the height grid");
    const FlatDirection d(direction);
    out.assign(target.pixel_count(), kNaNf);
    const FrameGrid fg(heights, width, height, d.light, options.engine, true, options.workspace.get());
    block_horizons(fg, heights.data(), width, height, d.light, d.rule, Tilt{}, target, options, out.data(),
                   std::size_t(target.width), options.progress);
    if (options.progress) options.progress(1.0);
}

std::vector<EarthFrame> earth_horizon_frames(const Georef& georef, const PixelWindow& target, double true_azimuth_deg,
                                             const EarthModel& model, const LightParams& base, double max_distance_m) {
    EarthSun sun;
    sun.true_azimuth_deg = true_azimuth_deg;
    sun.altitude_deg = 45.0;
    sun.local_direction = true;
    std::vector<EarthFrame> frames = earth_frames(georef, target, sun, model, base, 0.0, 0.0);
    for (EarthFrame& f : frames) {
        const int steps = max_distance_m > 0 ? steps_for_distance(f.light, f.canonical, max_distance_m) + 1
                                             : std::numeric_limits<int>::max() / 4;
        f.region = shadow_context_window(f.block, f.canonical, steps);
    }
    return frames;
}

void earth_horizon_angles(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                          const PixelWindow& target, const std::vector<EarthFrame>& frames,
                          const HorizonOptions& given, std::vector<float>& out) {
    const HorizonOptions options = with_device_workspace(given);
    check_grid(heights, width, height, options.above_ground);
    out.assign(target.pixel_count(), kNaNf);
    std::size_t total = 0, done = 0;
    for (const EarthFrame& f : frames) total += f.block.pixel_count();
    for (const EarthFrame& f : frames) {
        const PixelWindow block = moved(f.block, -grid_x0, -grid_y0);
        if (!target.contains(block)) throw Error("horizon: a frame's block is not inside the target");
        const PixelWindow region = frame_window(f, width, height, grid_x0, grid_y0, 0);
        const FrameLowering lowering{heights, width, region, std::int64_t(f.anchor_col) - grid_x0,
                                     std::int64_t(f.anchor_row) - grid_y0, drop_of(f)};
        const FrameGrid fg(lowering, f.canonical, options.engine, options.workspace.get());
        const std::size_t n = f.block.pixel_count();
        std::function<void(double)> progress;
        if (options.progress)
            progress = [&](double x) { options.progress((double(done) + x * double(n)) / double(total)); };
        float* first = out.data() + std::size_t(block.y0 - target.y0) * std::size_t(target.width) +
                       std::size_t(block.x0 - target.x0);
        block_horizons(fg, nullptr, region.width, region.height, f.canonical, angle_rule(f.light, f.canonical),
                       frame_tilt(f, grid_x0, grid_y0, region), moved(block, -region.x0, -region.y0), options, first,
                       std::size_t(target.width), progress);
        done += n;
    }
    if (options.progress) options.progress(1.0);
}

std::vector<double> earth_local_altitudes(const std::vector<EarthFrame>& frames, const PixelWindow& target) {
    std::vector<double> out(target.pixel_count(), std::numeric_limits<double>::quiet_NaN());
    for (const EarthFrame& f : frames) {
        const AngleRule rule = angle_rule(f.light, f.canonical);
        const core::PixelStep st = core::light_step(f.canonical);
        const core::DropForm drop = drop_of(f);
        for (int r = 0; r < f.block.height; ++r)
            for (int c = 0; c < f.block.width; ++c) {
                const int x = f.block.x0 + c, y = f.block.y0 + r;
                if (!target.contains({x, y, 1, 1})) continue;
                const double s = f.canonical.below_horizon ? -INFINITY : f.canonical.s;
                const double rise = core::horizon_clearance(drop, x - f.anchor_col, y - f.anchor_row, st.dx, st.dy, s);
                out[std::size_t(y - target.y0) * std::size_t(target.width) + std::size_t(x - target.x0)] =
                    std::atan(rise / rule.rise_per_tan) / kDeg;
            }
    }
    return out;
}

namespace {

/// Per point the horizon in one frame: points in canonical coordinates of the grid, each at
/// its query height, the angle as the raster's pixel gets it.
void point_horizons(const std::vector<float>& heights, int width, int height, const PlacedPoints& placed,
                    const std::vector<std::size_t>& which, const CanonicalLight& light, const AngleRule& rule,
                    const Tilt& tilt, const HorizonOptions& options, std::vector<float>& out) {
    const FrameGrid fg(heights, width, height, light, options.engine, false, options.workspace.get());
    const auto canonical = [&](std::size_t i) {
        const GroundPoint& p = placed.points[i];
        return cpu::canonical_point(p.col, p.row, placed.w[i], width, height, light.octant);
    };
    // The walks read cells and pyramid blocks far from their points, mostly out of the caches:
    // taken in the order of their rays across the light (u - Lu v), neighbouring walks read
    // nearly the same lines' cells and blocks, which the last walk has just brought in (10 000
    // random points on 2048^2, 16 directions: 0.53 -> 0.50 s; the ray casts of the points
    // gained nothing measurable from it). Each point's answer is its own.
    std::vector<std::pair<double, std::size_t>> order;
    order.reserve(which.size());
    for (std::size_t i : which) {
        const core::QueryPoint P = canonical(i);
        order.push_back({P.u - light.Lu * P.v, i});
    }
    std::sort(order.begin(), order.end());
    std::vector<float> sorted(order.size());  // in that order, then scattered (the threads' stores would share lines)
#pragma omp parallel num_threads(cpu::resolve_threads(options.threads))
    {
        core::HorizonRay ray;
#pragma omp for schedule(dynamic, 16)
        for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(order.size()); ++k) {
            const std::size_t i = order[std::size_t(k)].second;
            const GroundPoint& p = placed.points[i];
            const core::QueryPoint P = canonical(i);
            core::horizon_slope(fg.canonical, fg.sweep(options.engine), light.Lu, P, ray);
            sorted[std::size_t(k)] = ray_angle(ray, tilt, p.col, p.row, P.w, rule);
        }
    }
    for (std::size_t k = 0; k < order.size(); ++k) out[order[k].second] = sorted[k];
}

}  // namespace

std::vector<float> horizon_at_points(const std::vector<float>& heights, int width, int height,
                                     const std::vector<GroundPoint>& points, const LightParams& direction,
                                     const HorizonOptions& options) {
    check_grid(heights, width, height, 0.0);
    const PlacedPoints placed = place_points(heights, width, height, points);
    std::vector<std::size_t> ok;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (placed.status[i] == PointStatus::Ok) ok.push_back(i);
    const FlatDirection d(direction);
    std::vector<float> out(points.size(), kNaNf);
    point_horizons(heights, width, height, placed, ok, d.light, d.rule, Tilt{}, options, out);
    return out;
}

std::vector<float> earth_horizon_at_points(const std::vector<float>& heights, int width, int height, int grid_x0,
                                           int grid_y0, const std::vector<GroundPoint>& points,
                                           const std::vector<EarthFrame>& frames, const HorizonOptions& options) {
    check_grid(heights, width, height, 0.0);
    const PlacedPoints everywhere = place_points(heights, width, height, points);
    std::vector<float> out(points.size(), kNaNf);
    for (const EarthFrame& f : frames) {
        const PixelWindow block = moved(f.block, -grid_x0, -grid_y0);
        std::vector<std::size_t> mine;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const GroundPoint& p = everywhere.points[i];
            if (everywhere.status[i] == PointStatus::Ok &&
                block.contains({int(std::lround(p.col)), int(std::lround(p.row)), 1, 1}))
                mine.push_back(i);
        }
        if (mine.empty()) continue;  // no block's terrain is lowered for nothing
        // A pixel more on every side: a point up to half a pixel beyond the block's centres
        // interpolates its ground from the cells there, as in the whole grid.
        LoweredRegion l = lowered_shared(heights, width, height, grid_x0, grid_y0, f, 1, options.workspace.get());
        std::vector<GroundPoint> local;
        for (std::size_t i : mine) {
            const GroundPoint& p = everywhere.points[i];
            local.push_back({p.col - l.region.x0, p.row - l.region.y0, p.above_ground});
        }
        const PlacedPoints placed = place_points(l.heights, l.region.width, l.region.height, local);
        std::vector<std::size_t> all;
        for (std::size_t k = 0; k < local.size(); ++k)
            if (placed.status[k] == PointStatus::Ok) all.push_back(k);
        std::vector<float> part(local.size(), kNaNf);
        point_horizons(l.heights, l.region.width, l.region.height, placed, all, f.canonical,
                       angle_rule(f.light, f.canonical), l.tilt, options, part);
        for (std::size_t k = 0; k < mine.size(); ++k) out[mine[k]] = part[k];
        keep_lowered(l, options.workspace.get());
    }
    return out;
}

}  // namespace hillshadow
