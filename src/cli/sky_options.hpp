// What `series` and `points` share for the sky's light (include/hillshadow/diffuse.hpp):
// --diffuse-model, --albedo, --irradiance, --directions; where each sample's irradiances come
// from (the ESRA clear sky, a --dni series, a --irradiance series); the albedo on the target.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/common_options.hpp"
#include "cli/series_plan.hpp"
#include "hillshadow/diffuse.hpp"
#include "hillshadow/series.hpp"

namespace hillshadow::cli {

/// The default sky model, and why: Perez's is the one validations rank first among the three
/// (Loutzenhiser et al. 2007, Solar Energy 81, compared twelve models against measurements
/// on tilted planes; Perez 1990 had the lowest errors), and the only one of the three with
/// the horizon brightening that the terrain's own horizon then weighs.
inline constexpr const char* kDefaultDiffuseModel = "perez";

struct SkyOptions {
    std::string diffuse_model = kDefaultDiffuseModel;
    std::string albedo = "0.2";  ///< a number in [0, 1] or a raster on the DEM's grid
    std::string irradiance;      ///< a measured GHI/DNI/DHI series instead of the clear sky
    int directions = 16;         ///< the sky view's, as skyview --directions
};

/// --diffuse-model, --albedo, --irradiance (excluding `dni`, the --dni option) and --directions.
void add_sky_options(CLI::App* app, SkyOptions& o, CLI::Option* dni);

DiffuseModel diffuse_model_of(const std::string& name);

/// Where a run's irradiances come from: a --irradiance series (GHI, DNI, DHI, completed by
/// closure), a --dni series (the beam alone), else the ESRA clear sky with the Linke turbidity.
class SkySource {
public:
    /// reference_height_m: the height of the clear sky's sky diffuse and of every irradiance of
    /// a flat frame (the beam of the real Earth takes each pixel's, dni()).
    /// @exception Error  an unreadable or malformed series.
    SkySource(const std::string& dni_csv, const std::string& irradiance_csv, double linke, const std::string& tz,
              double reference_height_m);
    /// The beam at an instant for a sun at altitude_deg seen from height_m (0 with the sun down).
    double dni(double unix_seconds, double altitude_deg, double height_m) const;
    /// The sky's three irradiances seen from height_m (NaN: the reference height; a measured
    /// series is the same at every height). @exception UsageError  a --dni series (no DHI).
    SkyIrradiance sky(double unix_seconds, double altitude_deg, double height_m) const;
    /// With all three columns given: how many rows break the closure GHI = DNI cos Z + DHI by
    /// more than 10 W/m^2 + 5 % of GHI, the first row's line and values, for a sun whose
    /// elevation at an instant is elevation_at (the DEM centre's). "" when none does.
    std::string closure_report(const std::function<double(double)>& elevation_at) const;
    bool measured_sky() const { return bool(irradiance_); }
    double reference_height_m() const { return height_m_; }

private:
    std::shared_ptr<const DniSeries> dni_;
    std::shared_ptr<const IrradianceSeries> irradiance_;
    double linke_, height_m_;
};

/// A measured series with all three columns that breaks the closure at the sun of `sun`'s
/// place: one warning (SkySource::closure_report), unless quiet.
void report_closure(const SkySource& source, const SunContext& sun, const EngineOptions& engine);

/// Sets every sample's dni_wm2 (the flat frame's beam) from the source.
void set_dni(std::vector<DayPlan>& days, const SkySource& source);
/// The real Earth's DNI at each height (SeriesProducts::dni_at) from the source.
std::function<double(const SeriesSample&, double, double)> earth_dni(std::shared_ptr<const SkySource> source);
/// SeriesProducts::sky_at from the source.
std::function<SkyIrradiance(const SeriesSample&, double, double)> sky_at(std::shared_ptr<const SkySource> source);

/// The albedo of --albedo: one value, or the pixels of `window` (input grid) of a raster on the
/// input's grid (its size; NaN where it is nodata). @exception UsageError  a raster of another
/// size, a value outside [0, 1].
std::vector<float> albedo_values(const std::string& albedo, int input_width, int input_height,
                                 const PixelWindow& window);

}  // namespace hillshadow::cli
