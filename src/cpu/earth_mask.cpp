// hillshadow::earth_shadow_mask: one SMap run per frame of the real Earth (earth.hpp), each on
// its region's heights lowered by the frame's drop, its block's pixels written into the mask.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <utility>

#include "core/earth_frame.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/points.hpp"
#include "hillshadow/tiles.hpp"
#include "hillshadow/vulkan.hpp"

namespace hillshadow {

namespace {

PixelWindow moved(const PixelWindow& w, int dx, int dy) { return {w.x0 + dx, w.y0 + dy, w.width, w.height}; }

core::DropForm drop_of(const EarthFrame& f) { return {f.drop_cc, f.drop_cr, f.drop_rr}; }

/// The part of a width x height grid (whose pixel (0, 0) is (grid_x0, grid_y0) of the input
/// grid) that a frame's block is computed on: its region and the block itself, grown by
/// margin pixels, clipped.
PixelWindow frame_region(const EarthFrame& f, int grid_x0, int grid_y0, int width, int height, int margin = 0) {
    const PixelWindow both = window_union(moved(f.region, -grid_x0, -grid_y0), moved(f.block, -grid_x0, -grid_y0));
    return window_intersection(window_grown(both, margin), PixelWindow{0, 0, width, height});
}

/// Shadow wherever the sun is below the pixel's own horizon (core::sun_above_horizon): near
/// sunrise a frame's anchor may see the sun while pixels of its block do not.
void shade_below_horizon(const EarthFrame& f, const PixelWindow& block_in_input, std::vector<std::uint8_t>& part) {
    if (f.canonical.below_horizon) return;
    const core::PixelStep st = core::light_step(f.canonical);
    const core::DropForm drop = drop_of(f);
    // The clearance is linear in the pixel's offset: when the block's four corners clear by far
    // more than rounding, every pixel of it does, whatever part of the block a run holds.
    bool all_up = true;
    for (int r : {0, block_in_input.height - 1})
        for (int c : {0, block_in_input.width - 1})
            all_up = all_up && core::horizon_clearance(drop, double(block_in_input.x0 + c) - f.anchor_col,
                                                       double(block_in_input.y0 + r) - f.anchor_row, st.dx, st.dy,
                                                       f.canonical.s) > 1e-9 * f.canonical.s;
    if (all_up) return;
    for (int r = 0; r < block_in_input.height; ++r)
        for (int c = 0; c < block_in_input.width; ++c) {
            std::uint8_t& m = part[std::size_t(r) * block_in_input.width + c];
            const double dc = double(block_in_input.x0 + c) - f.anchor_col, dr = double(block_in_input.y0 + r) - f.anchor_row;
            if (m == kMaskLit && !core::sun_above_horizon(drop, dc, dr, st.dx, st.dy, f.canonical.s)) m = kMaskShadow;
        }
}

/// A frame's mask on the CPU backends, straight from the grid's heights: the canonical copy of
/// each octant is made from them with the lowering computed where it is copied
/// (core::lowered_canonical), so no lowered grid in the original layout is held: 4 bytes a
/// pixel of the region instead of 8 where the octant transposes or flips u, and one pass over
/// it instead of two. The same cells bit for bit, so the same answers as a ShadowEngine on
/// the lowered region (what the Vulkan backend still takes).
class LoweredFrameMask {
public:
    LoweredFrameMask(const std::vector<float>& heights, int width, const PixelWindow& region, std::int64_t anchor_col,
                     std::int64_t anchor_row, const core::DropForm& drop, const ShadowOptions& options)
        : heights_(heights), width_(width), region_(region), anchor_col_(anchor_col), anchor_row_(anchor_row),
          drop_(drop), options_(options) {}

    /// Another region or anchor of the same grid: what was kept of the last one is dropped,
    /// its buffers' memory kept (a day's blocks change their regions and anchors near sunrise
    /// and sunset; fresh pages for each new copy were 15 % of a 3601² day's CPU time).
    void reset(const PixelWindow& region, std::int64_t anchor_col, std::int64_t anchor_row, const core::DropForm& drop,
               const ShadowOptions& options) {
        region_ = region;
        anchor_col_ = anchor_col;
        anchor_row_ = anchor_row;
        drop_ = drop;
        options_ = options;
        have_ = false;
        focus_.forget();
    }

    /// The mask of target (region coordinates) under light, row-major, as ShadowEngine::compute.
    void compute(const CanonicalLight& light, const PixelWindow& target, std::vector<std::uint8_t>& mask) {
        if (light.below_horizon) {  // the raw heights have the lowered ones' nodata
            cpu::below_horizon_mask(heights_, width_, moved(target, region_.x0, region_.y0), mask);
            return;
        }
        const core::CanonicalGrid& grid = for_octant(light.octant);
        const cpu::CanonicalRect rect = cpu::canonical_rect(target.x0, target.y0, target.width, target.height,
                                                            region_.width, region_.height, light.octant);
        cpu::mask_rect(grid, light, rect, options_, smap_, focus_, cpu::original_rows(rect, light.octant, mask));
    }
    void set_progress(std::function<void(double)> progress) { options_.progress = std::move(progress); }

private:
    const core::CanonicalGrid& for_octant(const Octant& o) {
        if (have_ && o == octant_) return grid_;
        const core::CanonicalSize size = core::canonical_size(region_.width, region_.height, o);
        grid_.W = size.W;
        grid_.N = size.N;
        grid_.h.resize(region_.pixel_count());  // uninitialised: the copy writes every cell
        const core::CellRange range =
            core::lowered_canonical(heights_, width_, region_, anchor_col_, anchor_row_, drop_, o, grid_.h.data());
        grid_.min_height = range.lo;
        grid_.max_height = range.hi;
        grid_.may_have_nodata = range.nodata > 0;
        focus_.forget();
        octant_ = o;
        have_ = true;
        return grid_;
    }

    const std::vector<float>& heights_;
    int width_;
    PixelWindow region_;  ///< in the grid
    std::int64_t anchor_col_, anchor_row_;
    core::DropForm drop_;
    ShadowOptions options_;
    bool have_ = false;
    Octant octant_;
    core::CanonicalGrid grid_;
    core::SMap smap_;
    cpu::FocusLines focus_;
};

/// The CPU backends take LoweredFrameMask; the Vulkan device (or Auto's choice of it) a
/// ShadowEngine on the lowered region.
bool lowers_where_it_copies(const ShadowOptions& o) {
    return o.backend == Backend::SMap || o.backend == Backend::SMapPaper || o.backend == Backend::Brute ||
           (o.backend == Backend::Auto && !vulkan_gpu_available());
}

}  // namespace

/// A block's lowered region and its engine, kept while the block's anchor and region stay:
/// on the CPU the frame mask that lowers as it copies, else the lowered heights and a
/// ShadowEngine on them.
struct EarthShadowEngine::Cached {
    int anchor_col = 0, anchor_row = 0;
    PixelWindow region;  ///< grid coordinates
    std::vector<float> lowered;
    std::unique_ptr<ShadowEngine> engine;
    std::unique_ptr<LoweredFrameMask> cpu;
    bool ready() const { return engine || cpu; }
    void compute(const CanonicalLight& light, const PixelWindow& target, std::vector<std::uint8_t>& mask) {
        if (cpu) cpu->compute(light, target, mask);
        else engine->compute(light, target, mask);
    }
    void set_progress(std::function<void(double)> progress) {
        if (cpu) cpu->set_progress(std::move(progress));
        else engine->set_progress(std::move(progress));
    }
    /// A single mask frees each block's buffers once its part is written, and the next frame
    /// on the same thread takes them over (frames come largest first, so they fit): fresh
    /// pages are touched once per thread, not once per frame. The taken frame mask holds
    /// another block's region and anchor, so prepare resets it.
    void take_buffers(std::unique_ptr<LoweredFrameMask>& spare) {
        if (!cpu && spare) cpu = std::move(spare);
    }
    void give_buffers(std::unique_ptr<LoweredFrameMask>& spare) {
        spare = std::move(cpu);
        *this = Cached{};
    }
};

struct EarthShadowEngine::State {
    const std::vector<float>& heights;
    int width, height, grid_x0, grid_y0;
    ShadowOptions options;
    std::map<std::pair<int, int>, Cached> blocks;  ///< by the block's origin (input grid)
    bool keep_blocks = true;
    bool cpu_frames = false;  ///< lowers_where_it_copies(options), asked once
};

EarthShadowEngine::EarthShadowEngine(const std::vector<float>& heights, int width, int height, int grid_x0,
                                     int grid_y0, const ShadowOptions& options)
    : state_(std::make_unique<State>(State{heights, width, height, grid_x0, grid_y0, options, {}, true,
                                           lowers_where_it_copies(options)})) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("earth_shadow_mask: the height grid does not match its size");
    cpu::check_above_ground(options);
}

EarthShadowEngine::~EarthShadowEngine() = default;

void EarthShadowEngine::keep_blocks(bool keep) { state_->keep_blocks = keep; }

/// The block's lowered region and engine for this frame: kept when the frame has the same
/// anchor and region (a day's samples away from sunrise), else made anew (on the CPU, in the
/// buffers the block holds).
EarthShadowEngine::Cached& EarthShadowEngine::prepare(Cached& c, const EarthFrame& f, const ShadowOptions& options) {
    const State& st = *state_;
    const PixelWindow block = moved(f.block, -st.grid_x0, -st.grid_y0);
    const PixelWindow region = frame_region(f, st.grid_x0, st.grid_y0, st.width, st.height);
    if (!region.contains(block)) throw Error("earth_shadow_mask: a frame's block is not inside the height grid");
    if (c.ready() && c.anchor_col == f.anchor_col && c.anchor_row == f.anchor_row && c.region == region) return c;
    c.engine.reset();
    c.anchor_col = f.anchor_col;
    c.anchor_row = f.anchor_row;
    c.region = region;
    const std::int64_t anchor_col = std::int64_t(f.anchor_col) - st.grid_x0, anchor_row = std::int64_t(f.anchor_row) - st.grid_y0;
    if (st.cpu_frames) {
        if (c.cpu) c.cpu->reset(region, anchor_col, anchor_row, drop_of(f), options);
        else c.cpu = std::make_unique<LoweredFrameMask>(st.heights, st.width, region, anchor_col, anchor_row, drop_of(f), options);
        return c;
    }
    core::lower_region_into(c.lowered, st.heights, st.width, region, anchor_col, anchor_row, drop_of(f));
    c.engine = std::make_unique<ShadowEngine>(c.lowered, c.region.width, c.region.height, options);
    return c;
}

/// One frame's block of the mask: its engine's answer, the sun's own horizon applied.
void EarthShadowEngine::frame_into(Cached& c, const EarthFrame& f, const PixelWindow& target,
                                   std::vector<std::uint8_t>& part, std::vector<std::uint8_t>& mask) const {
    const State& st = *state_;
    const PixelWindow block = moved(f.block, -st.grid_x0, -st.grid_y0);
    c.compute(f.canonical, moved(block, -c.region.x0, -c.region.y0), part);
    shade_below_horizon(f, f.block, part);
    for (int r = 0; r < block.height; ++r)
        std::copy_n(part.data() + std::size_t(r) * block.width, block.width,
                    mask.data() + std::size_t(block.y0 - target.y0 + r) * target.width + (block.x0 - target.x0));
}

void EarthShadowEngine::compute(const std::vector<EarthFrame>& frames, const PixelWindow& target,
                                std::vector<std::uint8_t>& mask) {
    State& st = *state_;
    mask.assign(target.pixel_count(), kMaskNodata);
    std::size_t total = 0;
    for (const EarthFrame& f : frames) {
        if (!target.contains(moved(f.block, -st.grid_x0, -st.grid_y0)))
            throw Error("earth_shadow_mask: a frame's block is not inside the target");
        total += f.block.pixel_count();
    }
    const int team = cpu::resolve_threads(st.options.threads);
    const bool cpu_backend = st.options.backend != Backend::Vulkan && st.options.backend != Backend::Auto;
    if (cpu_backend && team > 1 && frames.size() >= std::size_t(2 * team)) return compute_in_parallel(frames, target, mask, team);
    std::size_t done = 0;
    std::vector<std::uint8_t> part;
    std::unique_ptr<LoweredFrameMask> spare;
    for (const EarthFrame& f : frames) {
        ShadowOptions o = st.options;
        if (st.options.progress)
            o.progress = [&, n = f.block.pixel_count()](double x) {
                st.options.progress((double(done) + x * double(n)) / double(std::max<std::size_t>(total, 1)));
            };
        Cached& slot = st.blocks[{f.block.x0, f.block.y0}];
        if (!st.keep_blocks) slot.take_buffers(spare);
        Cached& c = prepare(slot, f, o);
        c.set_progress(o.progress);
        frame_into(c, f, target, part, mask);
        if (!st.keep_blocks) c.give_buffers(spare);
        done += f.block.pixel_count();
    }
    if (st.options.progress) st.options.progress(1.0);
}

/// Many frames (small blocks, a wide DEM): a frame per thread, each engine on one thread, which
/// keeps both cores busy where the frames' own passes are too small to share (their fork and
/// join cost more than their work). Each frame writes its own block of the mask; progress is
/// reported by the calling thread, after each of its frames.
void EarthShadowEngine::compute_in_parallel(const std::vector<EarthFrame>& frames, const PixelWindow& target,
                                            std::vector<std::uint8_t>& mask, int team) {
    State& st = *state_;
    std::vector<Cached*> slots;
    for (const EarthFrame& f : frames) slots.push_back(&st.blocks[{f.block.x0, f.block.y0}]);  // inserted here, once
    // The largest frames first: the lattice cuts a DEM into blocks of very different sizes (a
    // 1-degree tile at 1": one 2048² block, a 65-pixel sliver), and taken in grid order the two
    // largest could fall to one thread while the other sat idle (measured: 0.35 s against 0.26 s
    // for the flat model). Largest first, each thread's share is within one small frame of even.
    std::vector<std::size_t> order(frames.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return frames[a].block.pixel_count() > frames[b].block.pixel_count();
    });
    ShadowOptions one = st.options;
    one.threads = 1;
    one.progress = nullptr;
    std::exception_ptr failure;
    std::size_t done = 0;
#pragma omp parallel num_threads(team)
    {
        std::vector<std::uint8_t> part;
        std::unique_ptr<LoweredFrameMask> spare;  // this thread's, from frame to frame
#pragma omp for schedule(dynamic, 1)
        for (std::ptrdiff_t n = 0; n < std::ptrdiff_t(frames.size()); ++n) {
            const std::size_t k = order[std::size_t(n)];
            try {
                if (!st.keep_blocks) slots[k]->take_buffers(spare);
                Cached& c = prepare(*slots[k], frames[k], one);
                c.set_progress(nullptr);
                frame_into(c, frames[k], target, part, mask);
                if (!st.keep_blocks) c.give_buffers(spare);
            } catch (...) {
#pragma omp critical(earth_frames_failure)
                if (!failure) failure = std::current_exception();
            }
            if (omp_get_thread_num() == 0 && st.options.progress) {
                done += 1;
                st.options.progress(double(done) / double(frames.size() + 1));
            }
        }
    }
    if (failure) std::rethrow_exception(failure);
    if (st.options.progress) st.options.progress(1.0);
}

void earth_shadow_mask(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                       const PixelWindow& target, const std::vector<EarthFrame>& frames, const ShadowOptions& options,
                       std::vector<std::uint8_t>& mask) {
    EarthShadowEngine engine(heights, width, height, grid_x0, grid_y0, options);
    engine.keep_blocks(false);
    engine.compute(frames, target, mask);
}

void earth_shadow_mask(std::vector<float>&& heights, int width, int height, int grid_x0, int grid_y0,
                       const PixelWindow& target, const std::vector<EarthFrame>& frames, const ShadowOptions& options,
                       std::vector<std::uint8_t>& mask) {
    const PixelWindow grid{0, 0, width, height};
    const bool one_frame_over_all = frames.size() == 1 && heights.size() == grid.pixel_count() &&
                                    moved(frames[0].block, -grid_x0, -grid_y0) == target &&
                                    frame_region(frames[0], grid_x0, grid_y0, width, height) == grid;
    if (!one_frame_over_all) return earth_shadow_mask(std::as_const(heights), width, height, grid_x0, grid_y0, target,
                                                      frames, options, mask);
    // What EarthShadowEngine::prepare and frame_into do for this frame, on the heights
    // themselves: the region is the grid, so its lowered copy would be all of them.
    const EarthFrame& f = frames[0];
    core::lower_in_place(heights, width, height, std::int64_t(f.anchor_col) - grid_x0, std::int64_t(f.anchor_row) - grid_y0,
                         drop_of(f));
    ShadowEngine(heights, width, height, options).compute(f.canonical, target, mask);
    shade_below_horizon(f, f.block, mask);
}

/// A block's points and their engine over its lowered region, kept while the block's anchor
/// stays and its region holds the frame's: a larger region than a frame's changes no answer
/// (no cell beyond a frame's region can occlude its rays, and the lowering of a cell depends
/// on the cell and the anchor alone), so a day's samples share one engine per block.
struct EarthPointEngine::Block {
    int anchor_col = 0, anchor_row = 0;
    PixelWindow region;  ///< grid coordinates
    std::vector<std::size_t> mine;
    std::vector<float> lowered;
    std::unique_ptr<PointShadowEngine> engine;
};

EarthPointEngine::EarthPointEngine(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                                   const std::vector<GroundPoint>& points, const std::vector<PointStatus>& status,
                                   const ShadowOptions& options, PointEngine engine)
    : heights_(heights), width_(width), height_(height), grid_x0_(grid_x0), grid_y0_(grid_y0), points_(points),
      status_(status), options_(options), engine_(engine) {}

EarthPointEngine::~EarthPointEngine() = default;

EarthPointEngine::Block& EarthPointEngine::block_for(const EarthFrame& f) {
    Block& b = blocks_[{f.block.x0, f.block.y0}];
    const PixelWindow block = moved(f.block, -grid_x0_, -grid_y0_);
    // A pixel more on every side: a point up to half a pixel beyond the block's centres
    // interpolates its ground from the cells there, as in the whole grid.
    const PixelWindow need = frame_region(f, grid_x0_, grid_y0_, width_, height_, 1);
    if (b.engine && b.anchor_col == f.anchor_col && b.anchor_row == f.anchor_row && b.region.contains(need)) return b;
    const bool same_anchor = b.engine && b.anchor_col == f.anchor_col && b.anchor_row == f.anchor_row;
    b.region = same_anchor ? window_union(b.region, need) : need;  // a day's regions: their union
    b.anchor_col = f.anchor_col;
    b.anchor_row = f.anchor_row;
    b.engine.reset();
    b.mine.clear();
    for (std::size_t i = 0; i < points_.size(); ++i)
        if (status_[i] == PointStatus::Ok &&
            block.contains({int(std::lround(points_[i].col)), int(std::lround(points_[i].row)), 1, 1}))
            b.mine.push_back(i);
    if (b.mine.empty()) return b;
    core::lower_region_into(b.lowered, heights_, width_, b.region, std::int64_t(f.anchor_col) - grid_x0_,
                            std::int64_t(f.anchor_row) - grid_y0_, drop_of(f));
    std::vector<GroundPoint> local;
    for (std::size_t i : b.mine)
        local.push_back({points_[i].col - b.region.x0, points_[i].row - b.region.y0, points_[i].above_ground});
    b.engine = std::make_unique<PointShadowEngine>(b.lowered, b.region.width, b.region.height, local, options_, engine_);
    return b;
}

void EarthPointEngine::compute(const std::vector<EarthFrame>& frames, std::vector<std::uint8_t>& states) {
    states.assign(points_.size(), kMaskNodata);
    std::vector<std::uint8_t> part;
    for (const EarthFrame& f : frames) {
        Block& b = block_for(f);
        if (b.mine.empty()) continue;
        b.engine->compute(f.canonical, part);
        const core::PixelStep st = core::light_step(f.canonical);
        const core::DropForm drop = drop_of(f);
        for (std::size_t k = 0; k < b.mine.size(); ++k) {
            const GroundPoint& p = points_[b.mine[k]];
            const double dc = p.col + grid_x0_ - f.anchor_col, dr = p.row + grid_y0_ - f.anchor_row;
            const bool up = f.canonical.below_horizon || core::sun_above_horizon(drop, dc, dr, st.dx, st.dy, f.canonical.s);
            states[b.mine[k]] = part[k] == kMaskLit && !up ? kMaskShadow : part[k];
        }
    }
}

void earth_point_states(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                        const std::vector<GroundPoint>& points, const std::vector<PointStatus>& status,
                        const std::vector<EarthFrame>& frames, const ShadowOptions& options, PointEngine engine,
                        std::vector<std::uint8_t>& states) {
    EarthPointEngine(heights, width, height, grid_x0, grid_y0, points, status, options, engine).compute(frames, states);
}

}  // namespace hillshadow
