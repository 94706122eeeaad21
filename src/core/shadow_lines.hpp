// The lines toward the light that can shadow a rectangle of grid points, for the SMap of a part
// of a grid (a real-Earth frame's block, a tile inside its context). Pure arithmetic, no I/O.
//
// Derivation. A grid point P = (u, v) of the rectangle [u0, u0 + W) x [v0, v0 + N) at height
// w = h(u, v) + above_ground (above_ground >= 0) is in shadow when a sample of its ray is above
// the ray: sample_height(line l) > w + s k with k = v - l (core/ray.hpp; k is an exact
// integer). Let lo be the lowest valid cell of the rectangle. Rounding is monotone, so
// fl(h + above_ground) >= lo, fl(s k) >= fl(s (v0 - l)) for s >= 0 and k >= v0 - l, and the
// ray's height fl(w + fl(s k)) >= bound(l) = fl(lo + fl(s (v0 - l))). An interpolated height
// never exceeds the larger of its two cells, in floating point too (h0 + f (h1 - h0) with
// f in [0, 1]), and the samples of the rectangle's rays on line l read cells
// u - ceil(Lu k) and the one after, for u in [u0, u0 + W) and k in [v0 - l, v0 + N - 1 - l]:
// within [u0 - ceil(Lu (v0 + N - 1 - l)), u0 + W - floor(Lu (v0 - l))], widened by a cell
// each side for the rounding of Lu k. So when the highest cell of that band of line l is at
// or below bound(l), no ray of the rectangle is shadowed by line l. The SMap sweep of the
// rectangle's beams may then start at the lowest line that fails this test: a query that
// finds no link beyond it ends lit, as the ray cast does, since no line before it can
// shadow (a NaN cell never bounds: a NaN sample never occludes). The bound is per line, so
// it follows the terrain rather than one height range: at a high sun the sweep of a block
// whose region was cut for the day's lowest sun reads a few hundred lines, not thousands.
#pragma once

#include <vector>

#include "core/ray.hpp"

namespace hillshadow::core {

/// Per line of a canonical grid, the highest valid cell of each run of kChunk cells (-inf
/// where a run has none).
struct LineChunkMaxima {
    static constexpr int kChunk = 64;
    int N = 0, chunks = 0;  ///< lines, runs per line
    std::vector<float> max;
    float at(int line, int chunk) const { return max[std::size_t(line) * std::size_t(chunks) + std::size_t(chunk)]; }
};
LineChunkMaxima line_chunk_maxima(const CanonicalGrid& g);

/// The lowest valid cell of the rectangle [u0, u0 + W) x [v0, v0 + N) (+inf if none).
float lowest_in_rect(const CanonicalGrid& g, int u0, int v0, int W, int N);

/// The first line (the lowest index) whose samples can shadow a grid point of the rectangle
/// under light L (L.s >= 0), its lowest cell `lowest` (lowest_in_rect): v0 when no line before
/// the rectangle can.
int first_shadowing_line(const LineChunkMaxima& m, int grid_W, const RayLight& L, int u0, int v0, int W, int N,
                         float lowest);

}  // namespace hillshadow::core
