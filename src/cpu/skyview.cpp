// The sky view of a window (include/hillshadow/horizon.hpp): the horizons of n directions
// equally spaced from true north, each pixel's surface normal, accumulated by SkyView.
#include <cmath>
#include <numbers>

#include "cpu/earth_beam.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/points.hpp"
#include "sun/surface_normal.hpp"

namespace hillshadow {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Runs fn(i, col, row) over the pixels of frame f's block, rows in parallel: i in the target,
/// col and row in the grid (fn writes pixel i's own values only).
template <typename Fn>
void for_block_pixels(const EarthFrame& f, const PixelWindow& target, int grid_x0, int grid_y0, Fn&& fn) {
#pragma omp parallel for schedule(static)
    for (int y = 0; y < f.block.height; ++y)
        for (int x = 0; x < f.block.width; ++x) {
            const int col = f.block.x0 - grid_x0 + x, row = f.block.y0 - grid_y0 + y;
            fn(std::size_t(row - target.y0) * std::size_t(target.width) + std::size_t(col - target.x0), col, row);
        }
}

/// The target's unit normals (east, north, up; NaN for nodata), three per pixel: each block's
/// own ground pixel sizes on the real Earth (its frame's, as the beam's normals), the grid's in
/// a flat frame.
std::vector<double> target_normals(const std::vector<float>& heights, int width, int height, const PixelWindow& target,
                                   const SkyViewRequest& r, const std::vector<EarthFrame>& frames, int grid_x0,
                                   int grid_y0) {
    std::vector<double> n(3 * target.pixel_count());
    if (frames.empty()) {
        const sun::SurfaceNormal flat(heights, width, height, r.ground);
        for (int y = 0; y < target.height; ++y)
            for (int x = 0; x < target.width; ++x)
                flat.at(target.y0 + y, target.x0 + x, n.data() + 3 * (std::size_t(y) * std::size_t(target.width) + std::size_t(x)));
        return n;
    }
    for (const EarthFrame& f : frames) {
        const sun::SurfaceNormal normal(heights, width, height, cpu::block_ground(r.ground, f));
        for_block_pixels(f, target, grid_x0, grid_y0, [&](std::size_t i, int col, int row) { normal.at(row, col, n.data() + 3 * i); });
    }
    return n;
}

/// Per pixel, the normal's component along the direction of grid azimuth psi (the frame's of
/// the pixel's block on the real Earth), into a (its memory reused from one direction to the
/// next).
void along(const std::vector<double>& normals, const PixelWindow& target, const std::vector<EarthFrame>& frames,
           double flat_psi_deg, int grid_x0, int grid_y0, std::vector<double>& a) {
    a.resize(target.pixel_count());
    struct Direction {
        double east, north;  // the direction's horizontal unit vector
        explicit Direction(double psi_deg) : east(std::sin(psi_deg * kDeg)), north(std::cos(psi_deg * kDeg)) {}
    };
    const auto component = [&](std::size_t i, const Direction& d) { return normals[3 * i] * d.east + normals[3 * i + 1] * d.north; };
    if (frames.empty()) {
        const Direction d(flat_psi_deg);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(a.size()); ++i) a[std::size_t(i)] = component(std::size_t(i), d);
        return;
    }
    for (const EarthFrame& f : frames) {
        const Direction d(f.light.azimuth_deg);
        for_block_pixels(f, target, grid_x0, grid_y0, [&](std::size_t i, int, int) { a[i] = component(i, d); });
    }
}

/// Per point of `placed`, the unit normal of its nearest pixel (NaN unless Ok) and, per
/// direction, its component along the direction (the frame's of the pixel's block).
struct PointNormals {
    std::vector<double> normals;  // three per point
    std::vector<double> up;
};
PointNormals point_normals(const std::vector<float>& heights, int width, int height, const PlacedPoints& placed,
                           const SkyViewRequest& r, const std::vector<EarthFrame>& frames) {
    const std::size_t n = placed.points.size();
    PointNormals out{std::vector<double>(3 * n, std::nan("")), std::vector<double>(n, std::nan(""))};
    const sun::SurfaceNormal flat(heights, width, height, r.ground);
    for (std::size_t i = 0; i < n; ++i) {
        if (placed.status[i] != PointStatus::Ok) continue;
        const int col = int(std::round(placed.points[i].col)), row = int(std::round(placed.points[i].row));
        const EarthFrame* f = frames.empty() ? nullptr : cpu::frame_holding(frames, col, row);
        if (f) cpu::block_normal(heights, width, height, *f, r.ground, col, row, out.normals.data() + 3 * i);
        else flat.at(row, col, out.normals.data() + 3 * i);
        out.up[i] = out.normals[3 * i + 2];
    }
    return out;
}

/// options with a workspace that every direction of a sky view shares (their buffers' memory).
HorizonOptions with_workspace(const HorizonOptions& options) {
    HorizonOptions o = options;
    if (!o.workspace) o.workspace = make_horizon_workspace();
    return o;
}

}  // namespace

SkyView sky_view_at_points(const std::vector<float>& heights, int width, int height,
                           const std::vector<GroundPoint>& points, const SkyViewRequest& r,
                           const HorizonOptions& options) {
    if (r.directions < 1) throw UsageError("the sky view needs at least one direction");
    const PlacedPoints placed = place_points(heights, width, height, points);
    SkyView view(points.size(), r.directions, r.sums);
    PointNormals normals;
    const HorizonOptions shared = with_workspace(options);
    for (int d = 0; d < r.directions; ++d) {
        const double phi = 360.0 * d / r.directions, psi = phi - r.convergence_deg;
        std::vector<EarthFrame> frames;
        std::vector<float> horizon;
        if (r.georef) {
            frames = earth_horizon_frames(*r.georef, {0, 0, width, height}, phi, r.model, r.ground, r.max_distance_m);
            horizon = earth_horizon_at_points(heights, width, height, 0, 0, points, frames, shared);
        } else {
            LightParams l = r.ground;
            l.azimuth_deg = psi;
            horizon = horizon_at_points(heights, width, height, points, l, shared);
        }
        if (d == 0) normals = point_normals(heights, width, height, placed, r, frames);
        std::vector<double> along(points.size(), std::nan(""));
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (placed.status[i] != PointStatus::Ok) continue;
            const EarthFrame* f = frames.empty() ? nullptr
                                                 : cpu::frame_holding(frames, int(std::round(placed.points[i].col)),
                                                                 int(std::round(placed.points[i].row)));
            const double a = (f ? f->light.azimuth_deg : psi) * kDeg;
            along[i] = normals.normals[3 * i] * std::sin(a) + normals.normals[3 * i + 1] * std::cos(a);
        }
        view.add(horizon, along, normals.up);
    }
    return view;
}

SkyView sky_view(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                 const PixelWindow& target, const SkyViewRequest& r, const HorizonOptions& options) {
    if (r.directions < 1) throw UsageError("the sky view needs at least one direction");
    SkyView view(target.pixel_count(), r.directions, r.sums);
    std::vector<double> normals, up(target.pixel_count()), components;
    std::vector<float> horizon;
    const HorizonOptions shared = with_workspace(options);
    for (int i = 0; i < r.directions; ++i) {
        const double phi = 360.0 * i / r.directions;
        HorizonOptions o = shared;
        if (options.progress) o.progress = [&](double x) { options.progress((i + x) / r.directions); };
        std::vector<EarthFrame> frames;
        double psi = phi - r.convergence_deg;
        if (r.georef) {
            const PixelWindow input_target{target.x0 + grid_x0, target.y0 + grid_y0, target.width, target.height};
            frames = earth_horizon_frames(*r.georef, input_target, phi, r.model, r.ground, r.max_distance_m);
            earth_horizon_angles(heights, width, height, grid_x0, grid_y0, target, frames, o, horizon);
        } else {
            LightParams d = r.ground;
            d.azimuth_deg = psi;
            horizon_angles(heights, width, height, d, target, o, horizon);
        }
        if (i == 0) {
            normals = target_normals(heights, width, height, target, r, frames, grid_x0, grid_y0);
            for (std::size_t k = 0; k < up.size(); ++k) up[k] = normals[3 * k + 2];
        }
        along(normals, target, frames, psi, grid_x0, grid_y0, components);
        view.add(horizon, components, up);
    }
    if (options.progress) options.progress(1.0);
    return view;
}

}  // namespace hillshadow
