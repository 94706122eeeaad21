// A located CRS: PROJ's transformation from the file's coordinates to the CRS's own geographic
// CRS, and the meridian convergence from the derivatives of its inverse (the projection).
#include "sun/crs.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "sun/proj_objects.hpp"

namespace hillshadow::sun {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

/// 1 when `v` is 1 but for rounding (degree = pi/180 rad, read back from PROJ's database).
double snap_to_one(double v) { return std::abs(v - 1.0) < 1e-12 ? 1.0 : v; }

class ProjCrs {
public:
    explicit ProjCrs(ProjContext context) : ctx(std::move(context)) {}
    ProjContext ctx;  // first: destroyed last
    Pj horizontal;
    Pj to_geographic;  ///< normalised for visualisation: (easting, northing) -> (lon, lat)
    double coordinate_scale = 1;  ///< file units -> CRS units
    double unit_deg = 1;          ///< degrees per angular unit of the geographic CRS
    double prime_meridian_deg = 0;
    Ellipsoid ellipsoid;
    std::string ellipsoid_name, description;
    mutable std::mutex mutex;

    CrsPoint locate(double x, double y) const;
    bool round_trips(double x, double y, double tolerance) const;

private:
    bool forward(double lon_u, double lat_u, double& x, double& y) const;
    double convergence(double lon_u, double lat_u) const;
};

namespace {

bool finite(const PJ_COORD& c) { return std::isfinite(c.xy.x) && std::isfinite(c.xy.y); }

std::string fallback_ellipsoid_name(const Ellipsoid& e) {
    char text[96];
    if (e.f == 0)
        std::snprintf(text, sizeof text, "sphere R=%.3f m", e.a);
    else
        std::snprintf(text, sizeof text, "ellipsoid a=%.3f m 1/f=%.9g", e.a, 1.0 / e.f);
    return text;
}

}  // namespace

bool ProjCrs::forward(double lon_u, double lat_u, double& x, double& y) const {
    const PJ_COORD c = proj_trans(to_geographic.get(), PJ_INV, proj_coord(lon_u, lat_u, 0, 0));
    if (!finite(c)) return false;
    x = c.xy.x;
    y = c.xy.y;
    return true;
}

// gamma = -atan2(dx/dphi, dy/dphi): the direction of the meridian's image in the grid, as
// PROJ's proj_factors defines it. The derivatives are central differences of order 8 along the
// meridian, with a step of 0.2 degrees (shorter near a pole): their truncation error is below
// 1e-14 degrees for the projections of the Earth, and the rounding of coordinates of 1e7 m
// contributes about 1e-13 degrees. (proj_factors differentiates with h = 1e-5 rad to second
// order, about 1e-9 degrees: `proj -V` prints 8 decimals.)
double ProjCrs::convergence(double lon_u, double lat_u) const {
    static constexpr std::array<double, 4> kWeights = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
    const double lat = lat_u * unit_deg;
    double h_deg = std::min(0.2, (90.0 - std::abs(lat)) / 4.5);
    for (int attempt = 0; attempt < 4 && h_deg > 1e-9; ++attempt, h_deg /= 8) {
        const double h = h_deg / unit_deg;
        double dx = 0, dy = 0;
        bool ok = true;
        for (int k = 1; k <= 4 && ok; ++k) {
            double xp = 0, yp = 0, xm = 0, ym = 0;
            ok = forward(lon_u, lat_u + k * h, xp, yp) && forward(lon_u, lat_u - k * h, xm, ym);
            dx += kWeights[k - 1] * (xp - xm);
            dy += kWeights[k - 1] * (yp - ym);
        }
        if (ok && (dx != 0 || dy != 0)) return -std::atan2(dx, dy) * kDegreesPerRadian + 0.0;  // no -0
    }
    return NAN;  // at a pole, or where the projection is undefined around the point
}

CrsPoint ProjCrs::locate(double x, double y) const {
    const PJ_COORD c =
        proj_trans(to_geographic.get(), PJ_FWD, proj_coord(x * coordinate_scale, y * coordinate_scale, 0, 0));
    if (!finite(c)) return {};
    CrsPoint p;
    p.lat_deg = c.xy.y * unit_deg;
    p.lon_deg = c.xy.x * unit_deg + prime_meridian_deg;
    p.convergence_deg = convergence(c.xy.x, c.xy.y);
    p.valid = std::isfinite(p.lat_deg) && std::isfinite(p.lon_deg) && std::abs(p.lat_deg) <= 90.0 &&
              std::isfinite(p.convergence_deg);
    return p;
}

bool ProjCrs::round_trips(double x, double y, double tolerance) const {
    const PJ_COORD c =
        proj_trans(to_geographic.get(), PJ_FWD, proj_coord(x * coordinate_scale, y * coordinate_scale, 0, 0));
    if (!finite(c) || !(std::abs(c.xy.y * unit_deg) <= 90.0)) return false;
    double bx = 0, by = 0;
    if (!forward(c.xy.x, c.xy.y, bx, by)) return false;
    return std::abs(bx / coordinate_scale - x) <= tolerance && std::abs(by / coordinate_scale - y) <= tolerance;
}

Crs::Crs(std::unique_ptr<ProjCrs> impl) : impl_(std::move(impl)) {}
Crs::~Crs() = default;

CrsPoint Crs::to_geographic(double x, double y) const {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->locate(x, y);
}

bool Crs::round_trips(double x, double y, double tolerance) const {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->round_trips(x, y, tolerance);
}

const Ellipsoid& Crs::ellipsoid() const { return impl_->ellipsoid; }
const std::string& Crs::ellipsoid_name() const { return impl_->ellipsoid_name; }
const std::string& Crs::description() const { return impl_->description; }

bool Crs::equivalent_to(const Crs& other) const {
    if (this == &other) return true;
    const std::scoped_lock lock(impl_->mutex, other.impl_->mutex);
    return impl_->coordinate_scale == other.impl_->coordinate_scale &&
           proj_is_equivalent_to_with_ctx(impl_->ctx.get(), impl_->horizontal.get(), other.impl_->horizontal.get(),
                                          PJ_COMP_EQUIVALENT);
}

std::shared_ptr<const Crs> make_crs(ProjContext ctx, Pj horizontal, double coordinate_scale,
                                    const std::function<std::string(const std::string&)>& describe,
                                    std::string& why_not) {
    auto p = std::make_unique<ProjCrs>(std::move(ctx));  // not a context made to be replaced
    PJ_CONTEXT* c = p->ctx.get();
    p->horizontal = std::move(horizontal);
    p->coordinate_scale = snap_to_one(coordinate_scale);
    Pj geographic(proj_crs_get_geodetic_crs(c, p->horizontal.get()));
    if (!geographic || proj_get_type(geographic.get()) == PJ_TYPE_GEOCENTRIC_CRS) {
        why_not = "PROJ finds no geographic CRS under it";
        return nullptr;
    }
    Pj operation(proj_create_crs_to_crs_from_pj(c, p->horizontal.get(), geographic.get(), nullptr, nullptr));
    if (operation) p->to_geographic.reset(proj_normalize_for_visualization(c, operation.get()));
    if (!p->to_geographic) {
        why_not = "PROJ cannot transform it to geographic coordinates" +
                  (p->ctx.last_error().empty() ? "" : " (" + p->ctx.last_error() + ")");
        return nullptr;
    }
    const auto unit = axis_unit(c, geographic.get());
    if (!unit) {
        why_not = "PROJ gives no angular unit for its geographic CRS";
        return nullptr;
    }
    p->unit_deg = snap_to_one(unit->si * kDegreesPerRadian);
    if (Pj pm{proj_get_prime_meridian(c, geographic.get())}) {
        double longitude = 0, factor = 0;
        if (proj_prime_meridian_get_parameters(c, pm.get(), &longitude, &factor, nullptr))
            p->prime_meridian_deg = longitude * factor * kDegreesPerRadian;
    }
    Pj ellipsoid(proj_get_ellipsoid(c, geographic.get()));
    double a = 0, b = 0, inverse_f = 0;
    int computed = 0;
    if (!ellipsoid || !proj_ellipsoid_get_parameters(c, ellipsoid.get(), &a, &b, &computed, &inverse_f) || !(a > 0)) {
        why_not = "PROJ gives no ellipsoid for it";
        return nullptr;
    }
    p->ellipsoid = Ellipsoid{a, inverse_f > 0 ? 1.0 / inverse_f : (a - b) / a};
    p->ellipsoid_name = name_of(ellipsoid.get());
    if (p->ellipsoid_name.empty() || p->ellipsoid_name == "unknown" || p->ellipsoid_name == "unnamed")
        p->ellipsoid_name = fallback_ellipsoid_name(p->ellipsoid);
    p->description = describe(p->ellipsoid_name);
    return std::make_shared<const Crs>(std::move(p));
}

}  // namespace hillshadow::sun
