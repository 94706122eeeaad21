// The real Earth's beam and incidence sums of a series (series.hpp): each pixel under its
// frame's sun, its normal from the ground pixel sizes at its block's centre, the DNI at its own
// height. Shared by the raster series and the points, which must agree bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/buffer.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/series.hpp"

namespace hillshadow::cpu {

class SkySums;

/// The energy (Wh/m^2 along the beam) a sample brings at a height: the DNI at whole metres,
/// times the sample's weight, linear between them, so that the value at a height depends on
/// nothing but the height, the sample and the frame.
class BeamEnergy {
public:
    /// Nodes from floor(lowest_m) to ceil(highest_m) + 1.
    BeamEnergy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double lowest_m, double highest_m);
    bool any() const { return any_; }
    /// The energy at node first + j (whole metres, first = floor(lowest_m)).
    const double* nodes() const { return table_.data(); }
    std::size_t size() const { return table_.size(); }
    double at(double height_m) const {
        const double node = std::floor(height_m);
        const std::size_t j = std::size_t(node - first_);
        return table_[j] + (height_m - node) * (table_[j + 1] - table_[j]);
    }

private:
    double first_ = 0;
    std::vector<double> table_;
    bool any_ = false;
};

/// The energy at one node (whole metres), as BeamEnergy tabulates it: 0 with the frame's sun
/// down. Points take their heights between two nodes as BeamEnergy::at does.
double node_energy(const SeriesSample& s, const EarthFrame& f, const SeriesProducts& p, double node_m);

/// The ground light parameters of the pixels of frame f's block: `ground`'s, with the ground
/// pixel sizes at the block's centre (their surface normals' sizes).
LightParams block_ground(const LightParams& ground, const EarthFrame& f);

/// The frame whose block holds pixel (col, row) of the input grid, or null.
const EarthFrame* frame_holding(const std::vector<EarthFrame>& frames, int col, int row);

/// The surface normal of a pixel (col, row of the grid) with the ground pixel sizes at its
/// block's centre (`f`, the frame of its block).
void block_normal(const std::vector<float>& heights, int width, int height, const EarthFrame& f,
                  const LightParams& ground, int col, int row, double out[3]);

/// Adds samples' lit pixels of `target` (a window of the grid whose pixel (0, 0) is
/// (grid_x0, grid_y0) of the input grid) to beam_sum and normal_sum, in batches: queue() takes
/// a sample and its mask (which must stay as it is until the next flush), flush() adds what is
/// queued. A batch reads each pixel's normal, node and weight once instead of once per sample
/// (on 2048^2 they are 36 bytes a pixel against the mask's 1, and the loop is bound by memory);
/// each pixel still gets its additions sample by sample in time order, the same bits.
class EarthBeam {
public:
    /// frames: any sample's (the blocks are the same for every sample).
    EarthBeam(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
              const PixelWindow& target, const std::vector<EarthFrame>& frames, const SeriesProducts& products);
    /// sky (may be null): the sky's sums, whose circumsolar part goes to r.diffuse_sum at the
    /// flush (the sky's own sums are added here, sample by sample).
    void queue(const SeriesSample& s, const std::vector<std::uint8_t>& mask, SkySums* sky = nullptr);
    std::size_t queued() const { return batch_.size(); }
    void flush(SeriesResult& r);

private:
    /// A queued sample on one frame's block: its energies, sun and circumsolar table.
    struct FrameTerms {
        std::vector<double> energy;       ///< BeamEnergy's nodes; empty: no beam there
        std::vector<double> circumsolar;  ///< the sky's table; empty: none
        double sun[3] = {0, 0, 0};
    };
    struct Queued {
        const std::uint8_t* mask;
        std::vector<FrameTerms> frames;  ///< by the frame's index
    };
    void add_row(const FrameTerms& t, const std::uint8_t* mask, std::size_t first, std::size_t count,
                 SeriesResult& r) const;
    PixelWindow target_;
    const SeriesProducts& products_;
    std::vector<PixelWindow> blocks_;  ///< each frame's block, in the grid's coordinates
    /// Per target pixel, fixed over the samples: the normal's components (east, north, up), and
    /// where its height falls in every sample's table of energies, BeamEnergy::at's node
    /// (from floor(lowest_m)) and weight, so that a sample's loop reads them as they are.
    /// Left uninitialised until the constructor's parallel loops write every element (a
    /// value-initialised 2048^2 set of them is 150 MB of zeros written on one core first).
    core::Buffer<double> east_, north_, up_, weight_;
    core::Buffer<std::int32_t> node_;
    double lowest_m_ = 0, highest_m_ = 0;
    std::vector<Queued> batch_;
};

}  // namespace hillshadow::cpu
