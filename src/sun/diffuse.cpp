// The sky's diffuse light and its models (include/hillshadow/diffuse.hpp gives the formulas
// and their sources). Pure arithmetic.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hillshadow/diffuse.hpp"
#include "hillshadow/error.hpp"

namespace hillshadow {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Perez et al. 1990, table 6 ('allsitescomposite1990'): per clearness bin F11, F12, F13 and
/// F21, F22, F23.
constexpr double kPerezF1[8][3] = {{-0.008, 0.588, -0.062}, {0.130, 0.683, -0.151}, {0.330, 0.487, -0.221},
                                   {0.568, 0.187, -0.295},  {0.873, -0.392, -0.362}, {1.132, -1.237, -0.412},
                                   {1.060, -1.600, -0.359}, {0.678, -0.327, -0.250}};
constexpr double kPerezF2[8][3] = {{-0.060, 0.072, -0.022}, {-0.019, 0.066, -0.029}, {0.055, -0.064, -0.026},
                                   {0.109, -0.152, -0.014}, {0.226, -0.462, 0.001},  {0.288, -0.823, 0.056},
                                   {0.264, -1.127, 0.131},  {0.156, -1.377, 0.251}};
/// The upper edges of the clearness bins 0..6 (bin 7 is the rest).
constexpr double kClearnessEdges[7] = {1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2};

int clearness_bin(double eps) {
    int bin = 0;
    while (bin < 7 && eps >= kClearnessEdges[bin]) ++bin;
    return bin;
}

DiffuseTerms perez_terms(const SkyIrradiance& sky, double elevation_deg, double dni_extra) {
    const double z = (90.0 - elevation_deg) * kDeg;
    const double kz3 = 1.041 * z * z * z;
    // A sky without diffuse light has nothing to distribute (pvlib's eps is then infinite).
    if (!(sky.dhi > 0)) return {};
    const double eps = ((sky.dhi + sky.dni) / sky.dhi + kz3) / (1.0 + kz3);
    const double delta = sky.dhi * relative_air_mass(elevation_deg) / dni_extra;
    const int bin = clearness_bin(eps);
    const double* f1 = kPerezF1[bin];
    const double* f2 = kPerezF2[bin];
    const double F1 = std::max(0.0, f1[0] + f1[1] * delta + f1[2] * z);
    const double F2 = f2[0] + f2[1] * delta + f2[2] * z;
    const double b = std::max(std::cos(z), std::cos(85.0 * kDeg));
    return {sky.dhi * (1.0 - F1), sky.dhi * F1 / b, sky.dhi * F2};
}

}  // namespace

const char* diffuse_model_name(DiffuseModel m) {
    switch (m) {
        case DiffuseModel::Isotropic: return "isotropic";
        case DiffuseModel::HayDavies: return "haydavies";
        default: return "perez";
    }
}

double extraterrestrial_normal(int day_of_year, double solar_constant_wm2) {
    return solar_constant_wm2 * esra_eccentricity(day_of_year);
}

double relative_air_mass(double elevation_deg) {
    return 1.0 / (std::sin(elevation_deg * kDeg) + 0.50572 * std::pow(elevation_deg + 6.07995, -1.6364));
}

double esra_dhi(double elevation_deg, int day_of_year, const EsraClearSky& model) {
    esra_dni(45.0, day_of_year, model);  // the same parameter checks
    if (!(elevation_deg > 0)) return 0.0;
    const double T = model.linke, sh = std::sin(elevation_deg * kDeg);
    const double tn = -0.015843 + T * (0.030543 + 0.0003797 * T);
    const double a1_fit = 0.26463 + T * (-0.061581 + 0.0031408 * T);
    const double a1 = a1_fit * tn < 0.0022 ? 0.0022 / tn : a1_fit;
    const double a2 = 2.04020 + T * (0.018945 - 0.011161 * T);
    const double a3 = -1.3025 + T * (0.039231 + 0.0085079 * T);
    const double fd = a1 + a2 * sh + a3 * sh * sh;
    return std::max(0.0, extraterrestrial_normal(day_of_year, model.solar_constant_wm2) * tn * fd);
}

SkyIrradiance esra_clear_sky(double elevation_deg, int day_of_year, const EsraClearSky& model) {
    SkyIrradiance s;
    s.dni = esra_dni(elevation_deg, day_of_year, model);
    s.dhi = esra_dhi(elevation_deg, day_of_year, model);
    s.ghi = elevation_deg > 0 ? s.dni * std::sin(elevation_deg * kDeg) + s.dhi : 0.0;
    return s;
}

SkyIrradiance complete_irradiance(const PartialIrradiance& p, double elevation_deg) {
    if (!(elevation_deg > 0)) return {};
    const double cos_z = std::sin(elevation_deg * kDeg);
    SkyIrradiance s{p.ghi, p.dni, p.dhi};
    if (!p.has_dni) s.dni = elevation_deg < 2.0 ? 0.0 : std::max(0.0, (p.ghi - p.dhi) / cos_z);
    if (!p.has_dhi) s.dhi = std::max(0.0, p.ghi - p.dni * cos_z);
    if (!p.has_ghi) s.ghi = p.dni * cos_z + p.dhi;
    return s;
}

DiffuseTerms diffuse_terms(DiffuseModel model, const SkyIrradiance& sky, double elevation_deg, double dni_extra) {
    if (!(elevation_deg > 0)) return {};
    if (!(dni_extra > 0)) throw UsageError("the extraterrestrial irradiance must be > 0");
    switch (model) {
        case DiffuseModel::Isotropic: return {sky.dhi, 0.0, 0.0};
        case DiffuseModel::HayDavies: {
            const double ai = sky.dni / dni_extra;
            const double rb_denominator = std::max(std::sin(elevation_deg * kDeg), 0.01745);
            // pvlib clamps the isotropic part at 0 (an anisotropy index above 1 is no sky).
            return {std::max(0.0, sky.dhi * (1.0 - ai)), sky.dhi * ai / rb_denominator, 0.0};
        }
        default: return perez_terms(sky, elevation_deg, dni_extra);
    }
}

}  // namespace hillshadow
