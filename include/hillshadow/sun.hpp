// hillshadow — position of the sun, sunrise and sunset.
//
// Algorithm: the NREL Solar Position Algorithm (SPA) of I. Reda and A. Andreas, "Solar position
// algorithm for solar radiation applications", Solar Energy 76(5), 577-589 (2004), revised as
// NREL/TP-560-34302 (January 2008). Stated uncertainty +/-0.0003 deg for the years -2000..6000
// when the true ΔT is supplied. Sunrise, transit and sunset follow the report's appendix A.2.
//
// Conventions:
//  * Angles in degrees. Latitude north positive, [-90, 90]; longitude east positive,
//    [-180, 180]. Azimuth clockwise from true north, [0, 360): 90 east, 180 south.
//  * Times are UTC seconds since 1970-01-01T00:00:00Z (POSIX time, no leap seconds), fractional.
//    SPA wants UT1; the difference to UTC (under 0.9 s) is ignored.
//  * ΔT = TT - UT in seconds. When not given, delta_t_model_seconds() supplies it (Espenak & Meeus
//    polynomials, valid for the years -1999..3000).
//  * Observer elevation in metres above sea level; pressure in millibar (hPa), (0, 5000];
//    temperature in degrees Celsius, (-273, 6000]. Defaults 1013.25 mbar and 15 C: the
//    standard atmosphere, as used by SPA's refraction formula.
//  * Refraction (Bennett's formula, scaled by pressure and temperature) is added to the
//    elevation only while the sun's true (topocentric) centre is at or above
//    -(0.26667 + 0.5667) deg, i.e. while part of the refracted disc can be above the horizon,
//    as SPA does. The elevation therefore jumps by about 0.6 deg at that altitude, which is
//    where sun_events() puts sunrise and sunset.
//  * Errors: hillshadow::UsageError for values outside the stated ranges (and non-finite values).
#pragma once

#include <optional>

namespace hillshadow {

/// Where and when to compute the sun's position.
struct SolarInput {
    double unix_seconds = 0;       ///< instant, UTC seconds since 1970-01-01T00:00:00Z
    double latitude_deg = 0;       ///< [-90, 90], north positive
    double longitude_deg = 0;      ///< [-180, 180], east positive
    double elevation_m = 0;        ///< observer height above sea level, metres (>= -6500000)
    double pressure_mbar = 1013.25;  ///< local air pressure, (0, 5000] mbar
    double temperature_c = 15;     ///< local air temperature, (-273, 6000] C
    std::optional<double> delta_t_s;  ///< TT - UT in seconds, |ΔT| <= 8000; model value when empty
};

/// The sun as seen by the observer, plus the intermediate quantities of SPA (for checking).
struct SolarPosition {
    double zenith_deg = 0;     ///< topocentric zenith angle, refraction included, [0, 180]
    double azimuth_deg = 0;    ///< topocentric azimuth, clockwise from north, [0, 360)
    double elevation_deg = 0;  ///< 90 - zenith_deg, refraction included
    double jd = 0;             ///< Julian day (UT)
    double L_deg = 0;          ///< Earth heliocentric longitude, [0, 360)
    double B_deg = 0;          ///< Earth heliocentric latitude
    double R_au = 0;           ///< Earth-sun distance, astronomical units
    double H_deg = 0;          ///< observer local hour angle (geocentric), [0, 360)
    double dpsi_deg = 0;       ///< nutation in longitude Δψ
    double deps_deg = 0;       ///< nutation in obliquity Δε
    double eps_deg = 0;        ///< true obliquity of the ecliptic ε
    double delta_t_s = 0;      ///< the ΔT that was used, seconds
};

/// Topocentric position of the sun's centre at input.unix_seconds.
/// @exception UsageError for a latitude, longitude, pressure, temperature, elevation or ΔT out of
///            range, for an instant outside the years -2000..6000, or for an instant outside
///            -1999..3000 when ΔT is not given.
SolarPosition solar_position(const SolarInput& input);

/// ΔT = TT - UT in seconds for a decimal year (2000.0 = 2000-01-01, 2000.5 = mid-year), from the
/// polynomial expressions of F. Espenak and J. Meeus, "Five Millennium Canon of Solar Eclipses:
/// -1999 to +3000" (NASA/TP-2006-214141), as published on NASA's eclipse web site. Predictions
/// after about 2020 are extrapolations (2020.0 gives 71.6 s against the observed 69.4 s).
/// @exception UsageError when decimal_year is outside [-1999, 3001).
double delta_t_model_seconds(double decimal_year);

/// Sunrise, transit (the sun crosses the meridian) and sunset of one local calendar day.
struct SunEvents {
    enum class Kind {
        Normal,      ///< the sun rises and/or sets during the day
        PolarDay,    ///< the sun stays above the horizon all day: no sunrise, no sunset
        PolarNight,  ///< the sun stays below the horizon all day: no sunrise, no sunset
    };
    Kind kind = Kind::Normal;
    std::optional<double> sunrise_unix;  ///< UTC seconds; empty when it falls on another day
    std::optional<double> transit_unix;  ///< UTC seconds; also given on polar days and nights
    std::optional<double> sunset_unix;   ///< UTC seconds; empty when it falls on another day
};

/// Sunrise, transit and sunset during the local calendar day year-month-day, i.e. in
/// [00:00, 24:00) at UTC offset utc_offset_hours ([-18, 18]), at place's latitude and longitude
/// (place.unix_seconds, elevation, pressure and temperature are not used: rise and set are when
/// the sun's geocentric centre is at -(0.26667 + 0.5667) deg, SPA's semidiameter and standard
/// refraction; ΔT is place.delta_t_s or the model's).
/// Method: SPA appendix A.2 for each UT day that overlaps the local day, keeping the events that
/// fall inside it. A.2's correction steps are repeated until they converge: the published single
/// step is within a second of the converged one at mid-latitudes (0.03 s on the published
/// example) but minutes off near the polar circles. Notes:
///  * A.2 reports the events of a UT day. The published example (UTC-7) lists sunset 17:20:19
///    for 2003-10-17; that sunset is at 00:20 UT on the 17th, i.e. on the evening of the 16th
///    local time, and is reported by sun_events(2003, 10, 16, -7, ...). The 17th's own sunset is
///    at 17:18:52.
///  * An event is empty when it does not happen during that local day: the day of the first
///    sunset after a polar day has no sunrise (the sun rises again after midnight), and a transit
///    within seconds of midnight can fall on the neighbouring day.
///  * Where the sun only grazes the standard altitude (its low point just above it, the day
///    before a polar day), A.2 predicts a crossing that is not there; it is not reported.
///  * Kind is PolarDay / PolarNight when there is neither sunrise nor sunset. A.2 decides it from
///    the declination at 0h UT, so the first or last such day of a season can be off by one;
///    when A.2 expected events that did not happen, the sun's altitude at transit decides.
/// @exception UsageError for an invalid date, an offset out of range, or a place out of range.
SunEvents sun_events(int year, int month, int day, double utc_offset_hours, const SolarInput& place);

}  // namespace hillshadow
