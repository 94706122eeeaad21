// The sky's light over a series (series.hpp: diffuse, reflected, global): what does not depend
// on the pixel is summed per sample and per block (the whole target in a flat frame, each
// frame's block on the real Earth), the circumsolar part per pixel with the beam (it is
// shadowed like the beam), and the two are put together at the end:
//     diffuse   = V sum(isotropic w) + sum(circumsolar w a lit) + band sum(horizon w)
//     reflected = albedo (1 - V) sum(GHI w)
// (diffuse.hpp's terms, w the sample's weight in hours, a = max(0, cos theta)). The sums over
// samples of the per-block terms are exact rearrangements of the per-sample formulas.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "hillshadow/series.hpp"

namespace hillshadow::cpu {

/// Per block, the sample sums of what does not depend on the pixel (Wh/m^2).
struct SkyScalars {
    double isotropic = 0, horizon = 0, ghi = 0;
};

/// Adds a sample's sky for a sun at altitude_deg to `sums` and returns its circumsolar energy
/// per unit of lit max(0, cos theta), Wh/m^2 (0 with the sun down): what SkySums::add does for
/// a block, for the points (which must agree with the rasters bit for bit).
double add_sky_sample(const SeriesProducts& p, const SeriesSample& s, double altitude_deg, SkyScalars& sums);

/// The diffuse and reflected sums of one pixel or point, as SkySums::finish adds them.
inline double diffuse_total(double circumsolar_sum, const SkyScalars& b, double sky_view, double band) {
    return circumsolar_sum + (sky_view * b.isotropic + band * b.horizon);
}
inline double reflected_total(const SkyScalars& b, double sky_view, double albedo) {
    return albedo * (1.0 - sky_view) * b.ghi;
}

class SkySums {
public:
    /// target: the pixels of the sums, in the grid whose pixel (0, 0) is (grid_x0, grid_y0) of
    /// the input grid. @exception Error  products without sky_at or sky, or sky of another size.
    SkySums(const SeriesProducts& products, const PixelWindow& target, int grid_x0, int grid_y0);
    /// Adds a sample's sky for a sun at altitude_deg to the pixels of `block` (the input grid;
    /// nullptr: the whole target) and returns its circumsolar energy per unit of lit
    /// max(0, cos theta), Wh/m^2 (0 with the sun down).
    double add(const SeriesSample& s, double altitude_deg, const PixelWindow* block = nullptr);
    /// diffuse_sum (which holds the circumsolar sums) and reflected_sum, every pixel's.
    void finish(SeriesResult& r) const;

private:
    struct Scalars {
        PixelWindow block;  ///< in the target
        SkyScalars sums;
    };
    const SeriesProducts& products_;
    PixelWindow target_;
    int grid_x0_, grid_y0_;
    std::map<std::pair<int, int>, Scalars> blocks_;
};

}  // namespace hillshadow::cpu
