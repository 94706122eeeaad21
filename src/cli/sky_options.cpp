// What `series` and `points` share for the sky's light (cli/sky_options.hpp).
#include "cli/sky_options.hpp"

#include <cmath>
#include <cstdio>

#include "hillshadow/error.hpp"
#include "hillshadow/sun.hpp"

namespace hillshadow::cli {

namespace {

std::optional<double> number_of(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string watts(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

}  // namespace

void add_sky_options(CLI::App* app, SkyOptions& o, CLI::Option* dni) {
    app->add_option("--diffuse-model", o.diffuse_model,
                    "diffuse, global: the sky's radiance model, isotropic, haydavies or perez")
        ->check(CLI::IsMember({"isotropic", "haydavies", "perez"}))
        ->capture_default_str();
    app->add_option("--albedo", o.albedo,
                    "reflected, global: the ground's albedo, a number in [0, 1] or a raster on the DEM's grid")
        ->check(CLI::Validator(
            [](std::string& v) -> std::string {
                if (const auto a = number_of(v)) return *a >= 0 && *a <= 1 ? "" : "the albedo must be in [0, 1]";
                return CLI::ExistingFile(v);
            },
            "A|FILE"))
        ->capture_default_str();
    auto* irradiance = app->add_option(
        "--irradiance", o.irradiance,
        "Measured irradiance instead of the clear sky: a CSV with time and two or three of ghi, dni, dhi (W/m2)");
    irradiance->check(CLI::ExistingFile);
    if (dni) irradiance->excludes(dni);
    app->add_option("--directions", o.directions, "diffuse, reflected, global: the sky view's directions (as skyview)")
        ->check(CLI::Range(1, 3600))
        ->capture_default_str();
}

DiffuseModel diffuse_model_of(const std::string& name) {
    if (name == "isotropic") return DiffuseModel::Isotropic;
    if (name == "haydavies") return DiffuseModel::HayDavies;
    return DiffuseModel::Perez;
}

SkySource::SkySource(const std::string& dni_csv, const std::string& irradiance_csv, double linke,
                     const std::string& tz, double reference_height_m)
    : linke_(linke), height_m_(reference_height_m) {
    if (!dni_csv.empty()) dni_ = std::make_shared<DniSeries>(read_dni_csv(dni_csv, tz));
    if (!irradiance_csv.empty()) irradiance_ = std::make_shared<IrradianceSeries>(read_irradiance_csv(irradiance_csv, tz));
}

double SkySource::dni(double t, double altitude_deg, double height_m) const {
    if (!(altitude_deg > 0)) return 0.0;
    if (dni_) return dni_->at(t);
    if (irradiance_) return complete_irradiance(irradiance_->at(t), altitude_deg).dni;
    EsraClearSky model;
    model.linke = linke_;
    model.elevation_m = height_m;
    return esra_dni(altitude_deg, day_of_year_utc(t), model);
}

SkyIrradiance SkySource::sky(double t, double altitude_deg, double height_m) const {
    if (dni_) throw UsageError("diffuse, reflected and global need the sky's diffuse light: --irradiance or the clear sky, not --dni");
    if (!(altitude_deg > 0)) return {};
    if (irradiance_) return complete_irradiance(irradiance_->at(t), altitude_deg);
    EsraClearSky model;
    model.linke = linke_;
    model.elevation_m = std::isnan(height_m) ? height_m_ : height_m;
    return esra_clear_sky(altitude_deg, day_of_year_utc(t), model);
}

std::string SkySource::closure_report(const std::function<double(double)>& elevation_at) const {
    if (!irradiance_ || irradiance_->rows.empty() || !irradiance_->rows.front().has_ghi ||
        !irradiance_->rows.front().has_dni || !irradiance_->rows.front().has_dhi)
        return "";
    int count = 0;
    std::string first;
    for (std::size_t k = 0; k < irradiance_->rows.size(); ++k) {
        const PartialIrradiance& p = irradiance_->rows[k];
        const double h = elevation_at(irradiance_->unix_seconds[k]);
        const double closure = (h > 0 ? p.dni * std::sin(h * std::acos(-1.0) / 180.0) : 0.0) + p.dhi;
        if (std::fabs(p.ghi - closure) <= 10.0 + 0.05 * p.ghi) continue;
        if (count++ == 0)
            first = "line " + std::to_string(irradiance_->lines[k]) + ": ghi " + watts(p.ghi) + " against dni cos Z + dhi = " +
                    watts(closure);
    }
    if (count == 0) return "";
    return irradiance_->name + ": " + std::to_string(count) +
           " rows break ghi = dni cos Z + dhi by more than 10 W/m2 + 5 % at the DEM centre (first " + first +
           "); the three are used as given";
}

void report_closure(const SkySource& source, const SunContext& sun, const EngineOptions& engine) {
    const std::string report =
        source.closure_report([&](double t) { return solar_position(place_of(sun, t)).elevation_deg; });
    if (!report.empty()) warn(engine, report);
}

void set_dni(std::vector<DayPlan>& days, const SkySource& source) {
    for (DayPlan& d : days)
        for (SeriesSample& s : d.samples) s.dni_wm2 = source.dni(s.unix_seconds, s.altitude_deg, source.reference_height_m());
}

std::function<double(const SeriesSample&, double, double)> earth_dni(std::shared_ptr<const SkySource> source) {
    return [source](const SeriesSample& s, double altitude_deg, double height_m) {
        return source->dni(s.unix_seconds, altitude_deg, height_m);
    };
}

std::function<SkyIrradiance(const SeriesSample&, double, double)> sky_at(std::shared_ptr<const SkySource> source) {
    return [source](const SeriesSample& s, double altitude_deg, double height_m) {
        return source->sky(s.unix_seconds, altitude_deg, height_m);
    };
}

std::vector<float> albedo_values(const std::string& albedo, int input_width, int input_height,
                                 const PixelWindow& window) {
    if (const auto a = number_of(albedo)) return {float(*a)};
    const Dem raster = read_dem(albedo);
    if (raster.width != input_width || raster.height != input_height)
        throw UsageError("--albedo " + albedo + " is " + std::to_string(raster.width) + " x " +
                         std::to_string(raster.height) + " pixels; the DEM's grid is " + std::to_string(input_width) +
                         " x " + std::to_string(input_height));
    std::vector<float> out(window.pixel_count());
    for (int r = 0; r < window.height; ++r)
        for (int c = 0; c < window.width; ++c) {
            const float v = raster.heights[std::size_t(window.y0 + r) * std::size_t(raster.width) + std::size_t(window.x0 + c)];
            if (!std::isnan(v) && !(v >= 0.0f && v <= 1.0f))
                throw UsageError("--albedo " + albedo + ": the value at column " + std::to_string(window.x0 + c) +
                                 ", row " + std::to_string(window.y0 + r) + " is " + std::to_string(v) +
                                 ", outside [0, 1]");
            out[std::size_t(r) * std::size_t(window.width) + std::size_t(c)] = v;
        }
    return out;
}

}  // namespace hillshadow::cli
