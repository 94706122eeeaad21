#include "io/geotiff_georef.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <memory>

#include <geotiff/geotiffio.h>
#include <geotiff/xtiffio.h>

#include "hillshadow/error.hpp"
#include "io/tiff_messages.hpp"
#include "io/tiff_tags.hpp"
#include "sun/crs.hpp"

namespace hillshadow::io {
namespace {

constexpr int kUserDefined = 32767;  // GeoTIFF's KvUserDefined
constexpr int kModelTypeProjected = 1;
constexpr int kModelTypeGeographic = 2;
constexpr int kRasterPixelIsPoint = 2;

struct GtifFreer {
    void operator()(GTIF* gtif) const { GTIFFree(gtif); }
};

// libgeotiff reports malformed key directories through this callback; they are not fatal
// for us (the keys it could parse are still usable), so they are dropped.
void ignore_geotiff_message(GTIF*, int, const char*, ...) {}

GeoTiffTags read_raw_tags(TIFF* tif) {
    GeoTiffTags tags;
    tags.key_directory = get_uint16_array(tif, TIFFTAG_GEOKEYDIRECTORY);
    tags.double_params = get_double_array(tif, TIFFTAG_GEODOUBLEPARAMS);
    tags.ascii_params = get_ascii(tif, TIFFTAG_GEOASCIIPARAMS).value_or("");
    tags.pixel_scale = get_double_array(tif, TIFFTAG_GEOPIXELSCALE);
    tags.tiepoints = get_double_array(tif, TIFFTAG_GEOTIEPOINTS);
    tags.transformation = get_double_array(tif, TIFFTAG_GEOTRANSMATRIX);
    return tags;
}

std::optional<int> short_key(GTIF* gtif, geokey_t key) {
    unsigned short value = 0;
    if (GTIFKeyGetSHORT(gtif, key, &value, 0, 1) != 1) return std::nullopt;
    return int(value);
}

std::optional<std::string> ascii_key(GTIF* gtif, geokey_t key) {
    char text[1024] = {};
    if (GTIFKeyGetASCII(gtif, key, text, int(sizeof text)) <= 0) return std::nullopt;
    std::string value(text);
    // GeoAsciiParams terminates each string with '|'; libgeotiff usually strips it.
    while (!value.empty() && value.back() == '|') value.pop_back();
    return value;
}

bool is_epsg_code(std::optional<int> code) {
    return code && *code != 0 && *code != kUserDefined;
}

std::string citation_of(GTIF* gtif) {
    for (geokey_t key : {GTCitationGeoKey, PCSCitationGeoKey, GeogCitationGeoKey})
        if (auto text = ascii_key(gtif, key); text && !text->empty()) return *text;
    return {};
}

void interpret_geokeys(GTIF* gtif, Georef& georef) {
    const auto model = short_key(gtif, GTModelTypeGeoKey);
    georef.projected = model == kModelTypeProjected;
    georef.geographic = model == kModelTypeGeographic;
    georef.pixel_is_point = short_key(gtif, GTRasterTypeGeoKey) == kRasterPixelIsPoint;

    const auto pcs = short_key(gtif, ProjectedCSTypeGeoKey);
    const auto gcs = short_key(gtif, GeographicTypeGeoKey);
    // A projected CRS is named by its PCS code only: its base GCS code would read as lat/lon.
    if (georef.projected || (!georef.geographic && is_epsg_code(pcs))) {
        if (is_epsg_code(pcs)) georef.epsg = *pcs;
    } else if (is_epsg_code(gcs)) {
        georef.epsg = *gcs;
    }
    // The ellipsoid and the linear unit as libgeotiff reads them, looked up in PROJ's database.
    const sun::DeclaredDatum datum = sun::declared_datum(georef.tags);
    georef.ellipsoid = datum.ellipsoid;
    if (georef.projected) georef.linear_unit_m = datum.linear_unit_m.value_or(1.0);
    georef.citation = citation_of(gtif);
}

}  // namespace

void check_geotransform(const std::array<double, 6>& gt, const std::string& path) {
    const auto number = [](double v) {
        char text[40];
        std::snprintf(text, sizeof text, "%.17g", v);
        return std::string(text);
    };
    for (int i : {0, 3})
        if (!std::isfinite(gt[i]))
            throw Error(path + ": the geotransform's origin " + (i == 0 ? "x" : "y") + " is " + number(gt[i]));
    for (int i : {1, 5}) {
        const char* axis = i == 1 ? "x" : "y";
        const double size = gt[i], origin = gt[i - 1];
        if (size == 0.0) throw Error(path + ": zero pixel size in the geotransform");
        if (!std::isnormal(size))
            throw Error(path + ": degenerate pixel size " + axis + " in the geotransform: " + number(size));
        // Below this, the coordinates of neighbouring pixels (origin + i * size) differ in their
        // last few bits only: no position, distance or light vector could be derived from them.
        if (std::abs(size) < 1e-9 * std::max(1.0, std::abs(origin)))
            throw Error(path + ": degenerate pixel size " + axis + " in the geotransform: " + number(size) +
                        " at an origin of " + number(origin));
    }
}

TiffHandle open_geotiff(const std::string& path) {
    quiet_libtiff();
    return TiffHandle(XTIFFOpen(path.c_str(), "r"));  // XTIFFClose is plain TIFFClose
}

std::optional<std::array<double, 6>> geotransform_of(const GeoTiffTags& tags, bool pixel_is_point,
                                                     const std::string& path) {
    std::array<double, 6> gt{};
    if (tags.pixel_scale.size() >= 2 && tags.tiepoints.size() >= 6) {
        const double sx = tags.pixel_scale[0], sy = tags.pixel_scale[1];
        const double i = tags.tiepoints[0], j = tags.tiepoints[1];
        const double x = tags.tiepoints[3], y = tags.tiepoints[4];
        gt = {x - i * sx, sx, 0.0, y + j * sy, 0.0, -sy};
    } else if (tags.transformation.size() >= 16) {
        const auto& m = tags.transformation;  // 4x4, row-major
        gt = {m[3], m[0], m[1], m[7], m[4], m[5]};
        if (gt[2] != 0.0 || gt[4] != 0.0)
            throw Error(path + ": rotated or sheared geotransform is not supported");
    } else {
        return std::nullopt;
    }
    check_geotransform(gt, path);
    if (pixel_is_point) {
        // GDAL reports the corner of the first pixel, not its centre.
        gt[0] -= gt[1] * 0.5 + gt[2] * 0.5;
        gt[3] -= gt[4] * 0.5 + gt[5] * 0.5;
    }
    return gt;
}

TiffMetadata read_tiff_metadata(const std::string& path) {
    auto tif = open_geotiff(path);
    if (!tif) {
        const std::string why = first_libtiff_error();
        throw Error(path + ": cannot read TIFF tags" + (why.empty() ? "" : ": " + why));
    }
    return read_tiff_metadata(tif.get(), path);
}

TiffMetadata read_tiff_metadata(TIFF* tif, const std::string& path, const Georef* like) {
    TiffMetadata meta;
    meta.gdal_nodata = get_ascii(tif, TIFFTAG_GDAL_NODATA);
    meta.georef.tags = read_raw_tags(tif);
    if (like && meta.georef.tags.same_geokeys(like->tags)) {
        GeoTiffTags own = std::move(meta.georef.tags);
        meta.georef = *like;
        meta.georef.tags = std::move(own);
    } else if (!meta.georef.tags.key_directory.empty()) {
        std::unique_ptr<GTIF, GtifFreer> gtif(GTIFNewEx(tif, ignore_geotiff_message, nullptr));
        if (gtif) interpret_geokeys(gtif.get(), meta.georef);
    }
    meta.georef.geotransform = geotransform_of(meta.georef.tags, meta.georef.pixel_is_point, path);
    return meta;
}

}  // namespace hillshadow::io
