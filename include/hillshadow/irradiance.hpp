// hillshadow — direct-beam irradiance: a clear-sky model of the direct normal irradiance (DNI),
// measured DNI series, and the incidence of the sun on the terrain surface.
//
// Conventions:
//  * DNI in W/m^2, energies in Wh/m^2, times UTC seconds since 1970.
//  * Clear sky: the ESRA beam model (Rigollier, Bauer, Wald, "On the clear sky model of the
//    ESRA", Solar Energy 68(1), 2000, eqs. as used by GRASS r.sun, Hofierka & Suri 2002):
//      DNI = I0 * eps(j) * exp(-0.8662 * T_LK * m * dR(m))
//    with I0 the solar constant (1367), eps(j) = 1 + 0.03344 cos(2 pi j / 365.25 - 0.048869)
//    (j the day of the year, 1..366), T_LK the Linke turbidity (air mass 2), the relative
//    optical air mass corrected for the site height z (metres)
//      m = exp(-z / 8434.5) / (sin h + 0.50572 (h_deg + 6.07995)^-1.6364)
//    with h the refracted solar elevation (the solar position's, which includes refraction,
//    so ESRA's own refraction formula is not applied again), and the Rayleigh optical thickness
//      dR(m) = 1 / (6.6296 + 1.7513 m - 0.1202 m^2 + 0.0065 m^3 - 0.00013 m^4)   (m <= 20)
//      dR(m) = 1 / (10.4 + 0.718 m)                                             (m > 20).
//    DNI is 0 with the sun at or below the horizon.
//  * Surface normals: the Horn gradient of `relief` (gdaldem's, Horn's 3x3 window, its edge
//    completion as -compute_edges and nodata neighbours replaced by the centre), in ground
//    lengths: dz/dx = z_factor / scale * gradient / pixel size. Components east (x, columns),
//    north (grid up, -rows) and up.
//  * Errors: hillshadow::UsageError for bad parameters, hillshadow::Error for unreadable or
//    malformed files (with the line number).
#pragma once

#include <string>
#include <vector>

#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow {

struct EsraClearSky {
    double linke = 3.0;                 ///< Linke turbidity factor T_LK (air mass 2), > 0
    double solar_constant_wm2 = 1367.0; ///< I0
    double elevation_m = 0.0;           ///< site height z for the air mass correction
};

/// Day of the year (1..366) of a UTC instant.
int day_of_year_utc(double unix_seconds);

/// ESRA's eccentricity correction eps(j).
double esra_eccentricity(int day_of_year);

/// ESRA clear-sky DNI for a refracted solar elevation (degrees) on a day of the year.
/// @exception UsageError linke or the solar constant not > 0.
double esra_dni(double elevation_deg, int day_of_year, const EsraClearSky& model);

/// A measured DNI time series, linearly interpolated. Rows strictly increasing in time.
struct DniSeries {
    std::vector<double> unix_seconds;
    std::vector<double> dni;
    std::string name;  ///< for messages
    double max_gap_seconds = 3 * 3600.0;  ///< rows farther apart than this are a gap

    /// DNI at t. @exception Error t outside the series, or between two rows farther apart
    ///            than max_gap_seconds.
    double at(double t) const;
};

/// Reads `time,dni` rows (a header row first; times ISO 8601, with an offset or local to tz;
/// DNI >= 0, W/m^2). @exception Error unreadable file, bad row (with its line number), times
///            not increasing, fewer than one row.
DniSeries read_dni_csv(const std::string& path, const std::string& tz = "");

/// Unit surface normals (east, north, up; 3 doubles per pixel) of the pixels of target inside
/// a width x height grid, from the 3x3 window in the whole grid; NaN where the pixel is nodata.
/// ground.pixel_size_x/y, z_factor and scale are used (not the sun direction).
std::vector<double> surface_normals(const std::vector<float>& heights, int width, int height,
                                    const PixelWindow& target, const LightParams& ground);

/// The unit vector toward the sun (east, north, up) for a grid azimuth and an altitude.
void sun_vector(double grid_azimuth_deg, double altitude_deg, double out[3]);

}  // namespace hillshadow
