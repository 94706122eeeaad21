// CPU backend: the SMap passes and the per-pixel queries, multithreaded with OpenMP.
// threads = 0 uses every core. Progress callbacks are called from the calling thread only.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/canonical.hpp"
#include "core/shadow_lines.hpp"
#include "core/smap.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::cpu {

/// How Pass1 computes the plain links: one sweep per beam block (the default, also used for
/// the improved links), or the paper's log2(N) doubling steps (section 6; plain links only).
enum class Pass1 { Sweep, Doubling };

int resolve_threads(int threads);

/// A rectangle of canonical grid points: u in [u0, u0 + W), v in [v0, v0 + N). The pixels
/// whose mask is wanted; the rest of the grid is terrain that can shadow them.
struct CanonicalRect {
    int u0 = 0, v0 = 0, W = 0, N = 0;
    bool operator==(const CanonicalRect&) const = default;
};
inline CanonicalRect whole(const core::CanonicalGrid& g) { return {0, 0, g.W, g.N}; }

/// The canonical rectangle of an original-layout window (x0, y0, w, h) of a width x height grid.
CanonicalRect canonical_rect(int x0, int y0, int w, int h, int width, int height, const Octant& octant);

/// The canonical grid of an original-layout grid for an octant: a copy, or (octants that
/// neither transpose nor flip u) a view of heights, which must then outlive it. storage (may
/// be null): a buffer whose memory a copy takes over (it is left empty then), so that a new
/// octant's copy reuses the pages of the last one instead of touching fresh ones.
core::CanonicalGrid make_canonical_grid(const std::vector<float>& heights, int width, int height,
                                        const Octant& octant, core::Buffer<float>* storage = nullptr);

/// The canonical copy of one grid for the octant of the last light, made again only when the
/// octant changes (many lights over one DEM: a series, multidirectional relief, points).
class CanonicalCache {
public:
    const core::CanonicalGrid& for_octant(const std::vector<float>& heights, int width, int height, const Octant& o) {
        if (!have_ || o != octant_) {
            if (!grid_.h.empty()) spare_ = std::move(grid_.h);
            grid_ = make_canonical_grid(heights, width, height, o, &spare_);
            octant_ = o;
            have_ = true;
        }
        return grid_;
    }

private:
    bool have_ = false;
    Octant octant_;
    core::CanonicalGrid grid_;
    core::Buffer<float> spare_;  ///< the last copy's memory while a view (or nothing) is in use
};

core::SMap build_smap(const core::CanonicalGrid& g, const core::RayLight& light,
                      core::LinkKind kind, Pass1 pass1, int threads);
/// The same, reusing smap's buffers (for many lights over one DEM). With a focus, only the
/// links that queries of the focus's points can follow are built (its beams, lines from
/// first_line up to its last line; Pass1::Sweep only): every other link of those lines is
/// kNoLink, and none may be followed. first_line: a line before which none can shadow a point
/// of the focus (core::first_shadowing_line; 0 is always right).
void rebuild_smap(core::SMap& smap, const core::CanonicalGrid& g, const core::RayLight& light,
                  core::LinkKind kind, Pass1 pass1, int threads, const CanonicalRect* focus = nullptr,
                  int first_line = 0);

using Progress = std::function<void(double)>;

/// Canonical-layout mask of every grid point at its own height.
std::vector<std::uint8_t> query_grid_smap(const core::SMap& smap, const core::CanonicalGrid& g,
                                          int threads, const Progress& progress = {},
                                          std::size_t* samples = nullptr);
std::vector<std::uint8_t> query_grid_brute(const core::CanonicalGrid& g, const core::RayLight& light,
                                           int threads, const Progress& progress = {},
                                           std::size_t* samples = nullptr);

/// Where the states of a rect go. Row-wise (transposed null): the states of canonical row
/// rect.v0 + r start at first + r * step, in increasing u, or in decreasing u when reversed.
/// Transposed (set for octants that transpose only): the original layout of the window that
/// rect is the canonical image of, at first, for that octant: canonical rows are the window's
/// columns.
struct MaskRows {
    std::uint8_t* first = nullptr;
    std::ptrdiff_t step = 0;
    bool reversed = false;
    const Octant* transposed = nullptr;
};
/// rect.W x rect.N states in canonical layout, in out (resized; a buffer kept from the last
/// light is reused as it is: every element is written).
MaskRows canonical_rows(const CanonicalRect& rect, std::vector<std::uint8_t>& out);
/// The original layout of the window that rect is the canonical image of, in out (resized):
/// for an octant that does not transpose, canonical rows are the window's rows, in the same
/// or the reverse order, each read left to right or (flip_u) right to left; a transposed
/// octant's rows are written as columns, a band of rows at a time (octant must outlive it).
MaskRows original_rows(const CanonicalRect& rect, const Octant& octant, std::vector<std::uint8_t>& out);

/// The same for the points of rect only, each at its height + above_ground (>= 0), into out.
void query_rect_smap(const core::SMap& smap, const core::CanonicalGrid& g, const CanonicalRect& rect, int threads,
                     const Progress& progress, double above_ground, const MaskRows& out);
void query_rect_brute(const core::CanonicalGrid& g, const core::RayLight& light, const CanonicalRect& rect,
                      int threads, const Progress& progress, double above_ground, const MaskRows& out);

/// For a rect inside a grid, the first line that can shadow it (core/shadow_lines.hpp): a
/// real-Earth frame's block needs the lines of its own sun's reach, not all of a region cut
/// for the day's lowest sun. Keeps the grid's line maxima while the octant stays and the
/// rect's lowest cell while the rect stays too (a frame's block over a day); forget() when
/// the grid's cells change.
class FocusLines {
public:
    int first_line(const core::CanonicalGrid& grid, const Octant& octant, const CanonicalRect& rect,
                   const core::RayLight& ray);
    void forget() { valid_ = false; }

private:
    bool valid_ = false;
    Octant octant_;
    CanonicalRect rect_;
    core::LineChunkMaxima maxima_;
    float lowest_ = INFINITY;
};

/// The masks' rule for ShadowOptions::above_ground (finite, >= 0), for every engine that takes it.
/// @exception Error  otherwise.
void check_above_ground(const ShadowOptions& options);

/// The mask of a window of a width-wide grid under a light below the horizon: nodata where
/// the height is NaN, shadow elsewhere (row-major, window.width x window.height, into mask).
void below_horizon_mask(const std::vector<float>& heights, int width, const PixelWindow& window,
                        std::vector<std::uint8_t>& mask);

/// Where a point of the original grid (col, row, at height w) lies in the canonical frame of
/// a width x height grid: core::original_to_canonical's map, exact for integers.
inline core::QueryPoint canonical_point(double col, double row, double w, int width, int height, const Octant& o) {
    const core::CanonicalSize size = core::canonical_size(width, height, o);
    const double uu = o.transpose ? row : col, vv = o.transpose ? col : row;
    return {o.flip_u ? double(size.W - 1) - uu : uu, o.flip_v ? double(size.N - 1) - vv : vv, w};
}

/// For --backend vulkan: an Error with one line when there is no usable Vulkan device.
void require_vulkan_device();

/// The mask of rect under light (not below the horizon) by a CPU backend (brute, smap,
/// smap-paper: options.backend; Auto and Vulkan take the SMap), into rows: what ShadowEngine
/// computes on the CPU, with its buffers (smap, focus) kept by the caller from light to light.
void mask_rect(const core::CanonicalGrid& grid, const CanonicalLight& light, const CanonicalRect& rect,
               const ShadowOptions& options, core::SMap& smap, FocusLines& focus, const MaskRows& rows);

}  // namespace hillshadow::cpu
