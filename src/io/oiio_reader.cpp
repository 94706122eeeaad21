#include "io/oiio_reader.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"
#include "io/channel_choice.hpp"
#include "io/sample_convert.hpp"

namespace hillshadow::io {
namespace {

using OIIO::TypeDesc;

// OIIO piles up one message per failed block; the first line says what went wrong.
std::string first_line(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    return line;
}

std::unique_ptr<OIIO::ImageInput> open_image(const std::string& path) {
    // A channel flagged as unassociated alpha must not be multiplied into the heights.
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

// The names used in Dem::sample_type; "" for the types a DEM is not stored in. 8-bit samples
// (an 8-bit PNG) are heights as stored, like every integer type: 0..255, or 0..65535 in a
// 16-bit PNG heightmap; -z and -s scale them.
std::string sample_type_name(TypeDesc type) {
    switch (type.basetype) {
        case TypeDesc::UINT8: return "uint8";
        case TypeDesc::INT8: return "int8";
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
std::size_t convert(const std::vector<unsigned char>& raw, std::vector<float>& out) {
    out.resize(raw.size() / sizeof(T));
    return convert_samples(reinterpret_cast<const T*>(raw.data()), 1, out.size(), std::nullopt, out.data());
}

std::size_t convert_to_float(TypeDesc type, const std::vector<unsigned char>& raw, std::vector<float>& out) {
    switch (type.basetype) {
        case TypeDesc::UINT8: return convert<std::uint8_t>(raw, out);
        case TypeDesc::INT8: return convert<std::int8_t>(raw, out);
        case TypeDesc::INT16: return convert<std::int16_t>(raw, out);
        case TypeDesc::UINT16: return convert<std::uint16_t>(raw, out);
        case TypeDesc::INT32: return convert<std::int32_t>(raw, out);
        case TypeDesc::UINT32: return convert<std::uint32_t>(raw, out);
        case TypeDesc::FLOAT: return convert<float>(raw, out);
        case TypeDesc::DOUBLE: return convert<double>(raw, out);
        case TypeDesc::HALF: return convert<Imath::half>(raw, out);
        default: return 0;  // unreachable: rejected by sample_type_name
    }
}

// Reads one channel in its own type: asking OIIO for FLOAT would normalise integers to 0..1.
std::vector<unsigned char> read_native_channel(OIIO::ImageInput& in, int channel, TypeDesc type,
                                               const std::string& path) {
    const OIIO::ImageSpec& spec = in.spec();
    std::vector<unsigned char> raw(std::size_t(spec.width) * std::size_t(spec.height) * type.size());
    const bool ok = in.read_image(0, 0, channel, channel + 1, type, raw.data());
    // Some readers report a damaged block only as a recorded error, so has_error() decides.
    if (!ok || in.has_error()) {
        const std::string why = first_line(in.geterror());
        throw Error(path + ": cannot read the pixels (truncated or corrupt file?)" +
                    (why.empty() ? "" : ": " + why));
    }
    return raw;
}

}  // namespace

Dem read_with_oiio(const std::string& path, const std::string& band) {
    auto in = open_image(path);
    const OIIO::ImageSpec& spec = in->spec();

    Dem dem;
    dem.width = spec.width;
    dem.height = spec.height;
    dem.format = in->format_name();
    const ChannelChoice choice =
        choose_channel(Channels{spec.nchannels, spec.channelnames}, dem.format, band, path);
    dem.channel = choice.label;
    const TypeDesc type = spec.channelformat(choice.index);
    dem.sample_type = sample_type_name(type);
    if (dem.sample_type.empty())
        throw Error(path + ": unsupported sample type " + std::string(type.c_str()) +
                    " (expected 8-, 16- or 32-bit integers, Float32, Float64 or half)");
    const auto raw = read_native_channel(*in, choice.index, type, path);
    dem.nodata_count = convert_to_float(type, raw, dem.heights);
    return dem;
}

}  // namespace hillshadow::io
