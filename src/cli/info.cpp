// `hillshadow info FILE [--json] [--time ... [--tz ...]]`: what hillshadow reads from a DEM —
// size, type, channel, CRS, geotransform, registration, ground pixel size, centre, meridian
// convergence, nodata and height range — and, with --time, how much the sun's direction varies
// over it.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/json.hpp"
#include "cli/sun_options.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/time.hpp"

namespace hillshadow::cli {

namespace {

struct InfoOptions {
    std::string path, band, time, tz;
    bool json = false;
};

struct HeightRange {
    std::optional<double> min, max;
};

HeightRange height_range(const Dem& dem) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (float h : dem.heights)
        if (!std::isnan(h)) {
            lo = std::min(lo, double(h));
            hi = std::max(hi, double(h));
        }
    if (lo > hi) return {};
    return {lo, hi};
}

struct Facts {
    CrsInfo crs;
    std::optional<DemGeodesy> geo;
    std::string geo_error;
    HeightRange range;
    std::optional<double> sun_azimuth_spread, sun_elevation_spread;
};

std::string crs_text(const Facts& f) {
    if (f.geo) return f.geo->crs_description;
    return f.crs.name;
}

std::optional<std::string> horizontal_unit(const Facts& f) {
    if (!f.crs.horizontal) return std::nullopt;
    return f.crs.horizontal->name;
}

Facts gather(const Dem& dem, const InfoOptions& o) {
    Facts f;
    f.range = height_range(dem);
    f.crs = crs_info(dem.georef);
    if (dem.georef.geotransform && f.crs.declared) {
        try {
            f.geo = dem_geodesy(dem);
        } catch (const Error& e) {
            f.geo_error = e.what();
        }
    }
    if (!o.time.empty()) {
        if (!f.geo) throw UsageError("--time needs a DEM whose CRS can be located: " + o.path);
        const SunSpread d = sun_spread(dem, parse_time(o.time, o.tz).unix_seconds, Atmosphere{});
        f.sun_azimuth_spread = d.azimuth_deg;
        f.sun_elevation_spread = d.elevation_deg;
    }
    return f;
}

std::vector<double> geotransform_of(const Dem& dem) {
    if (!dem.georef.geotransform) return {};
    return {dem.georef.geotransform->begin(), dem.georef.geotransform->end()};
}

void print_json(const Dem& dem, const Facts& f) {
    JsonObject j;
    j.integer("width", dem.width).integer("height", dem.height).string("type", dem.sample_type)
        .string("channel", dem.channel)
        .integer("epsg", dem.georef.epsg ? std::optional<long long>(*dem.georef.epsg) : std::nullopt)
        .string("crs", crs_text(f))
        .string("horizontal_unit", horizontal_unit(f))
        .string("vertical_unit", f.crs.vertical.name);
    if (dem.georef.geotransform) j.numbers("geotransform", geotransform_of(dem), 17);
    else j.string("geotransform", std::nullopt);
    j.string("registration", dem.georef.geotransform ? std::optional<std::string>(dem.georef.pixel_is_point ? "point" : "area") : std::nullopt);
    if (f.geo) j.numbers("pixel_size_m", {f.geo->pixel.x, f.geo->pixel.y}, 15);
    else j.string("pixel_size_m", std::nullopt);
    j.number("center_lat", f.geo ? std::optional<double>(f.geo->center.lat_deg) : std::nullopt, 15)
        .number("center_lon", f.geo ? std::optional<double>(f.geo->center.lon_deg) : std::nullopt, 15)
        .number("convergence", f.geo ? std::optional<double>(f.geo->convergence_deg) : std::nullopt, 15)
        .number("nodata", dem.nodata, 17)
        .integer("nodata_count", (long long)dem.nodata_count)
        .number("min", f.range.min, 17)
        .number("max", f.range.max, 17);
    if (f.sun_azimuth_spread)
        j.number("sun_azimuth_spread", f.sun_azimuth_spread, 6).number("sun_elevation_spread", f.sun_elevation_spread, 6);
    std::printf("%s\n", j.str().c_str());
}

void print_text(const std::string& path, const Dem& dem, const Facts& f) {
    std::printf("file          %s\n", path.c_str());
    std::printf("size          %d x %d\n", dem.width, dem.height);
    std::printf("type          %s, channel %s\n", dem.sample_type.c_str(), dem.channel.c_str());
    std::printf("crs           %s\n", crs_text(f).c_str());
    std::printf("units         x, y: %s; heights: %s%s\n",
                f.crs.horizontal ? f.crs.horizontal->name.c_str() : "unknown", f.crs.vertical.name.c_str(),
                f.crs.vertical_declared ? "" : " (assumed)");
    if (dem.georef.geotransform) {
        const auto& g = *dem.georef.geotransform;
        std::printf("geotransform  %.17g, %.17g, %.17g, %.17g, %.17g, %.17g\n", g[0], g[1], g[2], g[3], g[4], g[5]);
        std::printf("registration  %s\n", dem.georef.pixel_is_point ? "PixelIsPoint" : "PixelIsArea");
    } else {
        std::printf("geotransform  none\n");
    }
    if (f.geo) {
        std::printf("pixel size    %.6f x %.6f m (%s)\n", f.geo->pixel.x, f.geo->pixel.y, f.geo->pixel.source.c_str());
        std::printf("centre        %.9f, %.9f (lat, lon)\n", f.geo->center.lat_deg, f.geo->center.lon_deg);
        std::printf("convergence   %.9f deg\n", f.geo->convergence_deg);
    } else if (!f.geo_error.empty()) {
        std::printf("centre        unknown: %s\n", f.geo_error.c_str());
    }
    if (dem.nodata) std::printf("nodata        %.17g (%zu cells)\n", *dem.nodata, dem.nodata_count);
    else std::printf("nodata        none declared (%zu NaN cells)\n", dem.nodata_count);
    if (f.range.min) std::printf("heights       %.17g .. %.17g\n", *f.range.min, *f.range.max);
    if (f.sun_azimuth_spread)
        std::printf("sun spread    azimuth %.4f deg, elevation %.4f deg between the corners and the centre\n",
                    *f.sun_azimuth_spread, *f.sun_elevation_spread);
}

int run_info(const InfoOptions& o) {
    const Dem dem = read_dem(o.path, o.band);
    check_on_earth(dem, o.path);
    const Facts f = gather(dem, o);
    if (o.json) print_json(dem, f);
    else print_text(o.path, dem, f);
    return 0;
}

}  // namespace

Command setup_info(CLI::App& parent) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* app = parent.add_subcommand("info", "What hillshadow reads from a DEM: georeferencing, ground pixel size, centre, convergence, nodata, heights");
    app->add_option("INPUT", o->path, "Input DEM (GeoTIFF or OpenEXR)")->required();
    app->add_option("-b,--band", o->band, "Band number (1-based) or EXR channel name");
    app->add_option("--time", o->time, "Also report how much the sun's direction varies over the DEM at this instant");
    app->add_option("--tz", o->tz, "IANA time zone of a local --time");
    app->add_flag("--json", o->json, "One JSON object on stdout");
    return {app, [o] { return run_info(*o); }};
}

}  // namespace hillshadow::cli
