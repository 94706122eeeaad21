// The extremes of a run of heights, NaN (nodata) ignored, on vectors. Pure arithmetic.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hillshadow::core {

/// The extreme of the valid (non-NaN) cells p[0, n) under `further` (which of two is further
/// out), `none` if there is none: eight independent lanes, so that the loop runs on vectors
/// (one accumulator made each cell wait for the last: the frames' line scans were 4 % of a
/// real-Earth mask on 3601^2, a whole DEM's scan 1 ms per Mpx). NaN never compares true, so
/// it is skipped; the extreme of the values is the same in any order (a zero's sign aside,
/// which no comparison with it sees).
template <class Further>
float extreme_valid(const float* p, std::size_t n, float none, Further further) {
    constexpr std::size_t kLanes = 8;
    float lane[kLanes];
    std::fill_n(lane, kLanes, none);
    const std::size_t whole = n - n % kLanes;
    for (std::size_t i = 0; i < whole; i += kLanes)
        for (std::size_t k = 0; k < kLanes; ++k) lane[k] = further(p[i + k], lane[k]) ? p[i + k] : lane[k];
    float out = none;
    for (std::size_t i = whole; i < n; ++i) out = further(p[i], out) ? p[i] : out;
    for (float v : lane) out = further(v, out) ? v : out;
    return out;
}

inline float highest_valid(const float* p, std::size_t n) {
    return extreme_valid(p, n, -INFINITY, [](float a, float b) { return a > b; });
}
inline float lowest_valid(const float* p, std::size_t n) {
    return extreme_valid(p, n, INFINITY, [](float a, float b) { return a < b; });
}

}  // namespace hillshadow::core
