// The horizon of the reference ray cast (include/hillshadow/horizon.hpp states the definition):
// the highest ray slope that the samples of shadow.hpp's cast, for one light direction, block.
// Pure arithmetic, no I/O.
//
// Derivation. For a direction (Lu) the samples of a ray from P do not depend on the light's
// rise s: line vs is sampled at u' = P.u - Lu k, k = steps_to_line(P, vs), and terrain height
// h' there (core/ray.hpp). The mask at s says shadow iff some sample has h' > P.w + s k. Each
// sample therefore blocks exactly the slopes below t = (h' - P.w) / k, and the ray the slopes
// below t* = max t: the horizon, in rise per v-step. Only the rounding of h' > P.w + s k is
// left, and it is settled by the candidates: every sample whose t lies within a tolerance of
// t* is kept, and the angle written is searched among float32 values against the mask's own
// test on them (cpu/horizon.cpp, exact_angle). Samples further below cannot flip the test at
// the slopes that search visits (the tolerance is a million times the rounding of t).
//
// The fast sweep visits the same samples as the brute force but skips runs of lines whose
// terrain cannot reach the candidates' band: a run's cells bound each h' there by their
// maximum M (an interpolated height never exceeds the larger of its two cells), and k only
// grows toward the light, so (M - P.w) / k at the nearest line (M above P) or the farthest
// (M below) bounds every t of the run. A run whose bound is below the band holds no
// candidate and no new maximum, so the result is bit for bit the brute force's. Points take
// their bounds from square blocks (MaxPyramid); the grid's rows from a pyramid sheared along
// the light (ShearedPyramid), where a ray's cells stay in five columns, and each point of a
// row first takes the best of its near lines with its neighbours (vector loops) and a
// sample where the last row's horizon lies along its ray: floors that skip most runs from
// the start.
//
// Why any order of skipping gives the same bits. A run is skipped only when its bound is
// below the band's floor at that moment; the floor only rises (t - band(t) grows with t), so
// a skipped sample is below the final floor too: it is neither the maximum nor a candidate.
// Every sample at or above the final floor is therefore visited, in the same order (toward the
// light), by any walk that skips only such runs. So the row walk (core/horizon_row.cpp) is
// free to test runs in the order that suits all of a row's points at once: the row's points
// share the lines and the alignment of the pyramid's runs (both depend on v alone), so they
// walk the aligned runs that tile the lines beyond their near lines together, near to far,
// each run tested for all of them in one branch-free loop and split into its halves (near
// first) for those that may reach it, down to 4 lines that are sampled. A floor may start
// from any sample of the ray (seeds: where the last row's point one line back along the ray
// found its horizon), and a point may stop once nothing left toward the light can reach it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/ray.hpp"

namespace hillshadow::core {

/// Maxima of 2^j x 2^j blocks of a canonical grid, j = 1 .. levels (level 0 is the grid):
/// NaN cells ignored, -inf for a block without a valid cell.
struct MaxPyramid {
    struct Level {
        int W = 0, N = 0;  ///< blocks per line, block lines
        std::vector<float> max;
        float at(int bu, int bv) const { return max[std::size_t(bv) * std::size_t(W) + std::size_t(bu)]; }
    };
    std::vector<Level> levels;  ///< levels[j - 1] is level j
    /// Per line v, the highest cell of lines 0 .. v: what a ray from beyond line v still crosses.
    std::vector<float> up_to;
};
/// reuse (may be null): a pyramid whose buffers the new one takes over (their pages reused).
MaxPyramid build_max_pyramid(const CanonicalGrid& g, MaxPyramid* reuse = nullptr);

/// A sample that may decide the horizon's rounding: its height and its distance in v-steps.
struct HorizonCandidate {
    double h = 0, k = 0;
};

/// What a ray's horizon is.
struct HorizonRay {
    /// t*: the highest blocking slope (rise per v-step, the light's s); -inf when the ray meets
    /// no valid sample, +inf when the sample at P itself (k = 0) is above P.
    double slope = -INFINITY;
    std::vector<HorizonCandidate> candidates;  ///< the samples within the band below slope
};

/// The band of slopes below t* whose samples are kept: far wider than the rounding of any t
/// (a relative 1e-6 of t*, and 1e-12 of the heights for a t* near 0), far narrower than what
/// a float32 angle can tell apart in the search that uses them.
inline constexpr double kBandOfSlope = 1e-6, kBandOfHeights = 1e-12;  // vulkan/shader_constants.h too
inline double horizon_band(double slope, double w, double highest) {
    return kBandOfSlope * std::abs(slope) + kBandOfHeights * (std::abs(w) + std::abs(highest)) + 1e-300;
}

/// The horizon of P's ray in direction Lu over grid g: the brute force (pyramid null, with
/// the early exit once the highest cell cannot reach the band) or the fast sweep. ray is
/// reused (its candidates' storage kept). samples, when given, counts the samples read.
void horizon_slope(const CanonicalGrid& g, const MaxPyramid* pyramid, double Lu, const QueryPoint& P, HorizonRay& ray,
                   std::size_t* samples = nullptr);

/// Where a grid point's ray meets the line d steps toward the light: the cell shift ceil(Lu d)
/// and the interpolation weight, as sample_position computes them (a grid point's rounding
/// depends on d alone), for d in [0, lines).
struct LineSteps {
    std::vector<std::int64_t> shift;
    std::vector<double> frac;
};
LineSteps line_steps(double Lu, int lines);

/// Maxima along the light of a grid sheared so that grid points' rays run down its columns:
/// line l's cell c is column c - shift[l] + F (F = shift[N - 1], so columns start at 0), and a
/// grid point (u, v)'s ray, whose cell on line l is u - shift[v - l], stays within columns
/// u + F - shift[v] - 2 .. + 2, its interpolation's right-hand cell included, whatever l:
/// shift[v - l] + shift[l] is the ceiling of two numbers summing to Lu v (within rounding),
/// so it lies in [shift[v] - 1, shift[v] + 2). Level j (from 2) holds per column the highest
/// cell of each aligned run of 2^j lines (NaN ignored, -inf for none): a run's bound for a
/// ray is the largest of five values, tight to the ray's own cells (the square blocks of
/// MaxPyramid are 2^j cells wide where the ray is two). The five are an upper bound for every
/// row; the row walk reads the ones its row's rays actually reach, 3 mostly (horizon_row.cpp,
/// ray_columns).
struct ShearedPyramid {
    static constexpr int kPad = 2;  ///< -inf columns on either side: a ray's five need no clipping
    int F = 0, columns = 0, stride = 0;
    int first_level = 2;
    std::vector<std::vector<float>> levels;  ///< levels[j - first_level]: ceil(N / 2^j) rows of stride
    std::vector<float> up_to;                ///< as MaxPyramid::up_to
    /// Per column, the highest cell of level beyond_level's rows 0 .. r, row r (stride as
    /// levels; empty when there is no such level): what a ray still crosses from line
    /// 2^beyond_level (r + 1) - 1 to the light, in its own columns.
    int beyond_level = 3;
    std::vector<float> beyond;
    /// Level j's row r from column 0 (columns -kPad .. columns - 1 + kPad readable).
    const float* row(int j, int r) const {
        return levels[std::size_t(j - first_level)].data() + std::size_t(r) * std::size_t(stride) + kPad;
    }
    int top_level() const { return first_level + int(levels.size()) - 1; }
    const float* beyond_row(int r) const { return beyond.data() + std::size_t(r) * std::size_t(stride) + kPad; }
};
/// reuse (may be null): a pyramid whose buffers the new one takes over (their pages reused).
ShearedPyramid build_sheared_pyramid(const CanonicalGrid& g, const LineSteps& steps, ShearedPyramid* reuse = nullptr);

/// The horizons of the grid points u in [u0, u1) of canonical row v at their heights plus
/// above_ground (nodata points: slope NaN): horizon_slope's result bit for bit, each line's
/// position read from the table, runs of lines skipped by the sheared pyramid's bounds (the
/// same test, all the row's points at once), the exit tightened to the highest cell of the
/// lines left in each ray's columns. A thread that calls it for rows v - 1 and v in turn (same
/// grid and span) seeds row v from row v - 1's horizons: faster, the same bits.
void horizon_row(const CanonicalGrid& g, const ShearedPyramid& pyramid, const LineSteps& steps, int v, int u0, int u1,
                 double above_ground, std::vector<HorizonRay>& rays);

}  // namespace hillshadow::core
