// How a horizon ray's slope becomes the angle written (include/hillshadow/horizon.hpp states the
// rounding): the flat frame's float32 search against the mask's own test, its shortcut where
// rounding cannot decide it, the real Earth's tilted angle, and what a Vulkan device's ray
// settles without the host.
#pragma once

#include <optional>

#include "core/horizon.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/light.hpp"
#include "vulkan/horizon_device.hpp"

namespace hillshadow::cpu {

/// How a ray's slope becomes the angle written.
struct AngleRule {
    LightParams light;         ///< the direction (its altitude is replaced in the search)
    double ground_step = 1;    ///< of one v-step (canonical_ground_step)
    double rise_per_tan = 1;   ///< the rise per v-step of a light whose altitude has tangent 1
};

AngleRule angle_rule(const LightParams& light, const CanonicalLight& canonical);

/// What the angle's shortcut needs of a ray's candidates: their nearest line and highest |h|
/// (a superset of the candidates gives bounds no tighter, so the shortcut is never surer).
struct CandidateBounds {
    double nearest = INFINITY, tallest = 0;
};

/// The flat angle: the smallest float32 altitude in (0, 90] at which nothing blocks, found
/// next to the slope's own angle (a step or two of float32 either way). Below 0 nothing
/// blocks any positive altitude (a sample blocks only when it is above P), so the angle
/// itself is written.
float exact_angle(const core::HorizonRay& ray, double w, const AngleRule& rule);

/// The angle above a tilted horizontal: the ray's slope plus the tilt (rise per v-step of the
/// pixel's own horizontal below the frame's plane), as a real-Earth angle.
float tilted_angle(double slope, double tilt, const AngleRule& rule);

/// The angle that the device's ray settles without the host: none for a tie, or for a flat
/// angle whose float32 rounding its candidates' bounds leave open (vulkan/horizon_device.hpp).
std::optional<float> settled_angle(const vulkan::DeviceRay& d, double tilt, double w, bool earth,
                                   const AngleRule& rule);

/// The points of one band of a Vulkan device's horizon rays (default 2^22, 128 MB of them);
/// for the tests, which make it small to walk a grid in several bands.
void set_horizon_device_band_points(std::size_t points);

}  // namespace hillshadow::cpu
