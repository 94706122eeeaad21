// The steps that every horizon walk shares (core/horizon.hpp derives them): the bound of a run
// of lines against a ray's band, a sample against it, and a sample added to the ray. Internal
// to the core's horizon files.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/horizon.hpp"

namespace hillshadow::core::horizon_walk {

/// The larger of two heights, NaN ignored (a NaN never occludes, so it never bounds).
inline float higher(float a, float b) { return b > a ? b : a; }

/// Whether no sample of the run can reach the band: (M - w) / k is the largest t any of them
/// can have (k the nearest line's distance when M is above P, the farthest's when below).
inline bool below_band(float M, double w, double k_near, double k_far, double floor_of_band) {
    if (M == -INFINITY) return true;
    const double rise = double(M) - w;
    // The division's answer without dividing, where it is certain: for a floor above 0, a rise
    // below floor k (1 - 4 eps) gives rise / k below the floor after rounding, and one above
    // floor k (1 + 4 eps) above it.
    if (rise >= 0 && floor_of_band > 0) {
        const double line = floor_of_band * k_near;
        if (rise < line * (1 - 0x1p-50)) return true;
        if (rise > line * (1 + 0x1p-50)) return false;
    }
    return (rise >= 0 ? rise / k_near : rise / k_far) < floor_of_band;
}

/// Whether a sample of height h at distance k may reach the band (slope >= floor): the same
/// shortcut, the division only where the product cannot tell.
inline bool may_reach_band(double h, double w, double k, double floor_of_band) {
    const double rise = h - w;
    if (floor_of_band > 0 && rise < floor_of_band * k * (1 - 0x1p-50)) return false;
    return rise / k >= floor_of_band;  // NaN (nodata) never reaches
}

/// Adds a sample's slope to the ray: a new maximum drops the candidates it leaves behind.
inline void add_sample(HorizonRay& ray, double h, double k, double t, double w, double highest) {
    if (t > ray.slope) {
        ray.slope = t;
        const double floor_of_band = t - horizon_band(t, w, highest);
        std::erase_if(ray.candidates, [&](const HorizonCandidate& c) { return (c.h - w) / c.k < floor_of_band; });
    }
    if (t >= ray.slope - horizon_band(ray.slope, w, highest)) ray.candidates.push_back({h, k});
}

}  // namespace hillshadow::core::horizon_walk
