#include "cpu/horizon_angle.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace hillshadow::cpu {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Whether no candidate blocks the light of altitude alt (the mask's test, core/ray.hpp's
/// ray_height: P.w + s * k, so the same rounding).
bool lit_at(const core::HorizonRay& ray, double w, const AngleRule& rule, float alt) {
    const double s = canonical_rise(rule.light, rule.ground_step, alt);
    for (const core::HorizonCandidate& c : ray.candidates)
        if (c.h > w + s * c.k) return false;
    return true;
}

/// The search's answer without the search, where rounding cannot decide it. The angle A (in
/// degrees, real numbers) whose rise is the slope t* lies between two float32 altitudes, down
/// < A <= up. lit_at(up) holds when up's rise exceeds t* by more than every rounding of the
/// comparison, and lit_at(down) fails when its rise is below t* by as much: then up is the
/// smallest float32 altitude at which nothing blocks, the search's own answer (its lit_at is
/// monotone in the altitude, as the search assumes). The rise changes by rise_per_tan (1 +
/// tan^2 A) per radian, so the gaps are measured as rises. What rounding can move, in rise
/// per v-step: the mask's test fl(w + fl(s k)) against h (2^-52 (|w| + |h|) / k), the slope's
/// own (h - w) / k as much, and canonical_rise's tangent of the altitude in radians, a few ulps
/// of s times 2x / sin 2x (at most 90 below 89 degrees): under 2e-15 (|w| + |h|) / k and
/// 3e-14 s, k the candidates' least distance (or 1). The margins are 50 and 30 times these.
/// An altitude closer to A than that takes the search: 0.08-0.09 % of the bench fBm's pixels,
/// 0.12 % of 10 000 points in 48 directions. Two tangents per pixel and the search's loops
/// were a third of a flat `horizon` run.
std::optional<float> angle_beyond_rounding(const CandidateBounds& c, double slope, double w, double angle_deg,
                                           const AngleRule& rule) {
    // Neighbours of a positive float32 by its bits (std::nextafter's answer there, without a call).
    const auto step = [](float x, int by) { return std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) + std::uint32_t(by)); };
    float up = float(angle_deg);
    if (!(up > 0.0f) || !(up < 89.0f)) return std::nullopt;
    if (double(up) < angle_deg) up = step(up, 1);
    const float down = step(up, -1);
    if (!(down > 0.0f)) return std::nullopt;
    const double heights = std::max(std::abs(w), std::abs(w) + c.tallest);
    const double k_min = std::min(1.0, c.nearest);  // a point off the pixel centres may have a candidate nearer than a step
    if (!(k_min > 0)) return std::nullopt;
    const double t = slope / rule.rise_per_tan;
    const double rise_per_degree = rule.rise_per_tan * (1.0 + t * t) * kDeg;
    const double uncertain = 1e-13 * heights / k_min + 1e-12 * std::abs(slope);
    if ((double(up) - angle_deg) * rise_per_degree > uncertain && (angle_deg - double(down)) * rise_per_degree > uncertain)
        return up;
    return std::nullopt;
}

CandidateBounds bounds_of(const core::HorizonRay& ray) {
    CandidateBounds b;
    for (const core::HorizonCandidate& c : ray.candidates) {
        b.tallest = std::max(b.tallest, std::abs(c.h));
        b.nearest = std::min(b.nearest, c.k);
    }
    return b;
}

/// The flat angle where no search is needed (exact_angle's answer, or none): the open sky, a
/// buried point, an angle at or below 0, or one beyond rounding.
std::optional<float> quick_angle(double slope, const CandidateBounds& c, double w, const AngleRule& rule) {
    if (slope == -INFINITY) return kHorizonOpenSky;
    if (slope == INFINITY) return kHorizonBuried;
    const double angle_deg = std::atan(slope / rule.rise_per_tan) / kDeg;
    const float a = float(angle_deg);
    if (!(a > 0.0f)) return a;
    return angle_beyond_rounding(c, slope, w, angle_deg, rule);
}

}  // namespace

AngleRule angle_rule(const LightParams& light, const CanonicalLight& canonical) {
    AngleRule r{light, canonical_ground_step(light, canonical), 1};
    r.rise_per_tan = r.ground_step * light.scale / light.z_factor;
    return r;
}

float exact_angle(const core::HorizonRay& ray, double w, const AngleRule& rule) {
    if (const std::optional<float> quick = quick_angle(ray.slope, bounds_of(ray), w, rule)) return *quick;
    float a = float(std::atan(ray.slope / rule.rise_per_tan) / kDeg);
    for (int i = 0; i < 64 && a < 90.0f && !lit_at(ray, w, rule, a); ++i) a = std::nextafter(a, 90.0f);
    for (int i = 0; i < 64; ++i) {
        const float below = std::nextafter(a, 0.0f);
        if (!(below > 0.0f) || !lit_at(ray, w, rule, below)) break;
        a = below;
    }
    return a;
}

float tilted_angle(double slope, double tilt, const AngleRule& rule) {
    if (slope == -INFINITY) return kHorizonOpenSky;
    if (slope == INFINITY) return kHorizonBuried;
    return float(std::atan((slope + tilt) / rule.rise_per_tan) / kDeg);
}

std::optional<float> settled_angle(const vulkan::DeviceRay& d, double tilt, double w, bool earth,
                                   const AngleRule& rule) {
    if (d.tie()) return std::nullopt;
    const double k = d.k(), slope = k > 0 ? d.rise / k : -INFINITY;  // the CPU's division of the CPU's rise
    if (earth) return tilted_angle(slope, tilt, rule);
    return quick_angle(slope, k > 0 ? CandidateBounds{d.nearest, d.tallest} : CandidateBounds{}, w, rule);
}


}  // namespace hillshadow::cpu
