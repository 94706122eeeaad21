// The sky view of a set of horizons (include/hillshadow/horizon.hpp gives the formulas and their
// sources). Pure arithmetic, no I/O.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hillshadow/error.hpp"
#include "hillshadow/horizon.hpp"

namespace hillshadow {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Dozier and Frew's integrand over the zenith angle, from the zenith down to Z, of the cosine
/// of incidence on a surface whose unit normal has components `along` (the direction's
/// horizontal unit vector) and `up`: 2 times the integral of cos(i) sin(theta) dtheta.
double g(double Z, double along, double up) {
    const double s = std::sin(Z), c = std::cos(Z);
    return up * s * s + along * (Z - s * c);
}

}  // namespace

double sky_hidden(double horizon_deg, double along, double up) {
    // The surface's own horizon: where the cosine of incidence falls to 0 in this direction.
    const double own = 0.5 * std::numbers::pi + std::atan2(along, up);
    const double terrain = (90.0 - horizon_deg) * kDeg;
    return terrain < own ? std::max(0.0, g(own, along, up) - g(terrain, along, up)) : 0.0;
}

SkyView::SkyView(std::size_t pixels, int directions)
    : n_(directions), sin_sum_(pixels, 0.0), zenith_sum_(pixels, 0.0), hidden_sum_(pixels, 0.0), up_(pixels, kNaN),
      band_weight_(pixels, 0.0), band_open_(pixels, 0.0) {
    if (directions < 1) throw UsageError("the sky view needs at least one direction");
}

void SkyView::add(const std::vector<float>& horizon, const std::vector<double>& along, const std::vector<double>& up) {
    const std::size_t n = sin_sum_.size();
    if (horizon.size() != n || along.size() != n || up.size() != n)
        throw Error("sky view: a direction's rasters do not match the pixels");
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i) {
        const double H = horizon[std::size_t(i)];
        sin_sum_[std::size_t(i)] += std::sin(std::max(H, 0.0) * kDeg);  // NaN stays NaN: nodata
        zenith_sum_[std::size_t(i)] += 90.0 - H;
        up_[std::size_t(i)] = up[std::size_t(i)];
        hidden_sum_[std::size_t(i)] += std::isnan(H) ? kNaN : sky_hidden(H, along[std::size_t(i)], up[std::size_t(i)]);
        const double w = std::max(0.0, along[std::size_t(i)]);  // NaN: no normal, then 0
        band_weight_[std::size_t(i)] += w;
        band_open_[std::size_t(i)] += w * std::clamp(1.0 - H / kHorizonBandDeg, 0.0, 1.0);  // NaN H: NaN
    }
}

std::vector<float> SkyView::svf() const {
    std::vector<float> out(sin_sum_.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(1.0 - sin_sum_[i] / n_);
    return out;
}

std::vector<float> SkyView::openness() const {
    std::vector<float> out(zenith_sum_.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(zenith_sum_[i] / n_);
    return out;
}

std::vector<float> SkyView::skyfactor() const {
    std::vector<float> out(hidden_sum_.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(0.5 * (1.0 + up_[i]) - hidden_sum_[i] / n_);
    return out;
}

std::vector<float> SkyView::horizon_band() const {
    std::vector<float> out(band_weight_.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double sin_slope = std::sqrt(std::max(0.0, 1.0 - up_[i] * up_[i]));  // NaN up: NaN
        const double open = band_weight_[i] > 0 ? band_open_[i] / band_weight_[i] : 1.0;
        out[i] = float(std::isnan(hidden_sum_[i]) ? kNaN : sin_slope * open);
    }
    return out;
}

}  // namespace hillshadow
