#include "io/tiff_reader.hpp"

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "hillshadow/error.hpp"
#include "io/channel_choice.hpp"
#include "io/geotiff_georef.hpp"
#include "io/tiff_messages.hpp"
#include "io/tiff_pixels.hpp"
#include "io/tiff_sanity.hpp"

namespace hillshadow::io {
namespace {

TiffHandle open_raster(const std::string& path) {
    TiffHandle tif = open_geotiff(path);
    if (!tif) {
        const std::string why = first_libtiff_error();
        throw Error(path + ": not a readable raster" + (why.empty() ? "" : " (" + why + ")"));
    }
    return tif;
}

PixelLayout checked_layout(TIFF* tif, const std::string& path) {
    const PixelLayout layout = pixel_layout(tif);
    if (layout.width == 0 || layout.height == 0 || layout.samples == 0) throw Error(path + ": empty raster");
    // Dem keeps its size in ints.
    if (layout.width > INT_MAX || layout.height > INT_MAX) throw Error(path + ": raster too large");
    return layout;
}

std::optional<double> parse_nodata(const std::string& text, const std::string& path) {
    const char* begin = text.c_str();
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (end == begin || *end != '\0')
        throw Error(path + ": GDAL_NODATA value '" + text + "' is not a number");
    return value;
}

}  // namespace

bool has_tiff_signature(const std::string& path) {
    unsigned char magic[4] = {};
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return false;
    const std::size_t got = std::fread(magic, 1, sizeof magic, file);
    std::fclose(file);
    if (got != sizeof magic) return false;
    // 42: classic TIFF, 43: BigTIFF.
    static const unsigned char kLittle[2][4] = {{'I', 'I', 42, 0}, {'I', 'I', 43, 0}};
    static const unsigned char kBig[2][4] = {{'M', 'M', 0, 42}, {'M', 'M', 0, 43}};
    for (int i = 0; i < 2; ++i)
        if (!std::memcmp(magic, kLittle[i], 4) || !std::memcmp(magic, kBig[i], 4)) return true;
    return false;
}

TiffRaster open_tiff_raster(const std::string& path, const std::string& band, const Georef* like) {
    // The checks run in the order of the messages users know: file, band, sample type, tags.
    TiffRaster r{open_raster(path), {}, 0, {}};
    r.layout = checked_layout(r.tif.get(), path);
    Dem& dem = r.header;
    dem.width = int(r.layout.width);
    dem.height = int(r.layout.height);
    dem.format = "tiff";
    const ChannelChoice choice = choose_channel(Channels{r.layout.samples, {}}, dem.format, band, path);
    dem.channel = choice.label;
    r.channel = choice.index;
    dem.sample_type = sample_type_of(r.layout);
    if (dem.sample_type.empty())
        throw Error(path + ": unsupported sample type " + sample_type_name(r.layout) +
                    " (expected Int16, UInt16, Int32, UInt32, Float32, Float64 or half)");

    TiffMetadata meta = read_tiff_metadata(r.tif.get(), path, like);
    dem.georef = std::move(meta.georef);
    if (meta.gdal_nodata) dem.nodata = parse_nodata(*meta.gdal_nodata, path);
    return r;
}

Dem read_tiff_dem(const std::string& path, const std::string& band) {
    TiffRaster r = open_tiff_raster(path, band);
    Dem dem = std::move(r.header);
    check_tiff_claims(r.tif.get(), r.layout, r.channel, path);
    dem.nodata_count = read_band(r.tif.get(), r.layout, r.channel, dem.nodata, dem.heights, path);
    return dem;
}

}  // namespace hillshadow::io
