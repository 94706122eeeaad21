// The plan of a `hillshadow series` run: the days, each day's window and sample instants,
// and the sun (as a light vector in the DEM's pixel space) at each sample.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hillshadow/light.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/time.hpp"

namespace hillshadow::cli {

/// "10m", "15min", "1h", "90s", "2.5h" -> seconds; nullopt when malformed or <= 0.
std::optional<double> parse_duration(const std::string& text);

/// "YYYY-MM-DD" -> date; nullopt when malformed.
std::optional<CivilDate> parse_date(const std::string& text);

/// "FROM..TO" (inclusive) -> the dates; UsageError when malformed or inverted.
std::vector<CivilDate> parse_date_range(const std::string& text);

/// "HH:MM" (00:00 .. 24:00) -> minutes after midnight; nullopt when malformed.
std::optional<int> parse_clock(const std::string& text);

std::string compact_date(const CivilDate& d);  ///< "YYYYMMDD"
std::string iso_date(const CivilDate& d);      ///< "YYYY-MM-DD"

/// What the light at each sample needs from the DEM and the options.
struct SunContext {
    double lat = 0, lon = 0, elevation_m = 0;
    double convergence_deg = 0;
    LightParams base;  ///< pixel sizes, -z, -s (azimuth and altitude are set per sample)
    double pressure_mbar = 1013.25, temperature_c = 15;
    std::optional<double> delta_t_s;  ///< TT - UT; nullopt = the model's
    std::string tz;    ///< "" = UTC
};

struct DayPlan {
    CivilDate date;
    double from_unix = 0, to_unix = 0;
    std::string window_note;  ///< e.g. "sunrise to sunset", "polar night: no sample"
    std::vector<SeriesSample> samples;
    std::vector<LightParams> sample_params;  ///< each sample's light before canonical_light
    std::vector<std::string> sample_iso;  ///< each sample's instant, ISO 8601 with its offset
};

/// The window (given clock times, else sunrise..sunset at the place, the whole day on a polar
/// day, nothing on a polar night), the samples and their lights.
DayPlan plan_day(const CivilDate& date, const std::optional<int>& from_minutes, const std::optional<int>& to_minutes,
                 double step_seconds, const SunContext& sun);

}  // namespace hillshadow::cli
