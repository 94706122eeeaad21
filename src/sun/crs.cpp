// The projections of the CRS model, each a thin adapter from GeoTIFF's parameters (false
// easting/northing, origin latitude, linear unit) to GeographicLib's origin-centred classes.
#include "sun/crs.hpp"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/LambertConformalConic.hpp>
#include <GeographicLib/Math.hpp>
#include <GeographicLib/PolarStereographic.hpp>
#include <GeographicLib/TransverseMercator.hpp>

#include <cmath>
#include <cstdio>

namespace hillshadow::sun {
namespace {

using GeographicLib::Math;

constexpr double kDegree = 180.0 / 3.14159265358979323846;

CrsPoint point(double lat, double lon, double gamma) {
    const bool ok = std::isfinite(lat) && std::isfinite(lon) && std::isfinite(gamma) &&
                    std::abs(lat) <= 90.0;
    return {lat, lon, gamma, ok};
}

bool same(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

class Geographic final : public Crs {
public:
    Geographic(const Ellipsoid& e, double unit_deg, double pm_deg, std::string d)
        : Crs(e, std::move(d)), unit_deg_(unit_deg), pm_deg_(pm_deg) {}
    // Longitudes are not wrapped: a grid crossing the antimeridian stays continuous.
    CrsPoint to_geographic(double x, double y) const override {
        return point(y * unit_deg_, x * unit_deg_ + pm_deg_, 0.0);
    }

private:
    double unit_deg_, pm_deg_;
};

class WebMercator final : public Crs {
public:
    explicit WebMercator(std::string d) : Crs(Ellipsoid{}, std::move(d)) {}
    // EPSG:3857 is the spherical Mercator formula applied to WGS 84 coordinates: conformal on
    // the sphere only, and north-up everywhere (gamma = 0).
    CrsPoint to_geographic(double x, double y) const override {
        const double a = GeographicLib::Constants::WGS84_a();
        return point(std::atan(std::sinh(y / a)) * kDegree, x / a * kDegree, 0.0);
    }
};

/// A GeographicLib projection with Forward/Reverse(lon0, ...) — TransverseMercator or
/// LambertConformalConic — placed as GeoTIFF places it: GeographicLib's northings are 0 on its
/// own origin latitude (the equator for TM, between the standard parallels for LCC), GeoTIFF's
/// false northing is given at p.lat0, so y is shifted by the northing of (lat0, lon0).
template <typename Projection>
class OriginShifted final : public Crs {
public:
    OriginShifted(const Ellipsoid& e, Projection projection, const ProjectionParams& p, std::string d)
        : Crs(e, std::move(d)), projection_(std::move(projection)), p_(p) {
        double x = 0;
        projection_.Forward(p.lon0, p.lat0, p.lon0, x, y0_);
    }
    CrsPoint to_geographic(double x, double y) const override {
        double lat = 0, lon = 0, gamma = 0, k = 0;
        projection_.Reverse(p_.lon0, x * p_.unit_m - p_.false_easting,
                            y * p_.unit_m - p_.false_northing + y0_, lat, lon, gamma, k);
        return point(lat, lon, gamma);
    }

private:
    Projection projection_;
    ProjectionParams p_;
    double y0_ = 0;
};

using TransverseMercator = OriginShifted<GeographicLib::TransverseMercator>;
using LambertConic = OriginShifted<GeographicLib::LambertConformalConic>;

class PolarStereo final : public Crs {
public:
    PolarStereo(const Ellipsoid& e, GeographicLib::PolarStereographic ps, bool north,
                const ProjectionParams& p, std::string d)
        : Crs(e, std::move(d)), ps_(std::move(ps)), north_(north), p_(p) {}
    // GeographicLib's polar stereographic has its y axis on the Greenwich meridian; rotating
    // the longitude by lon0 gives GeoTIFF's straight-vertical-pole meridian. Gamma depends on
    // lon - lon0 only, so it is unchanged by the rotation.
    CrsPoint to_geographic(double x, double y) const override {
        double lat = 0, lon = 0, gamma = 0, k = 0;
        ps_.Reverse(north_, x * p_.unit_m - p_.false_easting, y * p_.unit_m - p_.false_northing,
                    lat, lon, gamma, k);
        return point(lat, Math::AngNormalize(lon + p_.lon0), gamma);
    }

private:
    GeographicLib::PolarStereographic ps_;
    bool north_;
    ProjectionParams p_;
};

}  // namespace

std::string ellipsoid_name(const Ellipsoid& e) {
    if (same(e.a, 6378137.0, 1e-6) && e.f > 0) {
        if (same(1.0 / e.f, 298.257223563, 1e-7)) return "WGS 84";
        if (same(1.0 / e.f, 298.257222101, 1e-7)) return "GRS 1980";
    }
    char text[96];
    if (e.f == 0)
        std::snprintf(text, sizeof text, "sphere R=%.3f m", e.a);
    else
        std::snprintf(text, sizeof text, "ellipsoid a=%.3f m 1/f=%.9g", e.a, 1.0 / e.f);
    return text;
}

std::unique_ptr<const Crs> make_geographic(const Ellipsoid& e, double unit_deg,
                                           double prime_meridian_deg, std::string description) {
    return std::make_unique<Geographic>(e, unit_deg, prime_meridian_deg, std::move(description));
}

std::unique_ptr<const Crs> make_web_mercator(std::string description) {
    return std::make_unique<WebMercator>(std::move(description));
}

std::unique_ptr<const Crs> make_transverse_mercator(const Ellipsoid& e, const ProjectionParams& p,
                                                    std::string description) {
    return std::make_unique<TransverseMercator>(e, GeographicLib::TransverseMercator(e.a, e.f, p.k0), p,
                                                std::move(description));
}

std::unique_ptr<const Crs> make_utm(const Ellipsoid& e, int zone, bool north, double unit_m,
                                    std::string description) {
    ProjectionParams p;
    p.lon0 = 6.0 * zone - 183.0;  // GeographicLib::UTMUPS's central meridian
    p.k0 = GeographicLib::Constants::UTM_k0();
    p.false_easting = 500000.0;
    p.false_northing = north ? 0.0 : 10000000.0;
    p.unit_m = unit_m;
    return make_transverse_mercator(e, p, std::move(description));
}

std::unique_ptr<const Crs> make_ups(const Ellipsoid& e, bool north, double unit_m,
                                    std::string description) {
    ProjectionParams p;
    p.k0 = GeographicLib::Constants::UPS_k0();
    p.false_easting = p.false_northing = 2000000.0;  // UPS's, as in GeographicLib::UTMUPS
    p.unit_m = unit_m;
    return make_polar_stereographic(e, north, std::nullopt, p, std::move(description));
}

std::unique_ptr<const Crs> make_lcc_1sp(const Ellipsoid& e, const ProjectionParams& p,
                                        std::string description) {
    GeographicLib::LambertConformalConic lcc(e.a, e.f, p.lat0, p.k0);
    return std::make_unique<LambertConic>(e, std::move(lcc), p, std::move(description));
}

std::unique_ptr<const Crs> make_lcc_2sp(const Ellipsoid& e, double stdlat1, double stdlat2,
                                        const ProjectionParams& p, std::string description) {
    GeographicLib::LambertConformalConic lcc(e.a, e.f, stdlat1, stdlat2, 1.0);
    return std::make_unique<LambertConic>(e, std::move(lcc), p, std::move(description));
}

std::unique_ptr<const Crs> make_polar_stereographic(const Ellipsoid& e, bool north,
                                                    const std::optional<double>& true_scale_lat,
                                                    const ProjectionParams& p,
                                                    std::string description) {
    GeographicLib::PolarStereographic ps(e.a, e.f, true_scale_lat ? 1.0 : p.k0);
    // SetScale takes the latitude as if for the north pole.
    if (true_scale_lat) ps.SetScale(std::abs(*true_scale_lat), p.k0);
    return std::make_unique<PolarStereo>(e, std::move(ps), north, p, std::move(description));
}

}  // namespace hillshadow::sun
