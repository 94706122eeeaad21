// hillshadow — instants, UTC offsets and IANA time zones (for --time and --tz).
//
// Conventions:
//  * An instant is UTC seconds since 1970-01-01T00:00:00Z (POSIX time: no leap seconds),
//    fractional. UTC offsets are in whole minutes, east of Greenwich positive.
//  * Time zones are IANA names (Europe/Vilnius, America/New_York, UTC), read from the system's
//    tzdata. Offsets that include seconds (local mean time before the 1900s) are rounded to the
//    nearest minute where an offset is returned; instants themselves are exact.
//  * Accepted text (ISO 8601 / RFC 3339 extended format, 4-digit years):
//      YYYY-MM-DDThh:mm[:ss[.fraction]][Z | +hh:mm | -hh:mm | +hhmm | -hhmm]
//    'T' and 'Z' may be lowercase, the fraction may follow ',' too; offsets up to 18:00.
//    No leading or trailing blanks, no leap second (:60), no 24:00.
//  * A time with an offset ('Z' = +00:00) is that instant whatever zone is given: the zone
//    then only names the local clock (Instant::utc_offset_minutes is the zone's at that
//    instant). A time without offset is local to the zone.
//  * Errors: hillshadow::UsageError, one line, naming the --time text or the zone: text that is
//    not such a time, a local time without offset and without zone, a local time that the zone
//    skips or repeats (daylight saving), an unknown zone.
#pragma once

#include <string>

namespace hillshadow {

struct Instant {
    double unix_seconds = 0;     ///< UTC seconds since 1970-01-01T00:00:00Z
    int utc_offset_minutes = 0;  ///< offset of the local clock: the zone's when one is given, else the one written
    std::string zone;            ///< the IANA zone used, or "" when none was given
};

/// Parse a --time value. An explicit offset ('Z' = +00:00) fixes the instant, with tz or not
/// (tz then gives the local clock's offset); a local time without offset needs tz.
/// Messages, for example:
///   "--time 2026-06-21T08:30 has no UTC offset: add Z, +hh:mm or --tz ZONE"
///   "--time 2026-10-25T03:30 is ambiguous in Europe/Vilnius: 2026-10-25T03:30+03:00 or
///    2026-10-25T03:30+02:00"   (one line)
///   "--time 2026-03-29T03:30 does not exist in Europe/Vilnius (clocks skip it): did you mean
///    2026-03-29T03:30+02:00 (= 04:30+03:00) or 2026-03-29T03:30+03:00 (= 02:30+02:00)?"
///   "unknown time zone 'Mars/Olympus'"
///   "--time 'yesterday': expected ISO 8601 like 2026-06-21T08:30[:ss][Z|±hh:mm]"
/// @param tz  IANA zone name, or "" for none.
/// @exception UsageError as listed in the conventions.
Instant parse_time(const std::string& text, const std::string& tz = "");

/// "2026-06-21T08:30:00+03:00": the instant in local time at that offset, rounded to the nearest
/// whole second; offset 0 is written "+00:00".
/// @exception Error for an instant that is not finite or beyond about +-7900 years from 1970
///            (also for utc_offset_minutes_at and local_date).
std::string format_iso(double unix_seconds, int utc_offset_minutes);

/// The UTC offset of zone tz at an instant, in minutes (rounded, see the conventions).
/// @exception UsageError for an unknown zone.
int utc_offset_minutes_at(double unix_seconds, const std::string& tz);

struct CivilDate {
    int year = 1970;
    int month = 1;  ///< 1..12
    int day = 1;    ///< 1..31
};

/// The local calendar date of an instant at a UTC offset (e.g. for sun_events()).
CivilDate local_date(double unix_seconds, int utc_offset_minutes);

}  // namespace hillshadow
