// Internal steps of the NREL Solar Position Algorithm shared by the solar position (spa.cpp) and
// sunrise/sunset (sunrise.cpp). Section numbers refer to Reda & Andreas, NREL/TP-560-34302
// (revised 2008). Angles in degrees unless a name says otherwise.
#pragma once

#include <numbers>
#include <optional>

#include "hillshadow/sun.hpp"

namespace hillshadow::spa {

constexpr double kSunRadiusDeg = 0.26667;          // apparent semidiameter of the sun
constexpr double kStandardRefractionDeg = 0.5667;  // refraction at the horizon, standard atmosphere
constexpr double kUnixEpochJd = 2440587.5;         // Julian day of 1970-01-01T00:00:00Z
constexpr double kJ2000Jd = 2451545.0;             // Julian day of 2000-01-01T12:00:00 TT
// Geocentric altitude of the sun's centre at rise and set: semidiameter plus standard refraction.
constexpr double kRiseSetAltitudeDeg = -(kSunRadiusDeg + kStandardRefractionDeg);

constexpr double rad(double deg) { return deg * (std::numbers::pi / 180.0); }
constexpr double deg(double rad) { return rad * (180.0 / std::numbers::pi); }

/// Geocentric quantities of sections 3.1-3.10 for one instant.
struct GeocentricSun {
    double jd = 0;        ///< Julian day, UT
    double L = 0;         ///< Earth heliocentric longitude, [0, 360)
    double B = 0;         ///< Earth heliocentric latitude
    double R = 0;         ///< Earth radius vector, AU
    double dpsi = 0;      ///< nutation in longitude
    double deps = 0;      ///< nutation in obliquity
    double eps = 0;       ///< true obliquity of the ecliptic
    double nu = 0;        ///< apparent sidereal time at Greenwich, [0, 360)
    double alpha = 0;     ///< geocentric right ascension, [0, 360)
    double delta = 0;     ///< geocentric declination
};

/// Sections 3.1-3.10 at Julian day jd (UT) with ΔT = TT - UT in seconds.
GeocentricSun geocentric_sun(double jd, double delta_t_s);

/// Reduce an angle to [0, 360).
double wrap_360(double deg);

/// Reduce an angle to [-180, 180).
double wrap_180(double deg);

/// Rise, transit and set of one UT day by appendix A.2, as fractions of that day (the method
/// starts from guesses m0, m1, m2 limited to [0, 1), so each event belongs to the UT day; the
/// corrections can move it slightly outside).
struct UtDayEvents {
    enum class Sky { Normal, PolarDay, PolarNight } sky = Sky::Normal;  ///< A.2.4's verdict
    double transit = 0;              ///< fraction of the UT day (also on polar days and nights)
    std::optional<double> sunrise;   ///< fraction of the UT day; empty unless sky == Normal
    std::optional<double> sunset;    ///< (and, when Converged, unless the iteration converged)
};

/// How A.2's correction step for rise and set (A.2.12, A.2.13) is applied: once, as published,
/// or repeated until it converges (Newton's method on the same interpolated ephemeris).
enum class Refinement { AsPublished, Converged };

/// Appendix A.2 for the UT day starting at Julian day jd0 (0h UT).
UtDayEvents ut_day_events(double jd0, double latitude_deg, double longitude_deg, double delta_t_s,
                          Refinement refinement = Refinement::AsPublished);

/// UsageError unless latitude, longitude, elevation, pressure, temperature and ΔT (when given)
/// are in the ranges documented in hillshadow/sun.hpp.
void validate_place(const SolarInput& in);

/// Decimal year of an instant: the calendar year plus the elapsed fraction of it (UTC).
double decimal_year(double unix_seconds);

}  // namespace hillshadow::spa
