// The sky's light over a series (series.hpp: diffuse, reflected, global). A sample's terms
// (diffuse.hpp) depend on the pixel only through its height (the clear sky's DNI, hence
// Hay-Davies' anisotropy and Perez's clearness, on the real Earth), so they are evaluated at
// whole metres, as the beam's energy is (cpu/earth_beam.hpp: BeamEnergy), linear between them,
// and summed over the samples per block (the whole target in a flat frame, each frame's block
// on the real Earth); the circumsolar part is added per pixel with the beam (it is shadowed
// like the beam). At the end, per pixel (w the sample's weight in hours, a = max(0, cos theta)):
//     diffuse   = sum(circumsolar w a lit) + V sum(isotropic w) + band sum(horizon w)
//     reflected = albedo (1 - V) sum(GHI w)
// The sums over samples of the per-block tables are exact rearrangements of the per-sample
// formulas; a pixel's values depend on nothing but its height, the samples and its frame,
// so that tiles equal the whole run and points at pixel centres the rasters, bit for bit.
#pragma once

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "hillshadow/series.hpp"

namespace hillshadow::cpu {

/// A sample's terms times its weight (Wh/m^2) at one height.
struct SkyTerms {
    double isotropic = 0, horizon = 0, ghi = 0, circumsolar = 0;
};
SkyTerms sky_terms(const SeriesProducts& p, const SeriesSample& s, double altitude_deg, double height_m);

/// Tables of terms at the nodes first_m, first_m + 1, ... (one node: the same at every height).
struct SkyTable {
    double first_m = 0;
    std::vector<double> isotropic, horizon, ghi, circumsolar;
    /// A table's value at a height: its node floor(height_m) and the next, linearly.
    static double at(const std::vector<double>& t, double first_m, double height_m) {
        if (t.size() == 1) return t[0];
        const double node = std::floor(height_m);
        const std::size_t j = std::size_t(node - first_m);
        return t[j] + (height_m - node) * (t[j + 1] - t[j]);
    }
};

class SkySums {
public:
    /// heights: the grid (width x height) whose pixel (0, 0) is (grid_x0, grid_y0) of the input
    /// grid; target: the pixels of the sums in it. @exception Error  products without sky_at or
    /// sky, or a sky of another size.
    SkySums(const SeriesProducts& products, const std::vector<float>& heights, int width, const PixelWindow& target,
            int grid_x0, int grid_y0);
    /// Adds a sample's sky for a sun at altitude_deg to the pixels of `block` (the input grid;
    /// nullptr: the whole target) and returns its circumsolar table (per unit of lit
    /// max(0, cos theta); empty with the sun down), valid until the next call.
    const SkyTable* add(const SeriesSample& s, double altitude_deg, const PixelWindow* block = nullptr);
    /// Completes diffuse_sum (which holds the circumsolar sums) and sets reflected_sum.
    void finish(SeriesResult& r) const;

private:
    struct Block {
        PixelWindow block;  ///< in the target
        SkyTable sums;
    };
    double height_m(std::size_t target_pixel) const;
    const SeriesProducts& products_;
    const std::vector<float>& heights_;
    int width_;
    PixelWindow target_;
    int grid_x0_, grid_y0_;
    double lowest_m_ = 0, highest_m_ = 0;
    std::map<std::pair<int, int>, Block> blocks_;
    SkyTable sample_;
};

}  // namespace hillshadow::cpu
