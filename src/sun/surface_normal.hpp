// One pixel's unit surface normal, for callers that lay the normals out their own way (the
// series' beam sums keep them in blocks of components; surface_normals in irradiance.hpp
// returns them three by three). The conventions are irradiance.hpp's: Horn's 3x3 window of
// `relief`, gdaldem's -compute_edges completion at the grid's edges, nodata neighbours
// replaced by the centre, ground lengths; components east, north (grid up), up.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "hillshadow/light.hpp"

namespace hillshadow::sun {

class SurfaceNormal {
public:
    /// @exception Error heights not width x height; UsageError pixel sizes, z factor or
    ///            scale not > 0.
    SurfaceNormal(const std::vector<float>& heights, int width, int height, const LightParams& ground);

    /// The normal of the pixel at (row, col) of the grid, inside it; NaN where it is nodata.
    /// Inline for the interior, where the window needs no completion: a series computes one
    /// per pixel of its target.
    void at(int row, int col, double out[3]) const {
        if (row <= 0 || col <= 0 || row >= height_ - 1 || col >= width_ - 1) return at_edge(row, col, out);
        const float centre = height_at(row, col);
        if (std::isnan(centre)) return nodata(out);
        const float* const above = h_ + (std::size_t(row) - 1) * std::size_t(width_) + std::size_t(col) - 1;
        float w[9];
        for (int dr = 0; dr < 3; ++dr)
            for (int dc = 0; dc < 3; ++dc) {
                const float v = above[std::size_t(dr) * std::size_t(width_) + std::size_t(dc)];
                w[dr * 3 + dc] = std::isnan(v) ? centre : v;  // a nodata neighbour: the centre
            }
        from_window(w, out);
    }

private:
    float height_at(int row, int col) const { return h_[std::size_t(row) * std::size_t(width_) + std::size_t(col)]; }
    /// A pixel on the grid's edge: its window completed as gdaldem's -compute_edges.
    void at_edge(int row, int col, double out[3]) const;
    /// The neighbour (row, col), which may lie outside the grid by one pixel.
    float neighbour(int row, int col, float centre) const;
    /// Horn's gradient of a 3x3 window (rows top down), as a unit normal.
    void from_window(const float w[9], double out[3]) const {
        const double dzdx = double((w[2] + w[5] + w[5] + w[8]) - (w[0] + w[3] + w[3] + w[6])) * kx_;  // east
        const double dzdy = double((w[0] + w[1] + w[1] + w[2]) - (w[6] + w[7] + w[7] + w[8])) * ky_;  // north
        const double inv = 1.0 / std::sqrt(1.0 + dzdx * dzdx + dzdy * dzdy);
        out[0] = -dzdx * inv;
        out[1] = -dzdy * inv;
        out[2] = inv;
    }
    static void nodata(double out[3]) { out[0] = out[1] = out[2] = std::numeric_limits<double>::quiet_NaN(); }

    const float* h_;
    int width_, height_;
    double kx_, ky_;  // z_factor / scale / (8 * pixel size): Horn's weights sum to 8
};

}  // namespace hillshadow::sun
