// The sky view of a set of horizons (include/hillshadow/horizon.hpp gives the formulas and their
// sources). Pure arithmetic, no I/O.
#include <algorithm>
#include <array>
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

/// sky_hidden of a horizon of elevation H (radians; its sine and cosine given), with one
/// arctangent where the terrain hides anything and none where it does not. The surface's own
/// horizon is at Z_own = 90 deg + theta, theta = atan2(along, up), and for up > 0 (every
/// terrain normal) Z < Z_own exactly when the horizon's direction (cos H, sin H) in the plane
/// of (along, up) lies above the surface: along cos H + up sin H > 0. There, with Z = 90 deg
/// - H (sin Z = cos H, cos Z = sin H) and at Z_own sin = up / r, cos = -along / r (r^2 =
/// along^2 + up^2):
///     g(Z_own) = up^3 / r^2 + along (Z_own + along up / r^2) = up + along Z_own
///     g(Z_own) - g(Z) = up sin^2 H + along (theta + H + sin H cos H)
/// and theta = atan(along / up) for up > 0 (an arctangent of one argument costs half of
/// atan2's, and the difference has no cancellation of two large terms).
double hidden(double H, double sin_h, double cos_h, double along, double up) {
    if (!(up > 0)) {  // not a terrain normal: the definition as it reads (NaN gives 0)
        const double own = 0.5 * std::numbers::pi + std::atan2(along, up), Z = 0.5 * std::numbers::pi - H;
        return Z < own ? std::max(0.0, g(own, along, up) - g(Z, along, up)) : 0.0;
    }
    if (!(along * cos_h + up * sin_h > 0)) return 0.0;
    return std::max(0.0, up * sin_h * sin_h + along * (std::atan(along / up) + H + sin_h * cos_h));
}

/// (-1)^k / n! for n = 2k + odd, k = 0 .. count - 1: a Taylor series' coefficients.
template <int count>
constexpr std::array<double, count> alternating_inverse_factorials(int odd) {
    std::array<double, count> a{};
    for (int k = 0; k < count; ++k) {
        double f = 1.0;
        for (int m = 2; m <= 2 * k + odd; ++m) f *= double(m);
        a[std::size_t(k)] = (k % 2 ? -1.0 : 1.0) / f;
    }
    return a;
}
constexpr auto kSinSeries = alternating_inverse_factorials<10>(1);  // x^1 .. x^19
constexpr auto kCosSeries = alternating_inverse_factorials<11>(0);  // x^0 .. x^20

/// The sine and cosine of x, |x| <= pi / 2 (an elevation in radians): their Taylor series to
/// x^19 / 19! and x^20 / 20!, in Horner's form. The remainders are below |x|^21 / 21! = 2.6e-16
/// and |x|^22 / 22! = 2e-17 at pi / 2, and the evaluation is within 4.5e-16 of the true values
/// (measured on 2e5 random x): a few ulps, without the call and branches of std::sincos, once
/// per pixel and direction of a sky view.
struct SinCos {
    double sin, cos;
};
inline SinCos sin_cos_of_elevation(double x) {
    const double x2 = x * x;
    double s = 0.0, c = 0.0;
    for (int k = 9; k >= 0; --k) s = s * x2 + kSinSeries[std::size_t(k)];
    for (int k = 10; k >= 0; --k) c = c * x2 + kCosSeries[std::size_t(k)];
    return {x * s, c};
}

}  // namespace

double sky_hidden(double horizon_deg, double along, double up) {
    const double H = horizon_deg * kDeg;
    return hidden(H, std::sin(H), std::cos(H), along, up);
}

SkyView::SkyView(std::size_t pixels, int directions, SkySums sums) : n_(directions) {
    if (directions < 1) throw UsageError("the sky view needs at least one direction");
    if (sums.svf) sin_sum_.assign(pixels, 0.0);
    if (sums.openness) zenith_sum_.assign(pixels, 0.0);
    if (sums.skyfactor) hidden_sum_.assign(pixels, 0.0);
    if (sums.skyfactor || sums.band) up_.assign(pixels, kNaN);
    if (sums.band) {
        band_weight_.assign(pixels, 0.0);
        band_open_.assign(pixels, 0.0);
    }
}

namespace {

/// One direction's horizon H (degrees, NaN: nodata) into a pixel's sums, the ones that exist
/// (null otherwise): each product's term as the header states it.
struct PixelSums {
    double *sin_sum, *zenith_sum, *hidden_sum, *band_weight, *band_open;
};
[[gnu::always_inline]] inline void add_direction(double H, double a, double u, const PixelSums& p) {
    if (p.sin_sum || p.hidden_sum) {
        const SinCos h = sin_cos_of_elevation(H * kDeg);  // H in [-90, 90] degrees, or NaN
        if (p.sin_sum) *p.sin_sum += H > 0 || std::isnan(H) ? h.sin : 0.0;  // sin of H clamped at 0; NaN: nodata
        if (p.hidden_sum) *p.hidden_sum += std::isnan(H) ? kNaN : hidden(H * kDeg, h.sin, h.cos, a, u);
    }
    if (p.zenith_sum) *p.zenith_sum += 90.0 - H;
    if (p.band_weight) {
        const double w = std::max(0.0, a);  // NaN: no normal, then 0
        *p.band_weight += w;
        *p.band_open += w * std::clamp(1.0 - H / kHorizonBandDeg, 0.0, 1.0);  // NaN H: NaN
    }
}

double* element(std::vector<double>& v, std::ptrdiff_t i) { return v.empty() ? nullptr : v.data() + i; }

std::vector<float> product(const std::vector<double>& sums, const char* name) {
    if (sums.empty()) throw Error(std::string("sky view: ") + name + " was not accumulated (SkySums)");
    return std::vector<float>(sums.size());
}

}  // namespace

void SkyView::add(const std::vector<float>& horizon, const std::vector<double>& along, const std::vector<double>& up) {
    const std::size_t n = horizon.size();
    const std::size_t expected =
        std::max({sin_sum_.size(), zenith_sum_.size(), hidden_sum_.size(), band_weight_.size()});
    if (n != expected || along.size() != n || up.size() != n)
        throw Error("sky view: a direction's rasters do not match the pixels");
    if (added_++ == 0 && !up_.empty()) std::copy(up.begin(), up.end(), up_.begin());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i) {
        const PixelSums p{element(sin_sum_, i), element(zenith_sum_, i), element(hidden_sum_, i),
                          element(band_weight_, i), element(band_open_, i)};
        add_direction(horizon[std::size_t(i)], along[std::size_t(i)], up[std::size_t(i)], p);
    }
}

std::vector<float> SkyView::svf() const {
    std::vector<float> out = product(sin_sum_, "svf");
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(1.0 - sin_sum_[i] / n_);
    return out;
}

std::vector<float> SkyView::openness() const {
    std::vector<float> out = product(zenith_sum_, "openness");
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(zenith_sum_[i] / n_);
    return out;
}

std::vector<float> SkyView::skyfactor() const {
    std::vector<float> out = product(hidden_sum_, "skyfactor");
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(0.5 * (1.0 + up_[i]) - hidden_sum_[i] / n_);
    return out;
}

/// Nodata where a direction's horizon is NaN: band_open_ is then NaN (its weight is finite,
/// 0 without a normal), as the skyfactor's sum is.
std::vector<float> SkyView::horizon_band() const {
    std::vector<float> out = product(band_open_, "the horizon band");
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double sin_slope = std::sqrt(std::max(0.0, 1.0 - up_[i] * up_[i]));  // NaN up: NaN
        const double open = band_weight_[i] > 0 ? band_open_[i] / band_weight_[i] : 1.0;
        out[i] = float(std::isnan(band_open_[i]) ? kNaN : sin_slope * open);
    }
    return out;
}

}  // namespace hillshadow
