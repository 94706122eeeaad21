// Parsing and printing of instants; IANA time zones through Howard Hinnant's date/tz, which reads
// the system tzdata.
#include "hillshadow/time.hpp"

#include <date/tz.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "hillshadow/error.hpp"

namespace hillshadow {
namespace {

using std::chrono::seconds;

// ---- Text -> fields ----------------------------------------------------------------------------

struct TimeText {
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    double fraction = 0;                // of a second, [0, 1)
    std::string_view local;             // the text without its offset
    std::string_view after_minutes;     // ":ss[.fff]" as typed, or "": reused in suggestions
    std::optional<int> offset_minutes;  // the written offset; 'Z' is 0
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Reads exactly n digits at s[pos], advancing pos.
bool read_digits(std::string_view s, std::size_t& pos, int n, int& value) {
    if (s.size() < pos + n) return false;
    value = 0;
    for (int i = 0; i < n; ++i, ++pos) {
        if (!is_digit(s[pos])) return false;
        value = value * 10 + (s[pos] - '0');
    }
    return true;
}

bool read_char(std::string_view s, std::size_t& pos, std::string_view allowed) {
    if (pos >= s.size() || allowed.find(s[pos]) == std::string_view::npos) return false;
    ++pos;
    return true;
}

/// Optional ":ss" and, after it, an optional ".fraction" (',' is ISO 8601's other separator).
bool read_seconds(std::string_view s, std::size_t& pos, TimeText& t) {
    if (!read_char(s, pos, ":")) return true;
    if (!read_digits(s, pos, 2, t.second)) return false;
    if (!read_char(s, pos, ".,")) return true;
    double scale = 0.1;
    const std::size_t first = pos;
    for (; pos < s.size() && is_digit(s[pos]); ++pos, scale /= 10) t.fraction += (s[pos] - '0') * scale;
    return pos > first;
}

/// Optional "Z", "±hh:mm" or "±hhmm" ending the text.
bool read_offset(std::string_view s, std::size_t& pos, TimeText& t) {
    if (pos == s.size()) return true;
    if (read_char(s, pos, "Zz")) {
        t.offset_minutes = 0;
        return pos == s.size();
    }
    if (!read_char(s, pos, "+-")) return false;
    const int sign = s[pos - 1] == '-' ? -1 : 1;
    int hh = 0, mm = 0;
    if (!read_digits(s, pos, 2, hh)) return false;
    read_char(s, pos, ":");
    if (!read_digits(s, pos, 2, mm) || pos != s.size()) return false;
    t.offset_minutes = sign * (hh * 60 + mm);
    return mm < 60 && hh * 60 + mm <= 18 * 60;
}

bool scan_time(std::string_view s, TimeText& t) {
    std::size_t pos = 0;
    if (!(read_digits(s, pos, 4, t.year) && read_char(s, pos, "-") && read_digits(s, pos, 2, t.month) &&
          read_char(s, pos, "-") && read_digits(s, pos, 2, t.day) && read_char(s, pos, "Tt") &&
          read_digits(s, pos, 2, t.hour) && read_char(s, pos, ":") && read_digits(s, pos, 2, t.minute)))
        return false;
    const std::size_t minutes_end = pos;
    if (!read_seconds(s, pos, t)) return false;
    t.after_minutes = s.substr(minutes_end, pos - minutes_end);
    t.local = s.substr(0, pos);
    return read_offset(s, pos, t);
}

date::local_days local_day_of(const TimeText& t) {
    return date::local_days{date::year{t.year} / t.month / t.day};
}

bool fields_valid(const TimeText& t) {
    const date::year_month_day ymd{date::year{t.year}, date::month(static_cast<unsigned>(t.month)),
                                   date::day(static_cast<unsigned>(t.day))};
    return ymd.ok() && t.hour < 24 && t.minute < 60 && t.second < 60;
}

[[noreturn]] void throw_not_iso(const std::string& text) {
    throw UsageError("--time '" + text + "': expected ISO 8601 like 2026-06-21T08:30[:ss][Z|±hh:mm]");
}

TimeText parse_fields(const std::string& text) {
    TimeText t;
    if (!scan_time(text, t)) throw_not_iso(text);
    if (!fields_valid(t))
        throw UsageError("--time '" + text + "': no such date or time of day (seconds 00..59, no leap seconds)");
    return t;
}

// ---- Zones -------------------------------------------------------------------------------------

const date::time_zone& find_zone(const std::string& name) {
    // Loading the database first tells "no tzdata" apart from "no such zone".
    try {
        date::get_tzdb();
    } catch (const std::exception& e) {
        throw Error(std::string("cannot read the system time zone database (tzdata): ") + e.what());
    }
    try {
        return *date::locate_zone(name);
    } catch (const std::exception&) {
        throw UsageError("unknown time zone '" + name + "'");
    }
}

int rounded_minutes(seconds offset) { return static_cast<int>(std::lround(offset.count() / 60.0)); }

std::string offset_text(int minutes) {
    char buf[16];
    const int a = std::abs(minutes);
    std::snprintf(buf, sizeof buf, "%c%02d:%02d", minutes < 0 ? '-' : '+', a / 60, a % 60);
    return buf;
}

// ---- Printing ----------------------------------------------------------------------------------

struct WallClock {
    date::year_month_day date;
    date::hh_mm_ss<seconds> time;
};

WallClock wall_clock(long long local_seconds) {
    const date::local_seconds ls{seconds{local_seconds}};
    const auto day = date::floor<date::days>(ls);
    return {date::year_month_day{day}, date::hh_mm_ss<seconds>{ls - day}};
}

std::string date_text(const date::year_month_day& d) {
    char buf[24];
    const int y = static_cast<int>(d.year());
    std::snprintf(buf, sizeof buf, y < 0 ? "%05d-%02u-%02u" : "%04d-%02u-%02u", y, static_cast<unsigned>(d.month()),
                  static_cast<unsigned>(d.day()));
    return buf;
}

std::string hh_mm_text(const date::hh_mm_ss<seconds>& t) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%02d:%02d", static_cast<int>(t.hours().count()),
                  static_cast<int>(t.minutes().count()));
    return buf;
}

/// Whole seconds of the instant, after checking it is within the printable years.
long long whole_seconds(double unix_seconds) {
    // About 7900 years either side of 1970: past SPA's years, and safe for the calendar types.
    if (!std::isfinite(unix_seconds) || std::abs(unix_seconds) > 2.5e11)
        throw Error("time " + std::to_string(unix_seconds) + " s is out of range (years -5950..9890)");
    return static_cast<long long>(std::floor(unix_seconds + 0.5));
}

// ---- Local time in a zone ----------------------------------------------------------------------

/// The same wall time, written "hh:mm..." (with the date if it differs) at another offset.
std::string same_instant_at(const TimeText& t, long long local_seconds, int from_minutes, int to_minutes) {
    const WallClock w = wall_clock(local_seconds + 60LL * (to_minutes - from_minutes));
    const std::string prefix = w.date == date::year_month_day{local_day_of(t)} ? "" : date_text(w.date) + "T";
    return prefix + hh_mm_text(w.time) + std::string(t.after_minutes) + offset_text(to_minutes);
}

[[noreturn]] void throw_skipped(const std::string& text, const TimeText& t, long long ls, const std::string& zone,
                                const date::local_info& info) {
    const int before = rounded_minutes(info.first.offset), after = rounded_minutes(info.second.offset);
    const std::string local(t.local);
    throw UsageError("--time " + text + " does not exist in " + zone + " (clocks skip it): did you mean " + local +
                     offset_text(before) + " (= " + same_instant_at(t, ls, before, after) + ") or " + local +
                     offset_text(after) + " (= " + same_instant_at(t, ls, after, before) + ")?");
}

[[noreturn]] void throw_repeated(const std::string& text, const TimeText& t, const std::string& zone,
                                 const date::local_info& info) {
    const std::string local(t.local);
    throw UsageError("--time " + text + " is ambiguous in " + zone + ": " + local +
                     offset_text(rounded_minutes(info.first.offset)) + " or " + local +
                     offset_text(rounded_minutes(info.second.offset)));
}

long long local_seconds_of(const TimeText& t) {
    const date::local_seconds ls = local_day_of(t) + std::chrono::hours{t.hour} + std::chrono::minutes{t.minute} +
                                   seconds{t.second};
    return ls.time_since_epoch().count();
}

}  // namespace

Instant parse_time(const std::string& text, const std::string& tz) {
    const TimeText t = parse_fields(text);
    const date::time_zone* zone = tz.empty() ? nullptr : &find_zone(tz);
    const long long ls = local_seconds_of(t);

    if (t.offset_minutes) {
        // The written offset fixes the instant, whatever the zone says (measured series come
        // stamped in UTC); the zone, when given, names the local clock of that instant.
        const double unix_seconds = static_cast<double>(ls - 60LL * *t.offset_minutes) + t.fraction;
        if (!zone) return {unix_seconds, *t.offset_minutes, tz};
        const date::sys_seconds at{seconds{ls - 60LL * *t.offset_minutes}};
        return {unix_seconds, rounded_minutes(zone->get_info(at).offset), tz};
    }
    if (!zone) throw UsageError("--time " + text + " has no UTC offset: add Z, +hh:mm or --tz ZONE");

    const date::local_info info = zone->get_info(date::local_seconds{seconds{ls}});
    if (info.result == date::local_info::nonexistent) throw_skipped(text, t, ls, tz, info);
    if (info.result == date::local_info::ambiguous) throw_repeated(text, t, tz, info);
    const double unix_seconds = static_cast<double>(ls - info.first.offset.count()) + t.fraction;
    return {unix_seconds, rounded_minutes(info.first.offset), tz};
}

std::string format_iso(double unix_seconds, int utc_offset_minutes) {
    const WallClock w = wall_clock(whole_seconds(unix_seconds) + 60LL * utc_offset_minutes);
    char secs[4];
    std::snprintf(secs, sizeof secs, ":%02d", static_cast<int>(w.time.seconds().count()));
    return date_text(w.date) + "T" + hh_mm_text(w.time) + secs + offset_text(utc_offset_minutes);
}

int utc_offset_minutes_at(double unix_seconds, const std::string& tz) {
    const date::time_zone& zone = find_zone(tz);
    const date::sys_seconds at{seconds{whole_seconds(std::floor(unix_seconds))}};
    return rounded_minutes(zone.get_info(at).offset);
}

CivilDate local_date(double unix_seconds, int utc_offset_minutes) {
    const double local = static_cast<double>(whole_seconds(std::floor(unix_seconds))) + 60.0 * utc_offset_minutes;
    const date::year_month_day d{date::sys_days{date::days{static_cast<int>(std::floor(local / 86400.0))}}};
    return {static_cast<int>(d.year()), static_cast<int>(static_cast<unsigned>(d.month())),
            static_cast<int>(static_cast<unsigned>(d.day()))};
}

}  // namespace hillshadow
