// The plan of a `hillshadow series` run: the days, each day's window and sample instants,
// and the sun (as a light vector in the DEM's pixel space) at each sample.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/common_options.hpp"
#include "cli/sun_options.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/sun.hpp"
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

/// Bounds of a run: a sample a second at most, and at most this many samples in one run (a
/// year of 10-minute steps is about 26 000).
inline constexpr double kMinStepSeconds = 1.0;
inline constexpr int kMaxSamples = 200000;

/// --step (at least kMinStepSeconds), --from and --to of a day series.
struct DayWindow {
    double step_seconds = 0;
    std::optional<int> from_minutes, to_minutes;
};
/// @exception UsageError  a malformed or too short step, a malformed clock time.
DayWindow parse_day_window(const std::string& step, const std::string& from, const std::string& to);

/// @exception UsageError  when the days planned so far hold more than kMaxSamples samples.
void check_sample_count(std::size_t samples, const std::string& step);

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
    /// The real Earth: the places whose sunrise and sunset bound a default window (the
    /// corners of the input's mosaic grown by a lattice block); empty for the flat model.
    std::vector<GeoPoint> window_places;
};

/// The observer of the run's sun at an instant: the place, its height, refraction, delta T.
SolarInput place_of(const SunContext& sun, double unix_seconds);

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

/// One instant (series --time): a single sample at unix_seconds (rounded to whole seconds)
/// weighing one hour, so that the sums of irradiance are W/m2; the date is the instant's own,
/// local to the sun context's tz.
DayPlan plan_instant(double unix_seconds, const SunContext& sun);

/// The sun context of a run over a DEM (series, points): the place (--lat/--lon, else the DEM
/// centre), its height, the convergence, refraction, tz and the ground pixel sizes. -v reports
/// it, naming `command`. @exception UsageError  a DEM that cannot be located without --lat/--lon.
SunContext sun_context(const Dem& dem, const InputOptions& input, const SunOptions& sun, const LightOptions& light,
                       const EngineOptions& engine, const std::string& tz, const char* command);

/// The real Earth's part of a day run (series, points): the frames of the target at each
/// instant (hillshadow/earth.hpp).
struct EarthDays {
    EarthSun sun;  ///< the clock's: unix_seconds is set per instant
    EarthModel model;
    Georef georef;
    PixelWindow target;  ///< input grid
    LightParams base;
    double max_distance = 0;

    std::vector<EarthFrame> frames_at(double unix_seconds, double lowest, double highest) const;
    /// What every sample's frames can reach.
    PixelWindow region(const std::vector<DayPlan>& days, double lowest, double highest) const;
    /// Sets every sample's frames (grid origin grid.x0, grid.y0: input grid) and gives each
    /// frame the region its block keeps over a run of samples (share_regions). Returns the
    /// pixels of the regions the blocks hold at once: what EarthShadowEngine keeps
    /// (kEarthBlockBytesPerPixel each) on top of the grid.
    std::size_t set_frames(std::vector<DayPlan>& days, const PixelWindow& grid, double lowest, double highest) const;
};

/// Gives one block's frames (in time order) the regions the block keeps: each run of
/// consecutive samples the union of their regions (clipped to grid), the longest run whose
/// union is at most 1.25x its largest region. Every sample's answer is the same on a larger
/// region, and the block's lowered heights and engine then serve the whole run. Returns the
/// largest of those unions (pixels): what the block holds at once.
std::size_t share_regions(const std::vector<EarthFrame*>& frames, const PixelWindow& grid);

/// What a real-Earth series holds per pixel of a block's region besides the grid: the lowered
/// heights' canonical copy (4; the Vulkan backend also keeps the lowered heights, 4 more), the
/// SMap's buffers and the beam's frame tables. Peak RSS over the --flat-earth run's, a day at
/// 30-minute steps, per pixel held, with the lowered heights kept: 10.7 (sun hours, 3601² at
/// 1", 40 Mpx held by 9 blocks), 11.3 (1201² at 3"), 13.8 (sun hours and beam, 2048² UTM, one
/// block): 14, the largest. The CPU backends, which lower where they copy, hold less (3601²:
/// 676 -> 506 MB in all): 14 stays the bound, the Vulkan backend's.
inline constexpr double kEarthBlockBytesPerPixel = 14.0;
/// The real Earth of a day run over `target` of `input`, or nullopt where the model is flat
/// (earth_clock_sun).
std::optional<EarthDays> earth_days(const Dem& input, const PixelWindow& target, const SunOptions& sun,
                                    const InputOptions& in, const LightOptions& light, const LightParams& base,
                                    std::optional<double> max_distance);

/// The places whose sunrise and sunset bound the real Earth's default window: the corners,
/// edge middles and centre of `extent` (the input's mosaic, input grid) grown by a lattice
/// block (the frames' anchors lie within it).
std::vector<GeoPoint> window_places(const Dem& input, const PixelWindow& extent);

}  // namespace hillshadow::cli
