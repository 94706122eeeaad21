// Solar position by the NREL Solar Position Algorithm: I. Reda and A. Andreas, "Solar position
// algorithm for solar radiation applications", Solar Energy 76(5), 577-589 (2004); NREL/TP-560-34302,
// revised January 2008. Comments "3.x" name the report's sections; each step states its formula.
#include "sun/spa.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "hillshadow/error.hpp"
#include "hillshadow/sun.hpp"
#include "sun/spa_tables.hpp"

namespace hillshadow::spa {
namespace {

/// 3.2: one of L, B, R: sum over series i of (sum_j A cos(B + C * JME)) * JME^i, divided by 1e8.
template <std::size_t N>
double earth_series(const std::array<std::span<const PeriodicTerm>, N>& series, double jme) {
    double total = 0, power = 1;
    for (const auto& terms : series) {
        double sum = 0;
        for (const PeriodicTerm& t : terms) sum += t.a * std::cos(t.b + t.c * jme);
        total += sum * power;
        power *= jme;
    }
    return total / 1e8;
}

/// a0 + a1 x + a2 x^2 + a3 x^3.
double cubic(double a0, double a1, double a2, double a3, double x) { return ((a3 * x + a2) * x + a1) * x + a0; }

struct Nutation {
    double dpsi, deps;  // degrees
};

/// 3.4: nutation in longitude and obliquity from the 63 IAU 1980 terms. The five fundamental
/// arguments (mean elongation of the moon, mean anomalies of sun and moon, moon's argument of
/// latitude, longitude of the moon's ascending node) are cubics in JCE, in degrees.
Nutation nutation(double jce) {
    const double x[5] = {
        cubic(297.85036, 445267.111480, -0.0019142, 1.0 / 189474.0, jce),
        cubic(357.52772, 35999.050340, -0.0001603, -1.0 / 300000.0, jce),
        cubic(134.96298, 477198.867398, 0.0086972, 1.0 / 56250.0, jce),
        cubic(93.27191, 483202.017538, -0.0036825, 1.0 / 327270.0, jce),
        cubic(125.04452, -1934.136261, 0.0020708, 1.0 / 450000.0, jce),
    };
    double psi = 0, eps = 0;
    for (const NutationTerm& t : kNutationTerms) {
        double arg = 0;
        for (int j = 0; j < 5; ++j) arg += x[j] * t.y[j];
        psi += (t.a + t.b * jce) * std::sin(rad(arg));
        eps += (t.c + t.d * jce) * std::cos(rad(arg));
    }
    // Coefficients are in 0.0001 arcsecond: 36 000 000 of them make a degree.
    return {psi / 36e6, eps / 36e6};
}

/// 3.5.1: mean obliquity of the ecliptic in arcseconds (Laskar's polynomial, U = JME / 10).
double mean_obliquity_arcsec(double jme) {
    constexpr double k[] = {84381.448, -4680.93, -1.55, 1999.25, -51.38, -249.67,
                            -39.05,    7.12,     27.87, 5.79,    2.45};
    const double u = jme / 10.0;
    double sum = 0;
    for (int i = 10; i >= 0; --i) sum = sum * u + k[i];
    return sum;
}

/// 3.8.1: mean sidereal time at Greenwich, degrees (not yet reduced).
double mean_sidereal_time(double jd, double jc) {
    return 280.46061837 + 360.98564736629 * (jd - kJ2000Jd) + jc * jc * (0.000387933 - jc / 38710000.0);
}

}  // namespace

double wrap_360(double d) {
    double r = std::fmod(d, 360.0);
    if (r < 0) r += 360.0;
    return r >= 360.0 ? 0.0 : r;  // -1e-17 + 360 rounds to 360
}

double wrap_180(double d) { return wrap_360(d + 180.0) - 180.0; }

GeocentricSun geocentric_sun(double jd, double delta_t_s) {
    GeocentricSun g;
    g.jd = jd;
    // 3.1: Julian ephemeris day, centuries and millennia from J2000.0.
    const double jde = jd + delta_t_s / 86400.0;
    const double jc = (jd - kJ2000Jd) / 36525.0;
    const double jce = (jde - kJ2000Jd) / 36525.0;
    const double jme = jce / 10.0;

    // 3.2: Earth heliocentric longitude, latitude (rad -> deg) and radius vector (AU).
    g.L = wrap_360(deg(earth_series(kEarthLongitudeSeries, jme)));
    g.B = deg(earth_series(kEarthLatitudeSeries, jme));
    g.R = earth_series(kEarthRadiusSeries, jme);

    // 3.3: geocentric longitude and latitude: the sun seen from the earth is opposite.
    const double theta = wrap_360(g.L + 180.0);
    const double beta = -g.B;

    // 3.4, 3.5: nutation and the true obliquity of the ecliptic.
    const Nutation n = nutation(jce);
    g.dpsi = n.dpsi;
    g.deps = n.deps;
    g.eps = mean_obliquity_arcsec(jme) / 3600.0 + g.deps;

    // 3.6, 3.7: aberration (-20.4898 arcsec / R) and the apparent sun longitude.
    const double lambda = theta + g.dpsi - 20.4898 / (3600.0 * g.R);

    // 3.8: apparent sidereal time at Greenwich = mean + equation of the equinoxes.
    g.nu = wrap_360(mean_sidereal_time(jd, jc)) + g.dpsi * std::cos(rad(g.eps));

    // 3.9, 3.10: ecliptic -> equatorial.
    const double sl = std::sin(rad(lambda)), ce = std::cos(rad(g.eps)), se = std::sin(rad(g.eps));
    g.alpha = wrap_360(deg(std::atan2(sl * ce - std::tan(rad(beta)) * se, std::cos(rad(lambda)))));
    g.delta = deg(std::asin(std::sin(rad(beta)) * ce + std::cos(rad(beta)) * se * sl));
    return g;
}

namespace {

struct Topocentric {
    double delta;   // topocentric declination
    double hour;    // topocentric local hour angle
};

/// 3.12, 3.13: parallax. The observer sits on the reference ellipsoid (flattening ratio
/// b/a = 0.99664719, equatorial radius 6378140 m) raised by elevation_m; the sun's equatorial
/// horizontal parallax is 8.794 arcsec / R.
Topocentric apply_parallax(const GeocentricSun& g, double hour_deg, double lat_deg, double elevation_m) {
    const double xi = rad(8.794 / (3600.0 * g.R));
    const double phi = rad(lat_deg);
    const double u = std::atan(0.99664719 * std::tan(phi));
    const double x = std::cos(u) + elevation_m / 6378140.0 * std::cos(phi);
    const double y = 0.99664719 * std::sin(u) + elevation_m / 6378140.0 * std::sin(phi);
    const double h = rad(hour_deg), d = rad(g.delta);
    const double denom = std::cos(d) - x * std::sin(xi) * std::cos(h);
    const double dalpha = std::atan2(-x * std::sin(xi) * std::sin(h), denom);
    const double delta_prime = std::atan2((std::sin(d) - y * std::sin(xi)) * std::cos(dalpha), denom);
    return {deg(delta_prime), hour_deg - deg(dalpha)};
}

/// 3.14.2: refraction in degrees for a true elevation e0 (Bennett 1982, scaled for air density).
double refraction(double e0, double pressure_mbar, double temperature_c) {
    return pressure_mbar / 1010.0 * 283.0 / (273.0 + temperature_c) * 1.02 /
           (60.0 * std::tan(rad(e0 + 10.3 / (e0 + 5.11))));
}

void require(bool ok, const std::string& what) {
    if (!ok) throw UsageError(what);
}

std::string str(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

}  // namespace

void validate_place(const SolarInput& in) {
    require(std::isfinite(in.latitude_deg) && std::abs(in.latitude_deg) <= 90,
            "latitude " + str(in.latitude_deg) + " is outside [-90, 90] degrees");
    require(std::isfinite(in.longitude_deg) && std::abs(in.longitude_deg) <= 180,
            "longitude " + str(in.longitude_deg) + " is outside [-180, 180] degrees");
    require(std::isfinite(in.elevation_m) && in.elevation_m >= -6500000,
            "observer elevation " + str(in.elevation_m) + " m is below -6500000 m");
    require(std::isfinite(in.pressure_mbar) && in.pressure_mbar > 0 && in.pressure_mbar <= 5000,
            "air pressure " + str(in.pressure_mbar) + " mbar is outside (0, 5000]");
    require(std::isfinite(in.temperature_c) && in.temperature_c > -273 && in.temperature_c <= 6000,
            "air temperature " + str(in.temperature_c) + " C is outside (-273, 6000]");
    if (in.delta_t_s)
        require(std::isfinite(*in.delta_t_s) && std::abs(*in.delta_t_s) <= 8000,
                "delta T " + str(*in.delta_t_s) + " s is outside [-8000, 8000]");
}

}  // namespace hillshadow::spa

namespace hillshadow {

SolarPosition solar_position(const SolarInput& in) {
    using namespace spa;
    validate_place(in);
    // 2e11 s is beyond the year 6000 on both sides: checked first so that the calendar is safe.
    const bool finite = std::isfinite(in.unix_seconds) && std::abs(in.unix_seconds) < 2e11;
    const double year = finite ? decimal_year(in.unix_seconds) : 0.0;
    if (!finite || year < -2000 || year >= 6001)
        throw UsageError("the time is outside the years -2000..6000 covered by the solar position algorithm");
    const double delta_t = in.delta_t_s ? *in.delta_t_s : delta_t_model_seconds(year);

    const GeocentricSun g = geocentric_sun(kUnixEpochJd + in.unix_seconds / 86400.0, delta_t);
    // 3.11: observer local hour angle (longitude east positive).
    const double hour = wrap_360(g.nu + in.longitude_deg - g.alpha);
    const Topocentric t = apply_parallax(g, hour, in.latitude_deg, in.elevation_m);

    // 3.14: elevation without, then with refraction; SPA applies refraction only while the
    // refracted upper limb can still be above the horizon.
    const double phi = rad(in.latitude_deg), dt = rad(t.delta), ht = rad(t.hour);
    const double e0 = deg(std::asin(std::sin(phi) * std::sin(dt) + std::cos(phi) * std::cos(dt) * std::cos(ht)));
    const bool visible = e0 >= kRiseSetAltitudeDeg;
    const double e = e0 + (visible ? refraction(e0, in.pressure_mbar, in.temperature_c) : 0.0);

    // 3.15: astronomers' azimuth (from south, westward), turned to navigators' (from north, eastward).
    const double gamma = deg(std::atan2(std::sin(ht), std::cos(ht) * std::sin(phi) - std::tan(dt) * std::cos(phi)));

    SolarPosition p;
    p.elevation_deg = e;
    p.zenith_deg = 90.0 - e;
    p.azimuth_deg = wrap_360(gamma + 180.0);
    p.jd = g.jd;
    p.L_deg = g.L;
    p.B_deg = g.B;
    p.R_au = g.R;
    p.H_deg = hour;
    p.dpsi_deg = g.dpsi;
    p.deps_deg = g.deps;
    p.eps_deg = g.eps;
    p.delta_t_s = delta_t;
    return p;
}

}  // namespace hillshadow
