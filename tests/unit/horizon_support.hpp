// What the horizon suites share: their directions and terrains, a direction's light, and a
// bitwise comparison of two horizon rasters.
#pragma once

#include <algorithm>
#include <cstring>
#include <vector>

#include "hillshadow/light.hpp"
#include "terrains.hpp"

namespace hillshadow::test {

/// Grid diagonals, off-diagonal and transposed octants, both senses.
inline const std::vector<double>& horizon_directions() {
    static const std::vector<double> d = {0.0, 45.0, 63.4, 90.0, 137.0, 225.0, 251.3, 315.0};
    return d;
}

/// The adversarial terrains of the horizon tests.
inline std::vector<Terrain> horizon_terrains() {
    return {fbm(157, 131, 3, 300.0), with_voids(fbm(120, 140, 9), 4), knife_ridges(96), spike(80), steps(90),
            tilted_plane(70, 0.3, -0.7)};
}

/// The light of a direction (its altitude unused by horizons) over pixels of px x py.
inline LightParams horizon_direction(double azimuth, double px = 30.0, double py = 30.0) {
    LightParams p;
    p.azimuth_deg = azimuth;
    p.pixel_size_x = px;
    p.pixel_size_y = py;
    return p;
}

/// Pixels whose float32 values differ in any bit (every pixel when the sizes differ).
inline std::size_t bitwise_differences(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    return n;
}

}  // namespace hillshadow::test
