// NREL SPA against the example published with it (Reda & Andreas, NREL/TP-560-34302, Table A5.1
// inputs and A5.2 results), sunrise/sunset, polar days and nights, ΔT model, input checks.
#include <gtest/gtest.h>

#include <cmath>

#include "hillshadow/error.hpp"
#include "hillshadow/sun.hpp"
#include "sun/spa.hpp"

namespace hillshadow {
namespace {

// 2003-10-17 12:30:30 at UTC-7 = 19:30:30 UTC.
constexpr double kExampleUnix = 1066419030.0;
constexpr double kExampleOffsetHours = -7.0;

SolarInput published_example() {
    SolarInput in;
    in.unix_seconds = kExampleUnix;
    in.latitude_deg = 39.742476;
    in.longitude_deg = -105.1786;
    in.elevation_m = 1830.14;
    in.pressure_mbar = 820;
    in.temperature_c = 11;
    in.delta_t_s = 67;
    return in;
}

/// |actual - published| <= half a unit in the last digit given, e.g. "50.111622" -> 5e-7.
void expect_to_published_digits(double actual, double published, int decimals, const char* what) {
    const double half_unit = 0.5 * std::pow(10.0, -decimals);
    EXPECT_LE(std::abs(actual - published), half_unit * (1 + 1e-9))
        << what << ": " << actual << " vs published " << published;
}

/// Seconds after local midnight of an instant at the example's offset.
double local_seconds_of_day(double unix_seconds) {
    const double local = unix_seconds + kExampleOffsetHours * 3600.0;
    return local - 86400.0 * std::floor(local / 86400.0);
}

SolarInput longyearbyen() {
    SolarInput in;
    in.latitude_deg = 78.2232;
    in.longitude_deg = 15.6267;
    return in;
}

TEST(SunSpa, PublishedExamplePositionAndIntermediates) {
    const SolarPosition p = solar_position(published_example());
    expect_to_published_digits(p.jd, 2452930.312847, 6, "JD");
    expect_to_published_digits(p.L_deg, 24.01826, 5, "L");
    expect_to_published_digits(p.B_deg, -0.0001011219, 10, "B");
    expect_to_published_digits(p.R_au, 0.996542, 6, "R");
    expect_to_published_digits(p.H_deg, 11.105902, 6, "H");
    expect_to_published_digits(p.dpsi_deg, -0.003998404, 9, "delta psi");
    expect_to_published_digits(p.deps_deg, 0.001666568, 9, "delta epsilon");
    expect_to_published_digits(p.eps_deg, 23.440465, 6, "epsilon");
    expect_to_published_digits(p.zenith_deg, 50.111622, 6, "zenith");
    expect_to_published_digits(p.azimuth_deg, 194.340241, 6, "azimuth");
    EXPECT_DOUBLE_EQ(p.elevation_deg, 90.0 - p.zenith_deg);
    EXPECT_EQ(p.delta_t_s, 67.0);
}

TEST(SunSpa, PublishedExampleSunriseSunsetOfTheUtDay) {
    // Appendix A.2 as published, for the UT day 2003-10-17 (0h UT = JD 2452929.5).
    const SolarInput in = published_example();
    const spa::UtDayEvents e = spa::ut_day_events(2452929.5, in.latitude_deg, in.longitude_deg, 67);
    ASSERT_EQ(e.sky, spa::UtDayEvents::Sky::Normal);
    const double day_start = kExampleUnix - std::fmod(kExampleUnix, 86400.0);
    EXPECT_NEAR(local_seconds_of_day(day_start + 86400.0 * *e.sunrise), 6 * 3600 + 12 * 60 + 43, 0.5);
    EXPECT_NEAR(local_seconds_of_day(day_start + 86400.0 * *e.sunset), 17 * 3600 + 20 * 60 + 19, 0.5);
}

TEST(SunSpa, LocalDayEventsReproduceThePublishedTimes) {
    // At UTC-7 the published sunset (00:20 UT on the 17th) is the evening of the 16th local
    // time: sun_events reports it there, and the 17th's own sunset about 1.5 minutes earlier.
    const SolarInput in = published_example();
    const SunEvents oct17 = sun_events(2003, 10, 17, kExampleOffsetHours, in);
    const SunEvents oct16 = sun_events(2003, 10, 16, kExampleOffsetHours, in);
    ASSERT_EQ(oct17.kind, SunEvents::Kind::Normal);
    ASSERT_TRUE(oct17.sunrise_unix && oct17.transit_unix && oct17.sunset_unix && oct16.sunset_unix);
    EXPECT_NEAR(local_seconds_of_day(*oct17.sunrise_unix), 6 * 3600 + 12 * 60 + 43, 0.5);
    EXPECT_NEAR(local_seconds_of_day(*oct16.sunset_unix), 17 * 3600 + 20 * 60 + 19, 0.5);
    const double earlier = local_seconds_of_day(*oct16.sunset_unix) - local_seconds_of_day(*oct17.sunset_unix);
    EXPECT_GT(earlier, 60);
    EXPECT_LT(earlier, 120);
    EXPECT_LT(*oct17.sunrise_unix, *oct17.transit_unix);
    EXPECT_LT(*oct17.transit_unix, *oct17.sunset_unix);
    EXPECT_LT(*oct17.sunset_unix - *oct17.sunrise_unix, 12 * 3600.0);  // autumn: short days
}

TEST(SunSpa, SunriseIsWhenTheCentreIsAtTheStandardAltitude) {
    // A.2 places rise and set where the geocentric centre is at -0.83337 deg; the topocentric
    // centre is lower by the parallax (8.794 arcsec). That is just below SPA's refraction
    // threshold, so the elevation there is unrefracted, and refraction (~0.6 deg) switches on
    // seconds later, as in the published algorithm.
    SolarInput place = published_example();
    place.elevation_m = 0;
    const SunEvents e = sun_events(2003, 10, 17, kExampleOffsetHours, place);
    const double topocentric_rise_altitude = spa::kRiseSetAltitudeDeg - 8.794 / 3600;
    for (double t : {*e.sunrise_unix, *e.sunset_unix}) {
        place.unix_seconds = t;
        EXPECT_NEAR(solar_position(place).elevation_deg, topocentric_rise_altitude, 0.002);
    }
    place.unix_seconds = *e.sunrise_unix + 30;
    EXPECT_NEAR(solar_position(place).elevation_deg, -0.2, 0.1);
}

TEST(SunSpa, ConvergedCorrectionsNearThePolarCircle) {
    // 70 N at the end of July: the sun sets and rises at a grazing angle around midnight. A.2's
    // single correction step is minutes off; repeated, it lands on the standard altitude.
    SolarInput place;
    place.latitude_deg = 70;
    place.longitude_deg = 15.6;
    const double day_start = 1785196800.0;  // 2026-07-28T00:00Z
    const double jd0 = spa::kUnixEpochJd + day_start / 86400.0;
    const double delta_t = delta_t_model_seconds(2026.57);
    const auto once = spa::ut_day_events(jd0, place.latitude_deg, place.longitude_deg, delta_t);
    const auto converged =
        spa::ut_day_events(jd0, place.latitude_deg, place.longitude_deg, delta_t, spa::Refinement::Converged);
    ASSERT_TRUE(once.sunrise && once.sunset && converged.sunrise && converged.sunset);
    const double topocentric_rise_altitude = spa::kRiseSetAltitudeDeg - 8.794 / 3600;
    double worst_once = 0;
    for (auto [a, b] : {std::pair{*once.sunrise, *converged.sunrise}, std::pair{*once.sunset, *converged.sunset}}) {
        place.unix_seconds = day_start + 86400.0 * b;
        EXPECT_NEAR(solar_position(place).elevation_deg, topocentric_rise_altitude, 0.001);
        worst_once = std::max(worst_once, std::abs(a - b) * 86400.0);
    }
    EXPECT_GT(worst_once, 60.0);
}

TEST(SunSpa, NoSunsetWhenTheSunOnlyGrazesTheStandardAltitude) {
    // 78.22 N, 2026-04-18 (UT day 107): A.2 tests the declination at 0h UT and expects a short
    // night, but the sun's low point stays above -0.8333 deg: there is no sunset to report.
    SolarInput place = longyearbyen();
    const auto e = spa::ut_day_events(spa::kUnixEpochJd + 1776470400.0 / 86400.0, place.latitude_deg,
                                      place.longitude_deg, 69, spa::Refinement::Converged);
    ASSERT_EQ(e.sky, spa::UtDayEvents::Sky::Normal);
    EXPECT_FALSE(e.sunrise && e.sunset);
}

TEST(SunSpa, ConvergedCorrectionsKeepThePublishedExample) {
    const SolarInput in = published_example();
    const auto once = spa::ut_day_events(2452929.5, in.latitude_deg, in.longitude_deg, 67);
    const auto converged =
        spa::ut_day_events(2452929.5, in.latitude_deg, in.longitude_deg, 67, spa::Refinement::Converged);
    EXPECT_NEAR(*converged.sunrise, *once.sunrise, 0.1 / 86400);
    EXPECT_NEAR(converged.transit, once.transit, 0.1 / 86400);
    EXPECT_NEAR(*converged.sunset, *once.sunset, 0.1 / 86400);
}

TEST(SunSpa, PolarNightAndMidnightSunAtLongyearbyen) {
    const SunEvents winter = sun_events(2026, 12, 21, 1, longyearbyen());
    EXPECT_EQ(winter.kind, SunEvents::Kind::PolarNight);
    EXPECT_FALSE(winter.sunrise_unix);
    EXPECT_FALSE(winter.sunset_unix);
    ASSERT_TRUE(winter.transit_unix);  // the sun still culminates, below the horizon

    const SunEvents summer = sun_events(2026, 6, 21, 2, longyearbyen());
    EXPECT_EQ(summer.kind, SunEvents::Kind::PolarDay);
    EXPECT_FALSE(summer.sunrise_unix);
    EXPECT_FALSE(summer.sunset_unix);
    ASSERT_TRUE(summer.transit_unix);

    SolarInput at_noon = longyearbyen();
    at_noon.unix_seconds = *summer.transit_unix;
    EXPECT_NEAR(solar_position(at_noon).elevation_deg, 90 - 78.2232 + 23.44, 0.1);

    // The last day of the polar night is one, not a polar day (noon altitude is marginal).
    EXPECT_EQ(sun_events(2026, 2, 15, 1, longyearbyen()).kind, SunEvents::Kind::PolarNight);

    const SunEvents equinox = sun_events(2026, 3, 21, 1, longyearbyen());
    EXPECT_EQ(equinox.kind, SunEvents::Kind::Normal);
    EXPECT_TRUE(equinox.sunrise_unix && equinox.sunset_unix);
}

TEST(SunSpa, PolarNightInTheSouthInJune) {
    SolarInput mcmurdo;
    mcmurdo.latitude_deg = -77.85;
    mcmurdo.longitude_deg = 166.67;
    EXPECT_EQ(sun_events(2026, 6, 21, 12, mcmurdo).kind, SunEvents::Kind::PolarNight);
    EXPECT_EQ(sun_events(2026, 12, 21, 13, mcmurdo).kind, SunEvents::Kind::PolarDay);
}

TEST(SunSpa, NoonSunIsOverheadAtTheEquatorAtTheEquinox) {
    SolarInput in;  // Gulf of Guinea, 2026-03-20 (equinox 14:46 UTC)
    const SunEvents e = sun_events(2026, 3, 20, 0, in);
    ASSERT_TRUE(e.transit_unix);
    in.unix_seconds = *e.transit_unix;
    EXPECT_GT(solar_position(in).elevation_deg, 89.5);
}

TEST(SunSpa, AzimuthIsSouthAtTransitInNorthernMidLatitudes) {
    SolarInput in;
    in.latitude_deg = 54.6872;  // Vilnius
    in.longitude_deg = 25.2797;
    for (int month : {1, 4, 7, 10}) {
        const SunEvents e = sun_events(2026, month, 15, 2, in);
        ASSERT_TRUE(e.transit_unix);
        in.unix_seconds = *e.transit_unix;
        EXPECT_NEAR(solar_position(in).azimuth_deg, 180.0, 0.01) << "month " << month;
    }
}

TEST(SunSpa, AzimuthStaysInRangeAndTurnsEastSouthWest) {
    SolarInput in = published_example();
    in.unix_seconds = 1066390000;  // 2003-10-17T11:26:40Z
    for (int step = 0; step < 48; ++step, in.unix_seconds += 1800) {
        const SolarPosition p = solar_position(in);
        EXPECT_GE(p.azimuth_deg, 0.0);
        EXPECT_LT(p.azimuth_deg, 360.0);
        EXPECT_GE(p.zenith_deg, 0.0);
        EXPECT_LE(p.zenith_deg, 180.0);
    }
    in.unix_seconds = kExampleUnix - 4 * 3600;  // 08:30 local: morning sun in the south-east
    EXPECT_GT(solar_position(in).azimuth_deg, 90.0);
    EXPECT_LT(solar_position(in).azimuth_deg, 180.0);
}

TEST(SunSpa, RefractionOnlyNearOrAboveTheHorizon) {
    SolarInput in = published_example();
    SolarInput thin = in;
    thin.pressure_mbar = 100;
    EXPECT_GT(std::abs(solar_position(in).elevation_deg - solar_position(thin).elevation_deg), 1e-4);
    in.unix_seconds = thin.unix_seconds = kExampleUnix + 9 * 3600;  // local 21:30, sun far below
    const SolarPosition night = solar_position(in);
    ASSERT_LT(night.elevation_deg, -10.0);
    EXPECT_EQ(night.elevation_deg, solar_position(thin).elevation_deg);
}

TEST(SunSpa, DeltaTModelValues) {
    EXPECT_NEAR(delta_t_model_seconds(2000.0), 63.86, 0.01);
    EXPECT_NEAR(delta_t_model_seconds(2020.0), 71.6, 0.1);
    EXPECT_NEAR(delta_t_model_seconds(1900.0), -2.79, 0.01);
    EXPECT_NEAR(delta_t_model_seconds(1950.0), 29.07, 0.01);
    EXPECT_NEAR(delta_t_model_seconds(1800.0), 13.72, 0.01);
    EXPECT_NEAR(delta_t_model_seconds(1000.0), 1574.2, 0.1);
    EXPECT_NEAR(delta_t_model_seconds(-1000.0), -20 + 32 * 28.2 * 28.2, 0.1);
    // The pieces join up to a fraction of a second at the model's own seams.
    for (double seam : {1700.0, 1800.0, 1860.0, 1900.0, 1920.0, 1941.0, 1961.0, 1986.0, 2005.0, 2050.0, 2150.0})
        EXPECT_NEAR(delta_t_model_seconds(seam - 1e-9), delta_t_model_seconds(seam), 1.0) << seam;
    EXPECT_THROW(delta_t_model_seconds(-2000.5), UsageError);
    EXPECT_THROW(delta_t_model_seconds(3001.0), UsageError);
    EXPECT_THROW(delta_t_model_seconds(NAN), UsageError);
}

TEST(SunSpa, DeltaTDefaultsToTheModel) {
    SolarInput in = published_example();
    in.delta_t_s.reset();
    const SolarPosition p = solar_position(in);
    EXPECT_NEAR(p.delta_t_s, delta_t_model_seconds(2003.0 + (289 + 19.5 / 24) / 365.0), 1e-6);
    EXPECT_NEAR(p.zenith_deg, 50.111622, 1e-4);  // 2.5 s less ΔT moves the sun by ~1e-5 deg
}

TEST(SunSpa, InputsOutOfRangeAreUsageErrors) {
    auto with = [](auto change) {
        SolarInput in = published_example();
        change(in);
        return in;
    };
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.latitude_deg = 90.5; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.latitude_deg = NAN; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.longitude_deg = -180.5; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.pressure_mbar = 0; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.pressure_mbar = 5001; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.temperature_c = -273; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.delta_t_s = 9000; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.unix_seconds = INFINITY; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.unix_seconds = 1e13; })), UsageError);
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.unix_seconds = 1.6e11; })), UsageError);  // year 7040
    // Beyond the ΔT model's years only with an explicit ΔT (year 4000 here).
    EXPECT_THROW(solar_position(with([](SolarInput& i) { i.unix_seconds = 6.4e10, i.delta_t_s.reset(); })), UsageError);
    EXPECT_NO_THROW(solar_position(with([](SolarInput& i) { i.unix_seconds = 6.4e10; })));
    EXPECT_NO_THROW(solar_position(with([](SolarInput& i) { i.latitude_deg = 90, i.longitude_deg = 180; })));
    EXPECT_NO_THROW(solar_position(with([](SolarInput& i) { i.latitude_deg = -90, i.longitude_deg = -180; })));
    try {
        solar_position(with([](SolarInput& i) { i.latitude_deg = 91; }));
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "latitude 91 is outside [-90, 90] degrees");
    }
}

TEST(SunSpa, SunEventsRejectBadDatesAndOffsets) {
    EXPECT_THROW(sun_events(2026, 2, 29, 0, longyearbyen()), UsageError);
    EXPECT_THROW(sun_events(2026, 13, 1, 0, longyearbyen()), UsageError);
    EXPECT_THROW(sun_events(2026, 6, 21, 18.5, longyearbyen()), UsageError);
    EXPECT_NO_THROW(sun_events(2028, 2, 29, -12, longyearbyen()));
}

TEST(SunSpa, EventsStayInTheirLocalDayForExtremeOffsets) {
    SolarInput kiritimati;  // UTC+14, near the date line
    kiritimati.latitude_deg = 1.87;
    kiritimati.longitude_deg = -157.4;
    const SunEvents e = sun_events(2026, 6, 21, 14, kiritimati);
    ASSERT_TRUE(e.sunrise_unix && e.transit_unix && e.sunset_unix);
    const double start = 1782000000.0 - std::fmod(1782000000.0, 86400.0) - 14 * 3600;  // 2026-06-21 00:00+14
    for (double t : {*e.sunrise_unix, *e.transit_unix, *e.sunset_unix}) {
        EXPECT_GE(t, start);
        EXPECT_LT(t, start + 86400);
    }
    EXPECT_LT(*e.sunrise_unix, *e.transit_unix);
    EXPECT_LT(*e.transit_unix, *e.sunset_unix);
}

}  // namespace
}  // namespace hillshadow
