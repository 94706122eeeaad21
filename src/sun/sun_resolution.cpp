// The step from a sun request to the engine's grid azimuth and altitude (sun_resolution.hpp):
// SPA at the place, the meridian convergence there, and what the one-sun model leaves out.
#include "hillshadow/sun_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"

namespace hillshadow {

namespace {

/// Above this spread between the corners and the centre, one sun for the DEM is worth a warning.
constexpr double kSpreadWarningDeg = 0.5;

std::string fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

std::optional<DemGeodesy> try_geodesy(const Dem& dem) {
    if (!dem.georef.geotransform || !crs_info(dem.georef).declared) return std::nullopt;
    try {
        return dem_geodesy(dem);
    } catch (const Error&) {
        return std::nullopt;
    }
}

double angle_difference(double a, double b) { return std::abs(std::fmod(a - b + 540.0, 360.0) - 180.0); }

void warn_of_spread(const SunSpread& d, std::vector<std::string>& warnings) {
    const double worst = std::max(d.azimuth_deg, d.elevation_deg);
    if (worst > kSpreadWarningDeg)
        warnings.push_back("the sun's direction varies across this DEM by up to " + fixed(worst, 2) + " deg (azimuth " +
                           fixed(d.azimuth_deg, 2) + ", elevation " + fixed(d.elevation_deg, 2) +
                           "); one sun vector is used for the whole DEM");
}

/// The place of an instant's sun: the request's, else the DEM centre. A declared CRS that PROJ
/// cannot locate is an input error in the words of the geodesy.
GeoPoint place_of(const Dem& dem, const std::string& path, const SunRequest& request,
                  const std::optional<DemGeodesy>& geo) {
    if (request.lat_deg && request.lon_deg) return {*request.lat_deg, *request.lon_deg};
    if (geo) return geo->center;
    if (dem.georef.geotransform && crs_info(dem.georef).declared) {
        try {
            dem_geodesy(dem);
        } catch (const Error& e) {
            throw Error(path + ": " + e.what());
        }
    }
    throw UsageError("cannot locate the centre of '" + path +
                     "' on the Earth (no usable CRS): give --lat/--lon (and --convergence)");
}

ResolvedSun sun_from_time(const Dem& dem, const std::string& path, const SunRequest& request,
                          std::vector<std::string>& warnings) {
    const std::optional<DemGeodesy> geo = try_geodesy(dem);
    const GeoPoint place = place_of(dem, path, request, geo);
    const SolarPosition p =
        solar_position_at(*request.unix_seconds, place.lat_deg, place.lon_deg, centre_height_m(dem), request.atmosphere);
    ResolvedSun r;
    r.unix_seconds = request.unix_seconds;
    r.true_azimuth_deg = p.azimuth_deg;
    r.altitude_deg = p.elevation_deg;
    r.convergence_deg = request.convergence_deg ? request.convergence_deg
                        : geo                   ? std::optional<double>(geo->convergence_deg)
                                                : std::nullopt;
    if (!r.convergence_deg) warnings.push_back("no CRS: assuming grid north is true north (give --convergence)");
    r.grid_azimuth_deg = grid_azimuth_from_true(p.azimuth_deg, r.convergence_deg.value_or(0.0));
    if (geo) {
        r.spread = sun_spread(dem, *request.unix_seconds, request.atmosphere);
        if (request.warn_of_spread) warn_of_spread(*r.spread, warnings);
    }
    return r;
}

ResolvedSun sun_from_true_azimuth(const Dem& dem, const std::string& path, double azimuth_deg, double altitude_deg,
                                  std::optional<double> convergence, std::vector<std::string>& warnings) {
    ResolvedSun r;
    r.altitude_deg = altitude_deg;
    if (!convergence)
        if (const auto geo = try_geodesy(dem)) convergence = geo->convergence_deg;
    if (!convergence) {
        warnings.push_back("'" + path + "' has no usable CRS: --azimuth is taken as a grid azimuth");
        r.grid_azimuth_deg = azimuth_deg;
        return r;
    }
    r.true_azimuth_deg = azimuth_deg;
    r.convergence_deg = convergence;
    r.grid_azimuth_deg = grid_azimuth_from_true(azimuth_deg, *convergence);
    return r;
}

}  // namespace

ResolvedSun resolve_sun(const Dem& dem, const std::string& path, const SunRequest& request, bool with_default,
                        std::vector<std::string>& warnings) {
    ResolvedSun r;
    if (request.unix_seconds) {
        r = sun_from_time(dem, path, request, warnings);
    } else if (request.azimuth_deg || request.grid_azimuth_deg) {
        // gdaldem's default altitude (45) where a default light exists, else it is required.
        if (!request.altitude_deg && !with_default)
            throw UsageError("--altitude is required with --azimuth or --grid-azimuth");
        const double altitude = request.altitude_deg.value_or(r.altitude_deg);
        if (request.azimuth_deg) {
            r = sun_from_true_azimuth(dem, path, *request.azimuth_deg, altitude, request.convergence_deg, warnings);
        } else {
            r.grid_azimuth_deg = *request.grid_azimuth_deg;
            r.altitude_deg = altitude;
        }
    } else if (request.altitude_deg && with_default) {
        r.altitude_deg = *request.altitude_deg;
    } else if (!with_default) {
        throw UsageError("give the sun as --azimuth (or --grid-azimuth) and --altitude, or as --time");
    }
    if (r.altitude_deg <= 0.0)
        warnings.push_back("the sun is at or below the horizon (altitude " + fixed(r.altitude_deg, 2) +
                           " deg): every pixel is in shadow");
    return r;
}

double centre_height_m(const Dem& dem) {
    double h = dem.heights[std::size_t(dem.height / 2) * dem.width + dem.width / 2];
    if (std::isnan(h)) {
        // A void at the centre: the mean valid height, not sea level (which would change the
        // ESRA beam of every pixel by percents on a mountain DEM).
        double sum = 0.0;
        std::size_t valid = 0;
        for (float c : dem.heights)
            if (!std::isnan(c)) {
                sum += c;
                ++valid;
            }
        h = valid ? sum / double(valid) : 0.0;
    }
    return h / height_units_per_metre(dem.georef);
}

SolarPosition solar_position_at(double unix_seconds, double lat_deg, double lon_deg, double elevation_m,
                                const Atmosphere& atmosphere) {
    SolarInput in;
    in.unix_seconds = unix_seconds;
    in.latitude_deg = lat_deg;
    in.longitude_deg = lon_deg;
    in.elevation_m = elevation_m;
    in.pressure_mbar = atmosphere.pressure_mbar;
    in.temperature_c = atmosphere.temperature_c;
    in.delta_t_s = atmosphere.delta_t_s;
    return solar_position(in);
}

SunSpread sun_spread(const Dem& dem, double unix_seconds, const Atmosphere& atmosphere) {
    const double height = centre_height_m(dem);
    const auto at = [&](double col, double row) {
        const GeoPoint p = pixel_to_geographic(dem, col, row);
        return solar_position_at(unix_seconds, p.lat_deg, p.lon_deg, height, atmosphere);
    };
    const SolarPosition centre = at(dem.width / 2.0, dem.height / 2.0);
    SunSpread d;
    for (double col : {0.0, double(dem.width)})
        for (double row : {0.0, double(dem.height)}) {
            const SolarPosition c = at(col, row);
            d.azimuth_deg = std::max(d.azimuth_deg, angle_difference(c.azimuth_deg, centre.azimuth_deg));
            d.elevation_deg = std::max(d.elevation_deg, std::abs(c.elevation_deg - centre.elevation_deg));
        }
    return d;
}

}  // namespace hillshadow
