// ESRA clear-sky beam irradiance, measured DNI series and surface normals (irradiance.hpp).
#include "hillshadow/irradiance.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "hillshadow/error.hpp"
#include "hillshadow/time.hpp"
#include "sun/measured_series.hpp"
#include "sun/surface_normal.hpp"

namespace hillshadow {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

}  // namespace

namespace sun {

std::string trim_field(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::string series_time(double unix_seconds) { return format_iso(unix_seconds, 0); }

std::size_t series_index(const std::vector<double>& times, double t, const std::string& name, const char* what) {
    if (times.empty() || t < times.front() || t > times.back())
        throw Error(name + ": no " + what + " at " + series_time(t) + " (the series covers " +
                    (times.empty() ? std::string("nothing") : series_time(times.front()) + " .. " + series_time(times.back())) +
                    ")");
    return std::size_t(std::lower_bound(times.begin(), times.end(), t) - times.begin());
}

}  // namespace sun

int day_of_year_utc(double unix_seconds) {
    const long days = long(std::floor(unix_seconds / 86400.0));
    // Civil date from days since 1970 (H. Hinnant's civil_from_days), then the day of the year.
    const long z = days + 719468;
    const long era = (z >= 0 ? z : z - 146096) / 146097;
    const long doe = z - era * 146097;
    const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const long doy_march = doe - (365 * yoe + yoe / 4 - yoe / 100);  // days since March 1
    const long y = yoe + era * 400 + (doy_march >= 306 ? 1 : 0);
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    // March 1 is day 60 (61 in a leap year); January and February follow the year's December.
    const long doy = doy_march < 306 ? doy_march + 60 + (leap ? 1 : 0) : doy_march - 306 + 1;
    return int(doy);
}

double esra_eccentricity(int day_of_year) {
    const double day_angle = 2.0 * kPi * double(day_of_year) / 365.25;
    return 1.0 + 0.03344 * std::cos(day_angle - 0.048869);
}

double esra_dni(double elevation_deg, int day_of_year, const EsraClearSky& model) {
    if (!(model.linke > 0) || !std::isfinite(model.linke)) throw UsageError("the Linke turbidity must be > 0");
    if (!(model.solar_constant_wm2 > 0) || !std::isfinite(model.solar_constant_wm2))
        throw UsageError("the solar constant must be > 0");
    if (!(elevation_deg > 0)) return 0.0;
    const double h = elevation_deg * kDeg;
    const double m = std::exp(-model.elevation_m / 8434.5) /
                     (std::sin(h) + 0.50572 * std::pow(elevation_deg + 6.07995, -1.6364));
    const double rayleigh = m <= 20.0
                                ? 1.0 / (6.6296 + m * (1.7513 + m * (-0.1202 + m * (0.0065 - m * 0.00013))))
                                : 1.0 / (10.4 + 0.718 * m);
    return model.solar_constant_wm2 * esra_eccentricity(day_of_year) * std::exp(-0.8662 * model.linke * m * rayleigh);
}

double DniSeries::at(double t) const {
    const std::size_t i = sun::series_index(unix_seconds, t, name, "DNI");
    if (unix_seconds[i] == t) return dni[i];
    const double t0 = unix_seconds[i - 1], t1 = unix_seconds[i];
    if (t1 - t0 > max_gap_seconds)
        throw Error(name + ": a gap in the DNI series from " + sun::series_time(t0) + " to " + sun::series_time(t1) +
                    " around " + sun::series_time(t));
    const double f = (t - t0) / (t1 - t0);
    return dni[i - 1] + f * (dni[i] - dni[i - 1]);
}

DniSeries read_dni_csv(const std::string& path, const std::string& tz) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read the DNI series");
    DniSeries s;
    s.name = path;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string text = sun::trim_field(line);
        if (text.empty() || text[0] == '#') continue;
        const auto comma = text.find(',');
        const std::string where = path + ":" + std::to_string(number) + ": ";
        if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
            throw Error(where + "expected two fields, time,dni");
        const std::string time = sun::trim_field(text.substr(0, comma)), value = sun::trim_field(text.substr(comma + 1));
        if (s.unix_seconds.empty() && time == "time") continue;  // the header row
        double t = 0;
        try {
            t = parse_time(time, tz).unix_seconds;
        } catch (const Error& e) {
            throw Error(where + "bad time '" + time + "': " + e.what());
        }
        char* end = nullptr;
        const double dni = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(dni) || dni < 0)
            throw Error(where + "bad DNI '" + value + "' (expected a number >= 0, W/m2)");
        if (!s.unix_seconds.empty() && !(t > s.unix_seconds.back()))
            throw Error(where + "the times must increase from row to row");
        s.unix_seconds.push_back(t);
        s.dni.push_back(dni);
    }
    if (s.unix_seconds.empty()) throw Error(path + ": no DNI rows");
    return s;
}

namespace sun {

SurfaceNormal::SurfaceNormal(const std::vector<float>& heights, int width, int height, const LightParams& g)
    : h_(heights.data()), width_(width), height_(height) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("surface normals: the heights are not a width x height grid");
    if (!(g.pixel_size_x > 0 && g.pixel_size_y > 0 && g.z_factor > 0 && g.scale > 0))
        throw UsageError("surface normals: pixel sizes, z factor and scale must be > 0");
    kx_ = g.z_factor / g.scale / (8.0 * g.pixel_size_x);
    ky_ = g.z_factor / g.scale / (8.0 * g.pixel_size_y);
}

float SurfaceNormal::neighbour(int r, int c, float centre) const {
    float v;
    if (r >= 0 && r < height_ && c >= 0 && c < width_) {
        v = height_at(r, c);
    } else {
        // Outside the grid, gdaldem's 2a - b across the edge: the missing side reflected
        // through the edge (the centre for a one-pixel-wide grid).
        const int er = std::clamp(r, 0, height_ - 1), ec = std::clamp(c, 0, width_ - 1);
        const int ir = std::clamp(2 * er - r, 0, height_ - 1), ic = std::clamp(2 * ec - c, 0, width_ - 1);
        v = 2 * height_at(er, ec) - height_at(ir, ic);
    }
    return std::isnan(v) ? centre : v;
}

void SurfaceNormal::at_edge(int r, int c, double out[3]) const {
    const float centre = height_at(r, c);
    if (std::isnan(centre)) return nodata(out);
    float w[9];
    for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) w[(dr + 1) * 3 + (dc + 1)] = neighbour(r + dr, c + dc, centre);
    from_window(w, out);
}

}  // namespace sun

std::vector<double> surface_normals(const std::vector<float>& heights, int width, int height,
                                    const PixelWindow& target, const LightParams& g) {
    const sun::SurfaceNormal normal(heights, width, height, g);
    if (!PixelWindow{0, 0, width, height}.contains(target))
        throw Error("surface_normals: the target is not inside the height grid");
    std::vector<double> n(3 * target.pixel_count());
#pragma omp parallel for schedule(static)
    for (int row = 0; row < target.height; ++row)
        for (int col = 0; col < target.width; ++col)
            normal.at(target.y0 + row, target.x0 + col, n.data() + 3 * (std::size_t(row) * target.width + col));
    return n;
}

void sun_vector(double grid_azimuth_deg, double altitude_deg, double out[3]) {
    const double az = grid_azimuth_deg * kDeg, alt = altitude_deg * kDeg;
    out[0] = std::sin(az) * std::cos(alt);
    out[1] = std::cos(az) * std::cos(alt);
    out[2] = std::sin(alt);
}

}  // namespace hillshadow
