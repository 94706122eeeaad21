// Sunrise, sun transit and sunset by appendix A.2 of Reda & Andreas, NREL/TP-560-34302 (revised
// 2008), itself Meeus' "Astronomical Algorithms" chapter 15: interpolate the geocentric right
// ascension and declination of three consecutive days at 0h TT, guess the event from the hour
// angle of the standard altitude, then correct the guess. The report corrects once; sun_events()
// repeats the correction until it converges (see converged()).
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "hillshadow/error.hpp"
#include "hillshadow/sun.hpp"
#include "sun/spa.hpp"

namespace hillshadow::spa {
namespace {

// Sidereal degrees per solar day (A.2.6).
constexpr double kSiderealDegPerDay = 360.985647;

double fraction(double x) { return x - std::floor(x); }

/// A.2.8: Bessel-style quadratic through the values of day -1, 0, +1 evaluated at n days after
/// day 0. The report limits a jump of more than 2 (degrees) to [0, 1); for right ascension,
/// which wraps at 360, the differences are reduced to [-180, 180) instead, which is what that
/// rule is for and also correct when the wrap falls between the days.
double interpolate(double before, double today, double after, double n, bool wraps) {
    double a = today - before, b = after - today;
    if (wraps) {
        a = wrap_180(a);
        b = wrap_180(b);
    }
    return today + n * (a + b + (b - a) * n) / 2.0;
}

struct Sample {
    double alpha, delta;  // interpolated geocentric right ascension and declination
    double hour;          // local hour angle, [-180, 180)
    double altitude;      // geocentric altitude of the sun's centre
};

/// A.2.6-A.2.10 at fraction m of the UT day.
Sample sample(const GeocentricSun (&g)[3], double m, double nu, double lat_deg, double lon_deg, double delta_t_s) {
    const double n = m + delta_t_s / 86400.0;  // the tabulated positions are at 0h TT
    Sample s;
    s.alpha = interpolate(g[0].alpha, g[1].alpha, g[2].alpha, n, true);
    s.delta = interpolate(g[0].delta, g[1].delta, g[2].delta, n, false);
    s.hour = wrap_180(nu + kSiderealDegPerDay * m + lon_deg - s.alpha);
    const double phi = rad(lat_deg), d = rad(s.delta);
    s.altitude = deg(std::asin(std::sin(phi) * std::sin(d) + std::cos(phi) * std::cos(d) * std::cos(rad(s.hour))));
    return s;
}

/// A.2.12, A.2.13: one Newton step from guess m towards the standard altitude.
double corrected_rise_or_set(const Sample& s, double m, double lat_deg) {
    return m + (s.altitude - kRiseSetAltitudeDeg) /
                   (360.0 * std::cos(rad(s.delta)) * std::cos(rad(lat_deg)) * std::sin(rad(s.hour)));
}

/// A.2.11: transit where the local hour angle is zero, from guess m.
double corrected_transit(const Sample& s, double m) { return m - s.hour / 360.0; }

/// The context of one UT day that every sample needs.
struct Day {
    const GeocentricSun (&g)[3];
    double nu, lat_deg, lon_deg, delta_t_s;
    Sample at(double m) const { return sample(g, m, nu, lat_deg, lon_deg, delta_t_s); }
};

/// Newton's method on the A.2 correction step from the published single-step result, to 1e-7 day
/// (9 ms). The published single step is within a second of the result at mid-latitudes but can
/// be minutes off where the sun meets the horizon at a grazing angle (near the polar circles).
/// Empty when it does not converge, or converges to the other crossing (a sunrise must be east
/// of the meridian): then there is no crossing near the guess, e.g. on the last days before a
/// polar day, when the sun's low point stays just above the standard altitude.
template <class Step>
std::optional<double> converged(double once, bool rising, const Day& day, Step step) {
    double m = once;
    for (int i = 0; i < 30; ++i) {
        const double next = step(m);
        if (!std::isfinite(next) || std::abs(next - once) > 0.25) return std::nullopt;
        if (std::abs(next - m) < 1e-7) {
            if ((day.at(next).hour < 0) != rising) return std::nullopt;
            return next;
        }
        m = next;
    }
    return std::nullopt;
}

}  // namespace

UtDayEvents ut_day_events(double jd0, double lat_deg, double lon_deg, double delta_t_s, Refinement refinement) {
    // A.2.1, A.2.2: sidereal time at 0h UT, positions at 0h TT (ΔT = 0) of the day before, the
    // day and the day after.
    const GeocentricSun g[3] = {geocentric_sun(jd0 - 1, 0), geocentric_sun(jd0, 0), geocentric_sun(jd0 + 1, 0)};
    const double nu = g[1].nu;

    UtDayEvents out;
    // A.2.3: approximate transit.
    const double m0 = fraction((g[1].alpha - lon_deg - nu) / 360.0);
    // A.2.4: hour angle of the standard altitude. |cos H0| > 1 means the sun does not reach it:
    // compare numerator and denominator rather than divide, so the poles need no special case.
    const double phi = rad(lat_deg), d0 = rad(g[1].delta);
    const double num = std::sin(rad(kRiseSetAltitudeDeg)) - std::sin(phi) * std::sin(d0);
    const double den = std::cos(phi) * std::cos(d0);
    if (num < -den || (den <= 0 && num <= 0)) out.sky = UtDayEvents::Sky::PolarDay;
    else if (num > den || den <= 0) out.sky = UtDayEvents::Sky::PolarNight;

    // A.2.11: transit, once as published; repeating it only moves it by milliseconds.
    const Day day{g, nu, lat_deg, lon_deg, delta_t_s};
    out.transit = corrected_transit(day.at(m0), m0);
    if (out.sky != UtDayEvents::Sky::Normal) return out;

    // A.2.5: first guesses of rise and set within the UT day; A.2.12, A.2.13: their corrections.
    const double h0 = deg(std::acos(num / den));
    const auto step = [&](double m) { return corrected_rise_or_set(day.at(m), m, lat_deg); };
    const double rise = step(fraction(m0 - h0 / 360.0)), set = step(fraction(m0 + h0 / 360.0));
    if (refinement == Refinement::AsPublished) {
        out.sunrise = rise;
        out.sunset = set;
    } else {
        out.sunrise = converged(rise, true, day, step);
        out.sunset = converged(set, false, day, step);
    }
    return out;
}

}  // namespace hillshadow::spa

namespace hillshadow {
namespace {

using std::chrono::days;
using std::chrono::sys_days;

double unix_of(sys_days day) { return 86400.0 * static_cast<double>(day.time_since_epoch().count()); }

/// Geocentric altitude of the sun's centre at an instant.
double geocentric_altitude(double unix_seconds, double lat_deg, double lon_deg, double delta_t_s) {
    const spa::GeocentricSun g = spa::geocentric_sun(spa::kUnixEpochJd + unix_seconds / 86400.0, delta_t_s);
    const double phi = spa::rad(lat_deg), d = spa::rad(g.delta), h = spa::rad(g.nu + lon_deg - g.alpha);
    return spa::deg(std::asin(std::sin(phi) * std::sin(d) + std::cos(phi) * std::cos(d) * std::cos(h)));
}

/// Kind of a local day without sunrise or sunset: A.2's verdict for the UT day holding local noon
/// (it tests the declination at 0h UT, so it can be a day early or late at the season's edge,
/// and it is kept so that the kind agrees with the events A.2 produced). When A.2 found events for
/// that UT day but none fell in the local day, the sun's altitude at transit decides.
SunEvents::Kind polar_kind(spa::UtDayEvents::Sky sky, const SunEvents& ev, double start, const SolarInput& place,
                           double delta_t) {
    if (sky == spa::UtDayEvents::Sky::PolarDay) return SunEvents::Kind::PolarDay;
    if (sky == spa::UtDayEvents::Sky::PolarNight) return SunEvents::Kind::PolarNight;
    const double probe = ev.transit_unix.value_or(start + 43200.0);
    const double altitude = geocentric_altitude(probe, place.latitude_deg, place.longitude_deg, delta_t);
    return altitude > spa::kRiseSetAltitudeDeg ? SunEvents::Kind::PolarDay : SunEvents::Kind::PolarNight;
}

/// Keep t in slot if it falls in [start, end) and is the earliest such event.
void keep_earliest_in(double start, double end, std::optional<double>& slot, double t) {
    if (t >= start && t < end && (!slot || t < *slot)) slot = t;
}

sys_days checked_date(int year, int month, int day) {
    const std::chrono::year_month_day ymd{std::chrono::year{year}, std::chrono::month(static_cast<unsigned>(month)),
                                          std::chrono::day(static_cast<unsigned>(day))};
    if (month < 1 || month > 12 || day < 1 || day > 31 || !ymd.ok() || year < -2000 || year > 6000)
        throw UsageError("no such date " + std::to_string(year) + "-" + std::to_string(month) + "-" +
                         std::to_string(day) + " (years -2000..6000)");
    return sys_days{ymd};
}

}  // namespace

SunEvents sun_events(int year, int month, int day, double utc_offset_hours, const SolarInput& place) {
    spa::validate_place(place);
    if (!std::isfinite(utc_offset_hours) || std::abs(utc_offset_hours) > 18)
        throw UsageError("UTC offset " + std::to_string(utc_offset_hours) + " h is outside [-18, 18] hours");
    const sys_days date = checked_date(year, month, day);
    const double start = unix_of(date) - utc_offset_hours * 3600.0;
    const double end = start + 86400.0;
    const double delta_t = place.delta_t_s ? *place.delta_t_s
                                           : delta_t_model_seconds(spa::decimal_year(start + 43200.0));

    // The local day overlaps at most three UT days (offsets up to 18 h); A.2 gives each UT day's
    // events, and each one is kept if it happens within the local day.
    SunEvents ev;
    std::optional<spa::UtDayEvents::Sky> sky_at_noon;
    for (int k = -1; k <= 1; ++k) {
        const double day_start = unix_of(date + days{k});
        const spa::UtDayEvents ut = spa::ut_day_events(spa::kUnixEpochJd + day_start / 86400.0, place.latitude_deg,
                                                       place.longitude_deg, delta_t, spa::Refinement::Converged);
        if (start + 43200.0 >= day_start && start + 43200.0 < day_start + 86400.0) sky_at_noon = ut.sky;
        keep_earliest_in(start, end, ev.transit_unix, day_start + 86400.0 * ut.transit);
        if (ut.sky != spa::UtDayEvents::Sky::Normal) continue;
        if (ut.sunrise) keep_earliest_in(start, end, ev.sunrise_unix, day_start + 86400.0 * *ut.sunrise);
        if (ut.sunset) keep_earliest_in(start, end, ev.sunset_unix, day_start + 86400.0 * *ut.sunset);
    }
    if (!ev.sunrise_unix && !ev.sunset_unix)
        ev.kind = polar_kind(sky_at_noon.value_or(spa::UtDayEvents::Sky::Normal), ev, start, place, delta_t);
    return ev;
}

}  // namespace hillshadow
