#include "io/oiio_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"
#include "io/channel_choice.hpp"
#include "io/raster_budget.hpp"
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

// Keeps what the libraries under OpenImageIO print themselves (libpng's "libpng error: ..."
// lines) off stderr while it lives: the command line promises one error line, and OpenImageIO
// records the same reason for geterror(). Reading runs before any other thread could print.
class QuietStderr {
public:
    QuietStderr() {
        std::fflush(stderr);
        saved_ = ::dup(STDERR_FILENO);
        const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            ::dup2(saved_, STDERR_FILENO);
            ::close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int saved_ = -1;
};

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// The OpenImageIO reader for path, chosen by signature, else by extension; "" for none. The
// reader is never left to OpenImageIO's probing, which tries every format it knows on the
// file (and spins forever on some inputs, such as the contents of /dev/urandom).
std::string format_of(const std::string& path) {
    unsigned char magic[8] = {};
    std::ifstream file(path, std::ios::binary);
    file.read(reinterpret_cast<char*>(magic), sizeof magic);
    const std::streamsize got = file.gcount();
    static const unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
    static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    if (got >= 4 && std::memcmp(magic, kExr, 4) == 0) return "openexr";
    if (got >= 8 && std::memcmp(magic, kPng, 8) == 0) return "png";
    const std::string ext = lower_extension(path);
    if (ext == ".exr") return "openexr";
    if (ext == ".png") return "png";
    return "";
}

/// A name from a damaged header, fit for a one-line message: printable ASCII only, at most 40
/// characters (random bytes can hold newlines and control codes).
std::string printable(const std::string& name) {
    std::string out;
    for (char c : name.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
    return name.size() > 40 ? out + "..." : out;
}

// OpenEXR (3.1) believes the sizes in its header: an attribute that claims megabytes past the
// end of a 500-byte file had it allocate 2 GB before failing. Walks the header (of each part)
// first: every attribute must lie inside the file. @return "" or what is wrong.
std::string exr_header_problem(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec || !file) return "";
    unsigned char version[8];
    if (!file.read(reinterpret_cast<char*>(version), 8)) return "a truncated OpenEXR header";
    const bool multipart = version[5] & 0x10;
    const std::size_t name_max = (version[5] & 0x04) ? 255 : 31;  // long-names flag
    auto read_name = [&](std::string& name) {
        name.clear();
        for (char c; file.get(c);) {
            if (c == '\0') return true;
            if (name.size() == name_max) return false;
            name += c;
        }
        return false;
    };
    for (int part = 0;; ++part) {
        std::string name, type;
        int attributes = 0;
        while (true) {
            if (!read_name(name)) return "an unterminated OpenEXR header";
            if (name.empty()) break;  // end of this header
            if (!read_name(type)) return "an unterminated OpenEXR header";
            std::uint32_t bytes = 0;
            unsigned char raw[4];
            if (!file.read(reinterpret_cast<char*>(raw), 4)) return "a truncated OpenEXR header";
            bytes = std::uint32_t(raw[0]) | std::uint32_t(raw[1]) << 8 | std::uint32_t(raw[2]) << 16 |
                    std::uint32_t(raw[3]) << 24;
            const std::uint64_t at = std::uint64_t(file.tellg());
            if (bytes > size || at > size - bytes)
                return "its OpenEXR attribute '" + printable(name) + "' claims " + std::to_string(bytes) +
                       " bytes, past the end of the file";
            file.seekg(std::streamoff(bytes), std::ios::cur);
            ++attributes;
        }
        if (!multipart || attributes == 0) return "";
        if (part > 10000) return "too many OpenEXR parts";
    }
}

std::unique_ptr<OIIO::ImageInput> open_image(const std::string& path) {
    const std::string format = format_of(path);
    if (format.empty()) throw Error(path + ": not a readable raster (not a GeoTIFF, OpenEXR or PNG file)");
    if (format == "openexr")
        if (const std::string problem = exr_header_problem(path); !problem.empty())
            throw Error(path + ": not a readable raster (" + problem + ")");
    // A format name, not a file name: OpenImageIO creates that reader and tries no other.
    auto in = OIIO::ImageInput::create(format);
    if (!in) throw Error(path + ": cannot read: no " + format + " reader (" + first_line(OIIO::geterror()) + ")");
    // A channel flagged as unassociated alpha must not be multiplied into the heights.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageSpec opened;
    if (!in->open(path, opened, config)) {
        const std::string why = first_line(in->geterror());
        throw Error(path + ": not a readable raster (" + (why.empty() ? "not a valid " + format + " file" : why) + ")");
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(path + ": empty raster");
    if (spec.deep) throw Error(path + ": deep images are not supported");
    return in;
}

// The largest expansion of the file's compression (OpenEXR names it in "compression").
double max_ratio(const std::string& format, const OIIO::ImageSpec& spec, std::string& codec) {
    if (format == "png") {
        codec = "PNG (DEFLATE)";
        return kDeflateMaxRatio;
    }
    std::string compression = spec.get_string_attribute("compression", "none");
    codec = "OpenEXR " + compression;
    if (compression == "none") return 1.0;
    if (compression == "rle") return kRunLengthMaxRatio;
    if (compression == "zip" || compression == "zips") return kDeflateMaxRatio;
    // PXR24 packs 32-bit floats into 24 bits before DEFLATE.
    if (compression == "pxr24") return kDeflateMaxRatio * 4.0 / 3.0;
    return kUnknownMaxRatio;
}

// Before the pixels are allocated: the claimed size against the file and the machine.
void check_claimed_size(const std::string& path, const OIIO::ImageInput& in) {
    const OIIO::ImageSpec& spec = in.spec();
    const double width = spec.width, height = spec.height;
    std::error_code ec;
    const double stored = double(std::filesystem::file_size(path, ec));
    std::string codec;
    const double ratio = max_ratio(in.format_name(), spec, codec);
    // Every channel is stored, whichever is read.
    const double decoded = width * height * double(spec.pixel_bytes(true));
    if (!ec) check_expansion(path, width, height, decoded, stored, ratio, codec);
    check_memory_for(path, width, height, kSplitIntoTiles);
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
// OIIO is asked for every channel as stored, which it writes straight into the buffer given:
// a read of one channel, or with a conversion, goes through a temporary of OIIO's that holds
// 256 scanlines whatever the image's height (OIIO 2.4's read_scanlines), 3.3 GB for a 1 KB EXR
// claiming a row of 6.4 million pixels (found by fuzz_oiio). A one-channel image is read into
// the result itself; otherwise a band of about kBandBytes of rows at a time, from which the
// channel is taken out, so that the other channels never all sit in memory at once.
std::vector<unsigned char> read_native_channel(OIIO::ImageInput& in, int channel, TypeDesc type,
                                               const std::string& path) {
    constexpr std::size_t kBandBytes = std::size_t(4) << 20;
    const OIIO::ImageSpec& spec = in.spec();
    const std::size_t width = std::size_t(spec.width), pixel_bytes = spec.pixel_bytes(true);
    const std::size_t sample_bytes = type.size(), row_bytes = width * pixel_bytes;
    const bool whole_pixels = pixel_bytes == sample_bytes;  // the only channel
    std::size_t offset = 0;  // the channel's bytes in a pixel: after the channels before it
    for (int c = 0; c < channel; ++c) offset += spec.channelformat(c).size();
    // Whole rows of tiles for a tiled file (OIIO reads tile-aligned regions).
    const int step = spec.tile_height > 0 ? spec.tile_height : 1;
    const int rows = std::min(spec.height, std::max(step, int(kBandBytes / std::max<std::size_t>(row_bytes, 1)) / step * step));
    std::vector<unsigned char> samples(width * std::size_t(spec.height) * sample_bytes);
    std::vector<unsigned char> band(whole_pixels ? 0 : std::size_t(rows) * row_bytes);
    for (int y = 0; y < spec.height; y += rows) {
        const int y1 = std::min(spec.height, y + rows);
        unsigned char* const into = whole_pixels ? samples.data() + std::size_t(y) * row_bytes : band.data();
        const bool ok =
            spec.tile_width > 0
                ? in.read_tiles(0, 0, spec.x, spec.x + spec.width, spec.y + y, spec.y + y1, spec.z, spec.z + 1, 0,
                                spec.nchannels, TypeDesc::UNKNOWN, into)
                : in.read_scanlines(0, 0, spec.y + y, spec.y + y1, spec.z, 0, spec.nchannels, TypeDesc::UNKNOWN, into);
        // Some readers report a damaged block only as a recorded error, so has_error() decides.
        if (!ok || in.has_error()) {
            const std::string why = first_line(in.geterror());
            throw Error(path + ": cannot read the pixels (truncated or corrupt file?)" +
                        (why.empty() ? "" : ": " + why));
        }
        if (whole_pixels) continue;
        unsigned char* const out = samples.data() + std::size_t(y) * width * sample_bytes;
        for (std::size_t i = 0; i < std::size_t(y1 - y) * width; ++i)
            std::memcpy(out + i * sample_bytes, band.data() + i * pixel_bytes + offset, sample_bytes);
    }
    return samples;
}

}  // namespace

Dem read_with_oiio(const std::string& path, const std::string& band) {
    QuietStderr quiet;
    auto in = open_image(path);
    check_claimed_size(path, *in);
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
