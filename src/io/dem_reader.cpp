// read_dem: pixels through OpenImageIO, georeferencing and nodata through libtiff/libgeotiff.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"
#include "hillshadow/raster.hpp"
#include "io/channel_choice.hpp"
#include "io/geotiff_georef.hpp"
#include "io/tiff_messages.hpp"
#include "io/tiff_tile_reader.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;
using OIIO::TypeDesc;

// OIIO piles up one message per failed block; the first line says what went wrong.
std::string first_line(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    return line;
}

void require_regular_file(const std::string& path) {
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (!fs::exists(status)) throw Error(path + ": no such file");
    if (fs::is_directory(status)) throw Error(path + ": is a directory, not a raster");
    if (fs::is_regular_file(status) && fs::file_size(path, ec) == 0)
        throw Error(path + ": empty file, not a raster");
}

std::unique_ptr<OIIO::ImageInput> open_image(const std::string& path) {
    // A band GDAL flagged as unassociated alpha must not be multiplied into the heights.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        const std::string why = first_line(OIIO::geterror());
        if (why.empty() || why.find("could not find a format reader") != std::string::npos)
            throw Error(path + ": not a raster file (no image reader recognises it)");
        throw Error(path + ": not a readable raster (" + why + ")");
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(path + ": empty raster");
    return in;
}

// The names used in Dem::sample_type; "" for the types a DEM is not stored in.
std::string sample_type_name(TypeDesc type) {
    switch (type.basetype) {
        case TypeDesc::INT16: return "int16";
        case TypeDesc::UINT16: return "uint16";
        case TypeDesc::INT32: return "int32";
        case TypeDesc::UINT32: return "uint32";
        case TypeDesc::FLOAT: return "float32";
        case TypeDesc::DOUBLE: return "float64";
        case TypeDesc::HALF: return "half";
        default: return "";
    }
}

template <class T>
bool equals_nodata(T value, double nodata) {
    // GDAL compares a Float32 band with the nodata value rounded to float.
    if constexpr (std::is_same_v<T, float>) return value == static_cast<float>(nodata);
    else return static_cast<double>(value) == nodata;
}

template <class T>
bool is_nan(T value) {
    if constexpr (std::is_integral_v<T>) return false;
    else return std::isnan(static_cast<float>(value));
}

// Converts native samples to float32, turning nodata and NaN into quiet NaN; returns their count.
template <class T>
std::size_t convert_samples(const void* raw, std::size_t n, std::optional<double> nodata,
                            std::vector<float>& out) {
    const T* src = static_cast<const T*>(raw);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const bool has_nodata = nodata && !std::isnan(*nodata);
    std::size_t invalid = 0;
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const T v = src[i];
        if (is_nan(v) || (has_nodata && equals_nodata(v, *nodata))) {
            out[i] = nan;
            ++invalid;
        } else {
            out[i] = static_cast<float>(v);
        }
    }
    return invalid;
}

std::size_t convert_to_float(TypeDesc type, const void* raw, std::size_t n,
                             std::optional<double> nodata, std::vector<float>& out) {
    switch (type.basetype) {
        case TypeDesc::INT16: return convert_samples<std::int16_t>(raw, n, nodata, out);
        case TypeDesc::UINT16: return convert_samples<std::uint16_t>(raw, n, nodata, out);
        case TypeDesc::INT32: return convert_samples<std::int32_t>(raw, n, nodata, out);
        case TypeDesc::UINT32: return convert_samples<std::uint32_t>(raw, n, nodata, out);
        case TypeDesc::FLOAT: return convert_samples<float>(raw, n, nodata, out);
        case TypeDesc::DOUBLE: return convert_samples<double>(raw, n, nodata, out);
        case TypeDesc::HALF: return convert_samples<Imath::half>(raw, n, nodata, out);
        default: return 0;  // unreachable: rejected by sample_type_name
    }
}

// Reads one channel in its own type: asking OIIO for FLOAT would normalise integers to 0..1.
std::vector<unsigned char> read_native_channel(OIIO::ImageInput& in, int channel, TypeDesc type,
                                               const std::string& path) {
    const OIIO::ImageSpec& spec = in.spec();
    std::vector<unsigned char> raw(std::size_t(spec.width) * std::size_t(spec.height) * type.size());
    io::quiet_libtiff();
    const bool ok = in.read_image(0, 0, channel, channel + 1, type, raw.data());
    // OpenImageIO's TIFF reader returns true for a truncated file and only records the failed
    // strips as errors, so has_error() decides. libtiff's own message comes first: with our
    // handler installed, OpenImageIO's text may be stale.
    if (!ok || in.has_error()) {
        std::string why = io::first_libtiff_error();
        if (why.empty()) why = first_line(in.geterror());
        throw Error(path + ": cannot read the pixels (truncated or corrupt file?)" +
                    (why.empty() ? "" : ": " + why));
    }
    return raw;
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

// The channel's samples in their own type, from OpenImageIO or, where it misreads, libtiff.
std::vector<unsigned char> read_channel(OIIO::ImageInput& in, const std::string& format, int channel,
                                        TypeDesc type, const std::string& path) {
    const bool tiled = in.spec().tile_width > 0;
    if (format == "tiff" && io::oiio_misreads_tiff(int(type.size()) * 8, type.is_floating_point(), tiled))
        return io::read_tiled_tiff_channel(path, channel, type.size());
    return read_native_channel(in, channel, type, path);
}

}  // namespace

Dem read_dem(const std::string& path, const std::string& band) {
    require_regular_file(path);
    auto in = open_image(path);
    const OIIO::ImageSpec& spec = in->spec();

    Dem dem;
    dem.width = spec.width;
    dem.height = spec.height;
    dem.format = in->format_name();
    const io::ChannelChoice choice = io::choose_channel(spec, dem.format, band, path);
    dem.channel = choice.label;
    const TypeDesc type = spec.channelformat(choice.index);
    dem.sample_type = sample_type_name(type);
    if (dem.sample_type.empty())
        throw Error(path + ": unsupported sample type " + std::string(type.c_str()) +
                    " (expected Int16, UInt16, Int32, UInt32, Float32, Float64 or half)");

    if (dem.format == "tiff") {  // OpenEXR's attributes are informational only
        io::TiffMetadata meta = io::read_tiff_metadata(path);
        dem.georef = std::move(meta.georef);
        if (meta.gdal_nodata) dem.nodata = parse_nodata(*meta.gdal_nodata, path);
    }
    const auto raw = read_channel(*in, dem.format, choice.index, type, path);
    dem.nodata_count = convert_to_float(type, raw.data(), dem.pixel_count(), dem.nodata, dem.heights);
    return dem;
}

}  // namespace hillshadow
