// hillshadow — turning a sun direction into the canonical light of the SMap algorithm.
//
// Conventions:
//  * Angles in degrees. Azimuth: clockwise from grid north (the raster's "up"), any real value
//    (reduced modulo 360). Altitude: above the horizon, in [-90, 90]; <= 0 means the sun is down.
//  * Pixel sizes are ground lengths of one pixel along x (columns) and y (rows), > 0, in the
//    raster's horizontal units. Heights are in vertical units; z_factor (as gdaldem -z)
//    exaggerates them, scale (as gdaldem -s) is the number of vertical units per horizontal
//    unit. Heights are never rescaled: the ray slope s is expressed in raw vertical units.
//  * Canonical frame (Sakalauskas, "Hybrid Terrain Shadow Ray Casting", WSCG, section 3): the
//    grid is flipped and/or transposed so that a ray from a point toward the sun runs toward
//    decreasing v, moving Lu in -u per unit step in -v with 0 <= Lu <= 1, and rising s
//    vertical units per v-step. (The paper allows |Lu| <= 1; flipping u as well makes Lu >= 0,
//    which keeps beam indices monotone.) u is the canonical column, v the canonical row.
//  * Errors: hillshadow::UsageError for out-of-range parameters.
#pragma once

namespace hillshadow {

struct LightParams {
    double azimuth_deg = 315.0;   ///< clockwise from grid north
    double altitude_deg = 45.0;   ///< [-90, 90]
    double pixel_size_x = 1.0;    ///< ground length of a pixel along x, > 0
    double pixel_size_y = 1.0;    ///< ground length of a pixel along y, > 0
    double z_factor = 1.0;        ///< vertical exaggeration, > 0
    double scale = 1.0;           ///< vertical units per horizontal unit, > 0
};

/// The flips/transposition taking an original (x, y) grid to the canonical (u, v) grid.
/// Applied in this order: transpose (u<-y, v<-x), then flip u, then flip v.
struct Octant {
    bool transpose = false;
    bool flip_u = false;
    bool flip_v = false;
    friend bool operator==(const Octant&, const Octant&) = default;
};

struct CanonicalLight {
    Octant octant;
    double Lu = 0.0;             ///< |u| change per v-step, in [0, 1]
    double s = 0.0;              ///< ray rise per v-step, in vertical units (>= 0)
    bool below_horizon = false;  ///< altitude <= 0: everything (but nodata) is in shadow
};

/// @exception UsageError altitude outside [-90, 90], non-finite azimuth, pixel size, z_factor
///            or scale not > 0.
CanonicalLight canonical_light(const LightParams& params);

/// The ground length of one canonical v-step of `light` (made from params), horizontal units.
double canonical_ground_step(const LightParams& params, const CanonicalLight& light);
/// The ray's rise per v-step at an altitude in (0, 90]: canonical_light's s, the same
/// arithmetic, for a direction whose ground step is known (horizon.hpp searches altitudes so).
double canonical_rise(const LightParams& params, double ground_step, double altitude_deg);

}  // namespace hillshadow
