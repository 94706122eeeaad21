// hillshadow — from a sun request (a direction, or an instant at a place) to what the shadow
// engine needs for a DEM: the sun's grid azimuth and altitude. What the command line does with
// --azimuth, --grid-azimuth, --altitude and --time, a library user gets through resolve_sun.
//
// Conventions:
//  * Angles in degrees. A true azimuth is clockwise from true north; a grid azimuth clockwise
//    from grid north ("up" in a north-up raster); grid = true - gamma, gamma the meridian
//    convergence at the place (geodesy.hpp).
//  * The place: --lat/--lon when given, else the centre pixel of the DEM (geodesy.hpp's
//    conventions). The observer height for SPA is the centre pixel's height in metres
//    (centre_height_m).
//  * This is the flat model's sun (--flat-earth): the place's sun direction holds for every
//    pixel. sun_spread says how much the sun's direction differs between the DEM's corners and
//    its centre, which is what that model leaves out and the real Earth (earth.hpp) puts in: a
//    real-Earth run takes its sun per frame from EarthSun and earth_frames, not from here.
//  * Warnings (no CRS, the sun at or below the horizon, the sun varying over the DEM) are
//    returned as text, one line each, for the caller to show or not.
//  * Errors: hillshadow::UsageError when the request lacks what the DEM needs (no place for a
//    time on a DEM without CRS; no altitude for a direction); hillshadow::Error, with the path
//    prepended, when the DEM declares a CRS that PROJ cannot locate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hillshadow/raster.hpp"
#include "hillshadow/sun.hpp"

namespace hillshadow {

/// The atmosphere and clock corrections of the solar position (SPA's inputs besides the place).
struct Atmosphere {
    double pressure_mbar = 1013.25;
    double temperature_c = 15.0;
    std::optional<double> delta_t_s;  ///< TT - UT; the Espenak-Meeus model when empty
};

/// A sun as asked for: a true or a grid azimuth with an altitude, or an instant.
struct SunRequest {
    std::optional<double> azimuth_deg;       ///< true azimuth (grid azimuth for DEMs without CRS)
    std::optional<double> grid_azimuth_deg;  ///< gdaldem's meaning
    std::optional<double> altitude_deg;
    std::optional<double> unix_seconds;      ///< an instant (time.hpp's parse_time)
    std::optional<double> lat_deg, lon_deg;  ///< the place, both or neither
    std::optional<double> convergence_deg;   ///< overrides the CRS's at the place
    Atmosphere atmosphere;
    /// Warn when the sun's direction varies across the DEM: the flat model uses one sun for
    /// every pixel; the real Earth (earth.hpp) gives each its own, and needs no warning.
    bool warn_of_spread = true;
};

/// How much the sun's direction differs between the DEM's corners and its centre.
struct SunSpread {
    double azimuth_deg = 0, elevation_deg = 0;
};

/// The sun direction for a DEM, in grid terms.
struct ResolvedSun {
    double grid_azimuth_deg = 315.0;
    double altitude_deg = 45.0;
    std::optional<double> true_azimuth_deg;
    std::optional<double> convergence_deg;
    std::optional<double> unix_seconds;  ///< when given as an instant
    std::optional<SunSpread> spread;     ///< for an instant on a DEM whose CRS is located
};

/// Resolves a request for a DEM (`path` names it in messages). with_default: an empty request
/// gives the cartographic default (grid azimuth 315, altitude 45); otherwise a direction or an
/// instant is required. Warnings are appended to `warnings`.
ResolvedSun resolve_sun(const Dem& dem, const std::string& path, const SunRequest& request, bool with_default,
                        std::vector<std::string>& warnings);

/// The centre pixel's height in metres (the observer height for SPA and the ESRA beam's
/// elevation correction); the mean valid height when the centre is nodata, 0 when all is.
double centre_height_m(const Dem& dem);

/// The sun at an instant and place, with the atmosphere's refraction.
SolarPosition solar_position_at(double unix_seconds, double lat_deg, double lon_deg, double elevation_m,
                                const Atmosphere& atmosphere);

/// The sun's spread over the DEM at an instant. @exception Error  the CRS cannot be located.
SunSpread sun_spread(const Dem& dem, double unix_seconds, const Atmosphere& atmosphere);

}  // namespace hillshadow
