// The lines that can shadow a rectangle of grid points (core/shadow_lines.hpp derives the test).
#include "core/shadow_lines.hpp"

#include <algorithm>
#include <cmath>

#include "core/extremes.hpp"

namespace hillshadow::core {

LineChunkMaxima line_chunk_maxima(const CanonicalGrid& g) {
    LineChunkMaxima m;
    m.N = g.N;
    m.chunks = (g.W + LineChunkMaxima::kChunk - 1) / LineChunkMaxima::kChunk;
    m.max.resize(std::size_t(m.N) * std::size_t(m.chunks));
#pragma omp parallel for schedule(static)
    for (int v = 0; v < g.N; ++v) {
        const float* row = g.row(v);
        for (int c = 0; c < m.chunks; ++c) {
            const int begin = c * LineChunkMaxima::kChunk, end = std::min(g.W, begin + LineChunkMaxima::kChunk);
            m.max[std::size_t(v) * std::size_t(m.chunks) + std::size_t(c)] = highest_valid(row + begin, std::size_t(end - begin));
        }
    }
    return m;
}

float lowest_in_rect(const CanonicalGrid& g, int u0, int v0, int W, int N) {
    float lo = INFINITY;
    for (int v = v0; v < v0 + N; ++v) lo = std::min(lo, lowest_valid(g.row(v) + u0, std::size_t(W)));  // neither is NaN
    return lo;
}

int first_shadowing_line(const LineChunkMaxima& m, int grid_W, const RayLight& L, int u0, int v0, int W, int N,
                         float lowest) {
    if (!(lowest < INFINITY)) return v0;  // no valid point: nothing to shadow
    int first = v0;
    for (int l = std::min(v0, m.N) - 1; l >= 0; --l) {
        // The band of cells the rectangle's rays read on line l, a cell wider each side.
        const double k_near = double(v0 - l), k_far = double(v0 + N - 1 - l);
        const double lo_cell = double(u0) - std::ceil(L.Lu * k_far) - 1.0;
        const double hi_cell = double(u0 + W) - std::floor(L.Lu * k_near) + 1.0;
        if (hi_cell < 0.0 || lo_cell > double(grid_W - 1)) continue;  // the band is off the line
        const int c0 = int(std::max(lo_cell, 0.0)) / LineChunkMaxima::kChunk;
        const int c1 = int(std::min(hi_cell, double(grid_W - 1))) / LineChunkMaxima::kChunk;
        float top = -INFINITY;
        for (int c = c0; c <= c1; ++c) top = std::max(top, m.at(l, c));
        if (double(top) > double(lowest) + L.s * k_near) first = l;  // ray_height's own expression
    }
    return first;
}

}  // namespace hillshadow::core
