// hillshadow — the sky's light: diffuse and ground-reflected irradiance on the terrain's own
// tilted surface, seen through the terrain's horizon (beam: irradiance.hpp, series.hpp).
//
// Conventions:
//  * Irradiances in W/m^2 (GHI global horizontal, DNI direct normal, DHI diffuse horizontal),
//    angles in degrees, the solar elevation the refracted one the sun's position gives (its
//    zenith Z = 90 - elevation). A sun at or below the horizon brings nothing (as r.sun).
//  * Clear sky: ESRA (Rigollier, Bauer, Wald 2000, as GRASS r.sun, Hofierka and Suri 2002):
//    DNI esra_dni (irradiance.hpp); DHI = G0 Tn(T_LK) Fd(h), G0 = I0 eps(j) the extraterrestrial
//    normal irradiance, Tn = -0.015843 + 0.030543 T + 0.0003797 T^2,
//    Fd = A1 + A2 sin h + A3 sin^2 h, A1 = max(0.26463 - 0.061581 T + 0.0031408 T^2, 0.0022/Tn),
//    A2 = 2.04020 + 0.018945 T - 0.011161 T^2, A3 = -1.3025 + 0.039231 T + 0.0085079 T^2;
//    GHI = DNI sin h + DHI.
//  * Closure (a measured series with two of the three): GHI = DNI cos Z + DHI; a derived DNI is
//    (GHI - DHI) / cos Z, 0 where Z > 88 degrees (pvlib's zenith_threshold_for_zero_dni: the
//    division amplifies the measurement error near the horizon), a derived DHI or DNI never < 0.
//  * Sky models, on a surface of slope S whose unit normal makes cos(theta) with the sun, with
//    V its obstructed sky view (horizon.hpp, SkyView::skyfactor; (1 + cos S) / 2 for an open
//    plane), B the open part of Perez's horizon band (SkyView::horizon_band; 1 for an open
//    plane) and lit the beam's exact shadow state (0 or 1):
//      isotropic  D = DHI V
//      haydavies  D = DHI [(1 - AI) V + AI Rb lit],    AI = DNI / G0,
//                 Rb = max(0, cos theta) / max(cos Z, 0.01745)           (Hay and Davies 1980)
//      perez      D = DHI [(1 - F1) V + F1 a / b lit + F2 B sin S],
//                 a = max(0, cos theta), b = max(cos Z, cos 85 deg), F1 = max(0, F11 + F12 Delta
//                 + F13 Z), F2 = F21 + F22 Delta + F23 Z (Z in radians) from the sky clearness
//                 eps = ((DHI + DNI) / DHI + 1.041 Z^3) / (1 + 1.041 Z^3) binned at 1.065, 1.23,
//                 1.5, 1.95, 2.8, 4.5, 6.2, Delta = DHI m / G0, m the relative air mass of
//                 Kasten and Young 1989, the 'allsitescomposite1990' coefficients (Perez et al.
//                 1990, Solar Energy 44(5), table 6)
//    which on an open plane (V = (1 + cos S)/2, B = 1, lit = 1) are pvlib's isotropic, haydavies
//    and perez (get_total_irradiance) term for term, except pvlib's clamp of Perez's total at
//    0, which is left out so that the terms add up over samples (over every bin, zenith angle,
//    Delta up to 0.6 and sun azimuth, it binds only on slopes steeper than 61 degrees with the
//    sun behind them, where a negative F2 sin S outweighs the rest).
//  * Ground-reflected: R = albedo GHI (1 - V): the part of the surface's view that is not sky,
//    taken as ground that reflects, lambertian, the GHI of an open horizontal surface with the
//    pixel's own albedo, once (no inter-reflection). On an open plane that is pvlib's
//    get_ground_diffuse, albedo GHI (1 - cos S)/2 (and r.sun's).
//  * Errors: hillshadow::UsageError for bad parameters, hillshadow::Error for unreadable or
//    malformed files (with the line number).
#pragma once

#include <string>
#include <vector>

#include "hillshadow/irradiance.hpp"

namespace hillshadow {

enum class DiffuseModel { Isotropic, HayDavies, Perez };

/// "isotropic", "haydavies", "perez" (the --diffuse-model spellings).
const char* diffuse_model_name(DiffuseModel m);

/// The irradiances of the sky at one instant, W/m^2.
struct SkyIrradiance {
    double ghi = 0, dni = 0, dhi = 0;
};

/// G0 = I0 eps(j): the extraterrestrial normal irradiance of ESRA (irradiance.hpp).
double extraterrestrial_normal(int day_of_year, double solar_constant_wm2 = 1367.0);

/// Kasten and Young 1989's relative air mass (not corrected for pressure) at a solar elevation
/// (degrees, > 0): 1 / (sin h + 0.50572 (h + 6.07995)^-1.6364).
double relative_air_mass(double elevation_deg);

/// ESRA's clear-sky DHI. @exception UsageError as esra_dni.
double esra_dhi(double elevation_deg, int day_of_year, const EsraClearSky& model);

/// ESRA's clear sky: DNI, DHI and GHI (0 with the sun at or below the horizon).
SkyIrradiance esra_clear_sky(double elevation_deg, int day_of_year, const EsraClearSky& model);

/// The three irradiances from whichever are given (the conventions' closure); all three given
/// are taken as they are. The sun at or below the horizon gives 0.
struct PartialIrradiance {
    double ghi = 0, dni = 0, dhi = 0;
    bool has_ghi = false, has_dni = false, has_dhi = false;
};
SkyIrradiance complete_irradiance(const PartialIrradiance& p, double elevation_deg);

/// The model's coefficients at one instant: sky diffuse = isotropic V + circumsolar a lit +
/// horizon B sin S (a = max(0, cos theta); the conventions' formulas, DHI folded in).
struct DiffuseTerms {
    double isotropic = 0, circumsolar = 0, horizon = 0;
};
DiffuseTerms diffuse_terms(DiffuseModel model, const SkyIrradiance& sky, double elevation_deg, double dni_extra);

/// The sky diffuse irradiance of a surface (W/m^2): terms applied to its sky view V, horizon
/// band view `band` (B sin S), and max(0, cos theta) if lit, else 0.
inline double sky_diffuse(const DiffuseTerms& t, double sky_view, double band, double lit_cos_incidence) {
    return t.isotropic * sky_view + t.circumsolar * lit_cos_incidence + t.horizon * band;
}

/// A measured series of two or three of GHI, DNI and DHI (W/m^2), linearly interpolated.
struct IrradianceSeries {
    std::vector<double> unix_seconds;
    std::vector<PartialIrradiance> rows;
    std::vector<int> lines;  ///< each row's line in the file (for messages)
    std::string name;
    double max_gap_seconds = 3 * 3600.0;  ///< as DniSeries

    /// The columns given at t. @exception Error t outside the series or inside a gap.
    PartialIrradiance at(double t) const;
};

/// Reads a CSV with a header naming `time` and two or three of `ghi`, `dni`, `dhi` (any order,
/// any case; other columns are ignored): times ISO 8601 (with Z or an offset: that instant;
/// without: local to tz), values numbers >= 0. @exception Error unreadable file, a header
/// without them, a bad row (with its line), times not increasing, no row.
IrradianceSeries read_irradiance_csv(const std::string& path, const std::string& tz = "");

}  // namespace hillshadow
