// Textbook (unoptimised, trigonometric) versions of gdaldem's shading formulas, written
// independently of the kernel's operation order, with the cast-shadow rules of hillshade.hpp.
// They return the float shading x of hillshade_float for an interior pixel.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hillshadow/hillshade.hpp"

namespace hillshadow::test {

struct RefGradient {
    double x = 0, y = 0;        ///< gdaldem's gradient: unscaled-z height differences over ewres / nsres
    double x_raw = 0, y_raw = 0;  ///< right-minus-left and bottom-minus-top differences (Igor's aspect)
};

inline RefGradient ref_gradient(const std::vector<float>& h, int width, int r, int c, const HillshadeParams& p) {
    const auto at = [&](int dr, int dc) { return double(h[std::size_t(r + dr) * width + (c + dc)]); };
    RefGradient g;
    if (p.alg == ShadingAlgorithm::Horn) {
        g.x_raw = (at(-1, 1) + 2 * at(0, 1) + at(1, 1)) - (at(-1, -1) + 2 * at(0, -1) + at(1, -1));
        g.y_raw = (at(1, -1) + 2 * at(1, 0) + at(1, 1)) - (at(-1, -1) + 2 * at(-1, 0) + at(-1, 1));
    } else {
        g.x_raw = at(0, 1) - at(0, -1);
        g.y_raw = at(1, 0) - at(-1, 0);
    }
    g.x = -g.x_raw / p.ewres;
    g.y = g.y_raw / p.nsres;
    return g;
}

/// gdaldem's z scaling: the Horn sums span 8 pixel sizes, the ZevenbergenThorne ones 2.
inline double ref_zs(const HillshadeParams& p) {
    return p.z_factor / ((p.alg == ShadingAlgorithm::Horn ? 8 : 2) * p.scale);
}

/// cos(incidence) = sin(alt) cos(slope) + cos(alt) sin(slope) cos(az - 90deg - aspect).
inline double ref_cos_incidence(const RefGradient& g, double zs, double az_deg, double alt_deg) {
    const double d2r = M_PI / 180;
    const double slope = std::atan(zs * std::hypot(g.x, g.y));
    const double aspect = std::atan2(g.y, g.x);
    return std::sin(alt_deg * d2r) * std::cos(slope) +
           std::cos(alt_deg * d2r) * std::sin(slope) * std::cos(az_deg * d2r - M_PI / 2 - aspect);
}

/// The shading of one interior pixel; f[k] = 1 - strength for shadowed lights, else 1.
inline double ref_shading(const RefGradient& g, const HillshadeParams& p, const double* f) {
    const double zs = ref_zs(p), d2r = M_PI / 180;
    const double slope = std::atan(zs * std::hypot(g.x, g.y));
    switch (p.mode) {
        case ShadingMode::Plain:
            return std::max(f[0] * ref_cos_incidence(g, zs, p.azimuth_deg, p.altitude_deg), 0.0);
        case ShadingMode::Combined: {
            double cos_i = ref_cos_incidence(g, zs, p.azimuth_deg, p.altitude_deg);
            if (cos_i > 0) cos_i *= f[0];
            return std::max(1 - (std::acos(cos_i) / (M_PI / 2)) * (slope / (M_PI / 2)), 0.0);
        }
        case ShadingMode::Multidirectional: {
            const double az[4] = {225, 270, 315, 360};
            if (g.x == 0 && g.y == 0) return std::sin(p.altitude_deg * d2r) * (f[0] + f[1] + f[2] + f[3]) / 4;
            const double aspect = std::atan2(g.y, g.x);
            double x = 0;
            for (int k = 0; k < 4; ++k) {
                const double weight = std::pow(std::sin(aspect - az[k] * d2r), 2) / 2;  // sums to 1
                x += weight * f[k] * std::max(ref_cos_incidence(g, zs, az[k], p.altitude_deg), 0.0);
            }
            return x;
        }
        case ShadingMode::Igor: {
            const double aspect = std::atan2(g.y_raw, -g.x_raw);  // downhill direction, math angle
            double diff = std::fmod(std::abs(aspect - (1.5 * M_PI - p.azimuth_deg * d2r)), 2 * M_PI);
            if (diff > M_PI) diff = 2 * M_PI - diff;
            const double lit = f[0] * diff / M_PI;  // 1 facing the light, 0 facing away
            return 1 - (slope / (M_PI / 2)) * (1 - lit);
        }
    }
    return 0;
}

}  // namespace hillshadow::test
