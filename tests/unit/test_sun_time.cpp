// --time / --tz parsing, ISO 8601 printing and zone offsets. Expected instants were computed
// independently (POSIX time of the stated UTC wall clock).
#include <gtest/gtest.h>

#include <string>

#include "hillshadow/error.hpp"
#include "hillshadow/time.hpp"

namespace hillshadow {
namespace {

constexpr double k20260621T0830Z = 1782030600.0;

std::string usage_error_of(const std::string& text, const std::string& tz = "") {
    try {
        parse_time(text, tz);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SunTime, UtcAndExplicitOffsets) {
    const Instant z = parse_time("2026-06-21T08:30Z");
    EXPECT_EQ(z.unix_seconds, k20260621T0830Z);
    EXPECT_EQ(z.utc_offset_minutes, 0);
    EXPECT_EQ(z.zone, "");
    EXPECT_EQ(parse_time("2026-06-21t08:30z").unix_seconds, k20260621T0830Z);
    EXPECT_EQ(parse_time("2026-06-21T11:30+03:00").unix_seconds, k20260621T0830Z);
    EXPECT_EQ(parse_time("2026-06-21T11:30+0300").utc_offset_minutes, 180);
    EXPECT_EQ(parse_time("2026-06-21T03:30-05:00").unix_seconds, k20260621T0830Z);
    EXPECT_EQ(parse_time("2026-06-21T03:30-0500").utc_offset_minutes, -300);
    EXPECT_EQ(parse_time("2026-06-21T14:15+05:45").unix_seconds, k20260621T0830Z);  // Nepal
    EXPECT_EQ(parse_time("2026-06-21T08:30:15Z").unix_seconds, k20260621T0830Z + 15);
}

TEST(SunTime, FractionalSeconds) {
    EXPECT_DOUBLE_EQ(parse_time("2026-06-21T08:30:15.25Z").unix_seconds, k20260621T0830Z + 15.25);
    EXPECT_DOUBLE_EQ(parse_time("2026-06-21T08:30:15,5+00:00").unix_seconds, k20260621T0830Z + 15.5);
    EXPECT_NEAR(parse_time("2026-06-21T08:30:59.999999Z").unix_seconds, k20260621T0830Z + 59.999999, 1e-6);
}

TEST(SunTime, LocalTimeInAZone) {
    const Instant summer = parse_time("2026-06-21T11:30", "Europe/Vilnius");
    EXPECT_EQ(summer.unix_seconds, k20260621T0830Z);
    EXPECT_EQ(summer.utc_offset_minutes, 180);
    EXPECT_EQ(summer.zone, "Europe/Vilnius");
    const Instant winter = parse_time("2026-01-15T12:00:30.5", "Europe/Vilnius");
    EXPECT_EQ(winter.utc_offset_minutes, 120);
    EXPECT_EQ(format_iso(winter.unix_seconds, 0), "2026-01-15T10:00:31+00:00");
    EXPECT_EQ(parse_time("2026-06-21T04:30", "America/New_York").unix_seconds, k20260621T0830Z);
    EXPECT_EQ(parse_time("2026-06-21T08:30", "UTC").unix_seconds, k20260621T0830Z);
}

TEST(SunTime, AnOffsetFixesTheInstantWhateverTheZone) {
    const Instant both = parse_time("2026-06-21T11:30+03:00", "Europe/Vilnius");
    EXPECT_EQ(both.unix_seconds, k20260621T0830Z);
    EXPECT_EQ(both.zone, "Europe/Vilnius");
    // UTC stamps (measured series) with a zone elsewhere: the same instant, the zone's clock.
    const Instant utc = parse_time("2026-06-21T08:30Z", "Europe/Vilnius");
    EXPECT_EQ(utc.unix_seconds, k20260621T0830Z);
    EXPECT_EQ(utc.utc_offset_minutes, 180);
    const Instant la = parse_time("2026-06-21T10:00:00Z", "America/Los_Angeles");
    EXPECT_EQ(la.unix_seconds, k20260621T0830Z + 5400.0);
    EXPECT_EQ(la.utc_offset_minutes, -420);
    EXPECT_EQ(format_iso(la.unix_seconds, la.utc_offset_minutes), "2026-06-21T03:00:00-07:00");
    // An offset picks one of the two readings of a repeated hour.
    EXPECT_EQ(parse_time("2026-10-25T03:30+03:00", "Europe/Vilnius").unix_seconds, 1792888200.0);
    EXPECT_EQ(parse_time("2026-10-25T03:30+02:00", "Europe/Vilnius").unix_seconds, 1792891800.0);
}

TEST(SunTime, DaylightSavingGapIsAnError) {
    // Europe/Vilnius springs forward at 03:00 local (01:00 UTC) to 04:00.
    EXPECT_EQ(usage_error_of("2026-03-29T03:30", "Europe/Vilnius"),
              "--time 2026-03-29T03:30 does not exist in Europe/Vilnius (clocks skip it): did you mean "
              "2026-03-29T03:30+02:00 (= 04:30+03:00) or 2026-03-29T03:30+03:00 (= 02:30+02:00)?");
    EXPECT_EQ(usage_error_of("2026-03-08T02:30:10", "America/New_York"),
              "--time 2026-03-08T02:30:10 does not exist in America/New_York (clocks skip it): did you mean "
              "2026-03-08T02:30:10-05:00 (= 03:30:10-04:00) or 2026-03-08T02:30:10-04:00 (= 01:30:10-05:00)?");
    // Each suggestion is a valid --time that names the instant it describes.
    EXPECT_EQ(parse_time("2026-03-29T03:30+02:00").unix_seconds, 1774747800.0);
    EXPECT_EQ(parse_time("2026-03-29T04:30", "Europe/Vilnius").unix_seconds, 1774747800.0);
    EXPECT_EQ(parse_time("2026-03-29T02:30", "Europe/Vilnius").unix_seconds, 1774744200.0);
}

TEST(SunTime, DaylightSavingOverlapIsAnError) {
    EXPECT_EQ(usage_error_of("2026-10-25T03:30", "Europe/Vilnius"),
              "--time 2026-10-25T03:30 is ambiguous in Europe/Vilnius: 2026-10-25T03:30+03:00 or "
              "2026-10-25T03:30+02:00");
    EXPECT_EQ(usage_error_of("2026-11-01T01:30", "America/New_York"),
              "--time 2026-11-01T01:30 is ambiguous in America/New_York: 2026-11-01T01:30-04:00 or "
              "2026-11-01T01:30-05:00");
    EXPECT_EQ(parse_time("2026-11-01T01:30-05:00", "America/New_York").unix_seconds, 1793514600.0);
}

TEST(SunTime, MissingOffsetUnknownZoneAndGarbage) {
    EXPECT_EQ(usage_error_of("2026-06-21T08:30"),
              "--time 2026-06-21T08:30 has no UTC offset: add Z, +hh:mm or --tz ZONE");
    EXPECT_EQ(usage_error_of("2026-06-21T08:30", "Mars/Olympus"), "unknown time zone 'Mars/Olympus'");
    EXPECT_EQ(usage_error_of("2026-06-21T08:30Z", "Mars/Olympus"), "unknown time zone 'Mars/Olympus'");
    EXPECT_EQ(usage_error_of("yesterday"),
              "--time 'yesterday': expected ISO 8601 like 2026-06-21T08:30[:ss][Z|±hh:mm]");
    for (const char* bad : {"", "2026-06-21", "2026-06-21T8:30Z", "2026-06-21 08:30Z", "2026-06-21T08:30:5Z",
                            "2026-06-21T08:30:15.Z", "2026-06-21T08:30+3", "2026-06-21T08:30+03:0",
                            "2026-06-21T08:30Z ", "2026-06-21T08:30+19:00", "2026-06-21T08:30+03:60",
                            "26-06-21T08:30Z"})
        EXPECT_NE(usage_error_of(bad).find("expected ISO 8601"), std::string::npos) << "'" << bad << "'";
    for (const char* impossible : {"2026-02-29T08:30Z", "2026-13-01T08:30Z", "2026-06-21T24:00Z", "2026-06-21T08:60Z",
                                   "2026-06-30T23:59:60Z"})
        EXPECT_NE(usage_error_of(impossible).find("no such date or time of day"), std::string::npos) << impossible;
    EXPECT_NO_THROW(parse_time("2028-02-29T08:30Z"));
}

TEST(SunTime, FormatIso) {
    EXPECT_EQ(format_iso(k20260621T0830Z, 180), "2026-06-21T11:30:00+03:00");
    EXPECT_EQ(format_iso(k20260621T0830Z, 0), "2026-06-21T08:30:00+00:00");
    EXPECT_EQ(format_iso(k20260621T0830Z, -300), "2026-06-21T03:30:00-05:00");
    EXPECT_EQ(format_iso(k20260621T0830Z, 345), "2026-06-21T14:15:00+05:45");
    EXPECT_EQ(format_iso(k20260621T0830Z, -570), "2026-06-20T23:00:00-09:30");
    EXPECT_EQ(format_iso(k20260621T0830Z + 59.5, 0), "2026-06-21T08:31:00+00:00");  // to nearest
    EXPECT_EQ(format_iso(k20260621T0830Z + 59.49, 0), "2026-06-21T08:30:59+00:00");
    EXPECT_EQ(format_iso(-0.4, 0), "1970-01-01T00:00:00+00:00");
    EXPECT_EQ(format_iso(-3600, 0), "1969-12-31T23:00:00+00:00");
    EXPECT_EQ(format_iso(1798761599.0, 120), "2027-01-01T01:59:59+02:00");
}

TEST(SunTime, FormatIsoRoundTrips) {
    for (double t : {0.0, 1066419030.0, 1774747800.0, 1792888200.0, 1792891800.0, 4102444800.0, -2208988800.0})
        for (int offset : {0, 180, 120, -240, -300, 345, 840, -720}) {
            const std::string text = format_iso(t, offset);
            const Instant back = parse_time(text);
            EXPECT_EQ(back.unix_seconds, t) << text;
            EXPECT_EQ(back.utc_offset_minutes, offset) << text;
        }
    const Instant in_zone = parse_time("2026-10-25T03:30+02:00", "Europe/Vilnius");
    EXPECT_EQ(format_iso(in_zone.unix_seconds, in_zone.utc_offset_minutes), "2026-10-25T03:30:00+02:00");
}

TEST(SunTime, ZoneOffsetsAndLocalDates) {
    EXPECT_EQ(utc_offset_minutes_at(k20260621T0830Z, "Europe/Vilnius"), 180);
    EXPECT_EQ(utc_offset_minutes_at(1767225600.0, "Europe/Vilnius"), 120);  // 2026-01-01
    EXPECT_EQ(utc_offset_minutes_at(k20260621T0830Z, "America/New_York"), -240);
    EXPECT_EQ(utc_offset_minutes_at(1767225600.0, "America/New_York"), -300);
    EXPECT_EQ(utc_offset_minutes_at(1774745999.0, "Europe/Vilnius"), 120);  // the second before the jump
    EXPECT_EQ(utc_offset_minutes_at(1774746000.0, "Europe/Vilnius"), 180);
    EXPECT_THROW(utc_offset_minutes_at(0, "Mars/Olympus"), UsageError);

    const CivilDate d = local_date(k20260621T0830Z, 0);
    EXPECT_EQ(d.year, 2026);
    EXPECT_EQ(d.month, 6);
    EXPECT_EQ(d.day, 21);
    EXPECT_EQ(local_date(k20260621T0830Z, 16 * 60).day, 22);  // 00:30 next day
    EXPECT_EQ(local_date(k20260621T0830Z, -9 * 60).day, 20);  // 23:30 the day before
    const CivilDate eve = local_date(-1, 0);
    EXPECT_EQ(eve.year, 1969);
    EXPECT_EQ(eve.month, 12);
    EXPECT_EQ(eve.day, 31);
}

}  // namespace
}  // namespace hillshadow
