#include "cli/series_plan.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <regex>

#include "hillshadow/earth.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/tiles.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/irradiance.hpp"
#include "hillshadow/sun.hpp"

namespace hillshadow::cli {

namespace {

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long days_from_civil(int y, int m, int d) {
    y -= m <= 2;
    const long era = (y >= 0 ? y : y - 399) / 400;
    const long yoe = y - era * 400;
    const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

CivilDate next_day(const CivilDate& d) {
    const long days = days_from_civil(d.year, d.month, d.day) + 1;
    return local_date(double(days) * 86400.0, 0);
}

int offset_at(double unix_seconds, const std::string& tz) {
    return tz.empty() ? 0 : utc_offset_minutes_at(unix_seconds, tz);
}

/// The instant of a local clock time on a date ("24:00" is the next midnight).
double local_instant(const CivilDate& date, int minutes, const std::string& tz) {
    CivilDate d = date;
    if (minutes == 24 * 60) {
        d = next_day(date);
        minutes = 0;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d%s", d.year, d.month, d.day, minutes / 60, minutes % 60,
                  tz.empty() ? "Z" : "");
    return parse_time(text, tz).unix_seconds;
}

/// Hours after local midnight of the date, on the local clock at that instant.
double clock_hours(double unix_seconds, const CivilDate& date, const std::string& tz) {
    const double local = unix_seconds + 60.0 * offset_at(unix_seconds, tz);
    return (local - double(days_from_civil(date.year, date.month, date.day)) * 86400.0) / 3600.0;
}

LightParams light_at(double unix_seconds, const SunContext& sun) {
    const SolarPosition p = solar_position(place_of(sun, unix_seconds));
    LightParams lp = sun.base;
    lp.azimuth_deg = grid_azimuth_from_true(p.azimuth_deg, sun.convergence_deg);
    lp.altitude_deg = p.elevation_deg;
    return lp;
}

}  // namespace

SolarInput place_of(const SunContext& sun, double unix_seconds) {
    SolarInput in;
    in.unix_seconds = unix_seconds;
    in.latitude_deg = sun.lat;
    in.longitude_deg = sun.lon;
    in.elevation_m = sun.elevation_m;
    in.pressure_mbar = sun.pressure_mbar;
    in.temperature_c = sun.temperature_c;
    in.delta_t_s = sun.delta_t_s;
    return in;
}

std::optional<double> parse_duration(const std::string& text) {
    static const std::regex re(R"(^\s*([0-9]*\.?[0-9]+)\s*(s|sec|secs|second|seconds|m|min|mins|minute|minutes|h|hr|hrs|hour|hours)\s*$)");
    std::smatch m;
    if (!std::regex_match(text, m, re)) return std::nullopt;
    const double value = std::stod(m[1]);
    const char unit = m[2].str()[0];
    const double seconds = value * (unit == 'h' ? 3600.0 : unit == 'm' ? 60.0 : 1.0);
    if (!(seconds > 0)) return std::nullopt;
    return seconds;
}

std::optional<CivilDate> parse_date(const std::string& text) {
    static const std::regex re(R"(^(\d{4})-(\d{2})-(\d{2})$)");
    std::smatch m;
    if (!std::regex_match(text, m, re)) return std::nullopt;
    CivilDate d{std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3])};
    // A date that does not exist comes back different from the round trip.
    const CivilDate check = local_date(double(days_from_civil(d.year, d.month, d.day)) * 86400.0, 0);
    if (d.month < 1 || d.month > 12 || check.day != d.day || check.month != d.month) return std::nullopt;
    return d;
}

std::vector<CivilDate> parse_date_range(const std::string& text) {
    const auto dots = text.find("..");
    const auto from = dots == std::string::npos ? std::nullopt : parse_date(text.substr(0, dots));
    const auto to = dots == std::string::npos ? std::nullopt : parse_date(text.substr(dots + 2));
    if (!from || !to) throw UsageError("--date-range '" + text + "': expected YYYY-MM-DD..YYYY-MM-DD");
    const long a = days_from_civil(from->year, from->month, from->day), b = days_from_civil(to->year, to->month, to->day);
    if (b < a) throw UsageError("--date-range '" + text + "' ends before it starts");
    if (b - a > 3660) throw UsageError("--date-range '" + text + "' spans more than ten years");
    std::vector<CivilDate> out;
    for (long d = a; d <= b; ++d) out.push_back(local_date(double(d) * 86400.0, 0));
    return out;
}

std::optional<int> parse_clock(const std::string& text) {
    static const std::regex re(R"(^(\d{1,2}):(\d{2})$)");
    std::smatch m;
    if (!std::regex_match(text, m, re)) return std::nullopt;
    const int h = std::stoi(m[1]), min = std::stoi(m[2]);
    if (min > 59 || h > 24 || (h == 24 && min != 0)) return std::nullopt;
    return h * 60 + min;
}

DayWindow parse_day_window(const std::string& step, const std::string& from, const std::string& to) {
    DayWindow w;
    const auto seconds = parse_duration(step);
    if (!seconds) throw UsageError("--step '" + step + "': expected a duration like 10m, 15min, 1h or 90s");
    if (*seconds < kMinStepSeconds) throw UsageError("--step '" + step + "': the shortest step is 1 s");
    w.step_seconds = *seconds;
    w.from_minutes = from.empty() ? std::nullopt : parse_clock(from);
    w.to_minutes = to.empty() ? std::nullopt : parse_clock(to);
    if ((!from.empty() && !w.from_minutes) || (!to.empty() && !w.to_minutes))
        throw UsageError("--from/--to: expected HH:MM between 00:00 and 24:00");
    return w;
}

void check_sample_count(std::size_t samples, const std::string& step) {
    if (samples > std::size_t(kMaxSamples))
        throw UsageError("--step " + step + ": more than " + std::to_string(kMaxSamples) +
                         " samples in one run; use a longer step or split the date range");
}

std::string compact_date(const CivilDate& d) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04d%02d%02d", d.year, d.month, d.day);
    return buf;
}

std::string iso_date(const CivilDate& d) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", d.year, d.month, d.day);
    return buf;
}

namespace {

/// Sunrise to sunset of a date at a place: the whole day on a polar day, nothing (from = to =
/// midnight) on a polar night. Far from the zone's meridian (e.g. a UTC day in the Americas) the
/// day's sunset can precede its sunrise: the window then ends at the next sunset.
struct SunWindow {
    double from = 0, to = 0;
    SunEvents::Kind kind = SunEvents::Kind::Normal;
};
SunWindow sun_window(const CivilDate& date, const SunContext& sun, SolarInput place) {
    const double midnight = local_instant(date, 0, sun.tz), next_midnight = local_instant(date, 24 * 60, sun.tz);
    place.unix_seconds = midnight;
    const SunEvents events = sun_events(date.year, date.month, date.day, offset_at(midnight + 43200, sun.tz) / 60.0, place);
    SunWindow w{events.sunrise_unix.value_or(midnight), events.sunset_unix.value_or(next_midnight), events.kind};
    if (events.sunset_unix && w.to < w.from) {
        const CivilDate next = next_day(date);
        place.unix_seconds = next_midnight;
        const SunEvents after =
            sun_events(next.year, next.month, next.day, offset_at(next_midnight + 43200, sun.tz) / 60.0, place);
        w.to = after.sunset_unix.value_or(next_midnight + 86400.0);
    }
    if (events.kind == SunEvents::Kind::PolarNight) w.to = w.from = midnight;
    return w;
}

/// The real Earth's default window: from a step before the earliest sunrise to a step after the
/// latest sunset over the window places, on the grid of steps from local midnight. Every tile
/// of a mosaic (the same places) gets the same samples, and the first and last are dark
/// everywhere, so that their partial weights never count.
SunWindow earth_window(const CivilDate& date, const SunContext& sun, double step_seconds) {
    const double midnight = local_instant(date, 0, sun.tz);
    SunWindow hull{INFINITY, -INFINITY, SunEvents::Kind::PolarNight};
    for (const GeoPoint& p : sun.window_places) {
        SolarInput at = place_of(sun, midnight);
        at.latitude_deg = p.lat_deg;
        at.longitude_deg = p.lon_deg;
        at.elevation_m = 0;
        const SunWindow w = sun_window(date, sun, at);
        if (w.kind == SunEvents::Kind::PolarNight) continue;
        if (w.kind == SunEvents::Kind::PolarDay) hull.kind = w.kind;
        else if (hull.kind == SunEvents::Kind::PolarNight) hull.kind = SunEvents::Kind::Normal;
        hull.from = std::min(hull.from, w.from);
        hull.to = std::max(hull.to, w.to);
    }
    if (hull.kind == SunEvents::Kind::PolarNight) return {midnight, midnight, hull.kind};
    if (hull.kind == SunEvents::Kind::PolarDay) return {midnight, local_instant(date, 24 * 60, sun.tz), hull.kind};
    hull.from = midnight + (std::floor((hull.from - midnight) / step_seconds) - 1.0) * step_seconds;
    hull.to = midnight + (std::ceil((hull.to - midnight) / step_seconds) + 1.0) * step_seconds;
    return hull;
}

/// The sample at t (its sun, clock time and ISO name) appended to the day.
void append_sample(DayPlan& day, const SampleTime& t, const SunContext& sun) {
    const LightParams lp = light_at(t.unix_seconds, sun);
    SeriesSample sample{t.unix_seconds, t.weight_hours, clock_hours(t.unix_seconds, day.date, sun.tz), canonical_light(lp)};
    sample.grid_azimuth_deg = lp.azimuth_deg;
    sample.altitude_deg = lp.altitude_deg;
    day.samples.push_back(sample);
    day.sample_params.push_back(lp);
    day.sample_iso.push_back(format_iso(t.unix_seconds, offset_at(t.unix_seconds, sun.tz)));
}

}  // namespace

DayPlan plan_day(const CivilDate& date, const std::optional<int>& from_minutes, const std::optional<int>& to_minutes,
                 double step_seconds, const SunContext& sun) {
    DayPlan day;
    day.date = date;
    const bool earth = !sun.window_places.empty() && !from_minutes && !to_minutes;
    const SunWindow events = earth ? earth_window(date, sun, step_seconds)
                                   : sun_window(date, sun, place_of(sun, local_instant(date, 0, sun.tz)));
    day.from_unix = from_minutes ? local_instant(date, *from_minutes, sun.tz) : events.from;
    day.to_unix = to_minutes ? local_instant(date, *to_minutes, sun.tz) : events.to;
    day.window_note = from_minutes || to_minutes ? "given window"
                      : earth ? "sunrise to sunset over the DEM's mosaic, a step more each side"
                              : "sunrise to sunset at the DEM centre";
    if (!from_minutes && !to_minutes && events.kind == SunEvents::Kind::PolarNight) {
        day.window_note = "polar night: the sun does not rise";
        return day;
    }
    if (!from_minutes && !to_minutes && events.kind == SunEvents::Kind::PolarDay) day.window_note = "polar day: the whole day";
    // Whole seconds, so that each sample's ISO description (whole seconds) names it exactly and
    // `mask --time <description>` reproduces its band.
    day.from_unix = std::round(day.from_unix);
    day.to_unix = std::round(day.to_unix);
    if (day.to_unix < day.from_unix)
        throw UsageError("the window of " + iso_date(date) + " ends before it starts (--from/--to)");
    for (const SampleTime& t : sample_times(day.from_unix, day.to_unix, step_seconds)) append_sample(day, t, sun);
    return day;
}

DayPlan plan_instant(double unix_seconds, const SunContext& sun) {
    DayPlan day;
    const double t = std::round(unix_seconds);  // whole seconds, as a day's samples
    day.date = local_date(t, offset_at(t, sun.tz));
    day.from_unix = day.to_unix = t;
    day.window_note = "the instant of --time";
    // An hour's weight: an irradiance of E W/m2 held for an hour is E Wh/m2, so the sums of
    // beam, diffuse, reflected and global are the instant's irradiances in W/m2.
    append_sample(day, {t, 1.0}, sun);
    return day;
}

SunContext sun_context(const Dem& dem, const InputOptions& input, const SunOptions& sun, const LightOptions& light,
                       const EngineOptions& engine, const std::string& tz, const char* command) {
    SunContext c;
    c.tz = tz;
    c.elevation_m = centre_height_m(dem);
    c.pressure_mbar = sun.pressure_mbar;
    c.temperature_c = sun.temperature_c;
    c.delta_t_s = sun.delta_t_s;
    std::optional<DemGeodesy> geo;
    std::string unlocatable;  // why a declared CRS cannot be located
    if (dem.georef.geotransform && crs_info(dem.georef).declared) {
        try {
            geo = dem_geodesy(dem);
        } catch (const Error& e) {
            unlocatable = e.what();
        }
    }
    // As mask --time: a CRS that PROJ cannot locate is an input error; no CRS at all asks for
    // the place.
    if (!sun.lat && !geo && !unlocatable.empty()) throw Error(input.path + ": " + unlocatable);
    if (!sun.lat && !geo)
        throw UsageError("cannot locate the centre of '" + input.path + "' on the Earth: give --lat/--lon");
    c.lat = sun.lat ? *sun.lat : geo->center.lat_deg;
    c.lon = sun.lon ? *sun.lon : geo->center.lon_deg;
    if (sun.convergence) c.convergence_deg = *sun.convergence;
    else if (geo) c.convergence_deg = geo->convergence_deg;
    else warn(engine, "no CRS: assuming grid north is true north (give --convergence)");
    c.base = resolve_light(dem, input, light, engine, 0.0, 45.0);
    if (sun.verbose)
        std::fprintf(stderr, "hillshadow: %s at lat %.6f lon %.6f, convergence %.6f deg, pixel size %.6f x %.6f\n",
                     command, c.lat, c.lon, c.convergence_deg, c.base.pixel_size_x, c.base.pixel_size_y);
    return c;
}

std::vector<EarthFrame> EarthDays::frames_at(double unix_seconds, double lowest, double highest) const {
    EarthSun at = sun;
    at.unix_seconds = unix_seconds;
    return earth_frames(georef, target, at, model, base, lowest, highest, max_distance);
}

PixelWindow EarthDays::region(const std::vector<DayPlan>& days, double lowest, double highest) const {
    PixelWindow w;
    for (const DayPlan& d : days)
        for (const SeriesSample& s : d.samples)
            w = window_union(w, earth_frames_region(frames_at(s.unix_seconds, lowest, highest)));
    return w;
}

std::size_t EarthDays::set_frames(std::vector<DayPlan>& days, const PixelWindow& grid, double lowest,
                                  double highest) const {
    std::map<std::pair<int, int>, std::vector<EarthFrame*>> by_block;  // each block's frames, in time order
    for (DayPlan& d : days)
        for (SeriesSample& s : d.samples) {
            s.frames = frames_at(s.unix_seconds, lowest, highest);
            s.grid_x0 = grid.x0;
            s.grid_y0 = grid.y0;
            for (EarthFrame& f : s.frames) by_block[{f.block.x0, f.block.y0}].push_back(&f);
        }
    std::size_t held = 0;
    for (auto& [block, frames] : by_block) held += share_regions(frames, grid);
    return held;
}

std::size_t share_regions(const std::vector<EarthFrame*>& frames, const PixelWindow& grid) {
    // The sun moves a little from one sample to the next, and so does a block's region: runs of
    // samples share the union of their regions while it costs little more than the largest
    // of them (an SMap over a larger region sweeps only the lines that can shadow the block,
    // core/shadow_lines.hpp; the copies are what a larger region costs).
    constexpr double kSlack = 1.25;
    std::size_t held = 0;
    for (std::size_t i = 0; i < frames.size();) {
        PixelWindow all = window_intersection(frames[i]->region, grid);
        std::size_t largest = all.pixel_count(), j = i + 1;
        for (; j < frames.size(); ++j) {
            const PixelWindow own = window_intersection(frames[j]->region, grid);
            const PixelWindow both = window_union(all, own);
            const std::size_t big = std::max(largest, own.pixel_count());
            if (double(both.pixel_count()) > kSlack * double(big)) break;
            all = both;
            largest = big;
        }
        for (std::size_t k = i; k < j; ++k) frames[k]->region = all;
        held = std::max(held, all.pixel_count());
        i = j;
    }
    return held;
}

std::optional<EarthDays> earth_days(const Dem& input, const PixelWindow& target, const SunOptions& sun,
                                    const InputOptions& in, const LightOptions& light, const LightParams& base,
                                    std::optional<double> max_distance) {
    const std::optional<EarthSun> clock = earth_clock_sun(input, sun, in, light);
    if (!clock) return std::nullopt;
    return EarthDays{*clock, earth_model(sun), input.georef, target, base, max_distance.value_or(0.0)};
}

std::vector<GeoPoint> window_places(const Dem& input, const PixelWindow& extent) {
    const PixelWindow e = window_grown(extent, earth_lattice(input.georef).block);
    std::vector<GeoPoint> places;
    for (double c : {double(e.x0), e.x0 + 0.5 * e.width, double(e.x0 + e.width)})
        for (double r : {double(e.y0), e.y0 + 0.5 * e.height, double(e.y0 + e.height)}) {
            try {
                places.push_back(pixel_to_geographic(input, c, r));
            } catch (const Error&) {
                // Outside the projection's domain: the other places bound the window.
            }
        }
    return places;
}

}  // namespace hillshadow::cli
