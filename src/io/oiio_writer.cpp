#include "io/oiio_writer.hpp"

#include <set>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"

namespace hillshadow::io {
namespace {

using OIIO::TypeDesc;

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    return text;
}

// EXR channels are named: a single band is luminance "Y" (as the DEM inputs are); several
// bands take their descriptions when those are usable names, else B1, B2, ...
std::vector<std::string> exr_channel_names(const OutputRaster& raster) {
    const int bands = raster.band_count();
    if (bands == 1) return {"Y"};
    std::vector<std::string> names = raster.band_descriptions;
    const std::set<std::string> distinct(names.begin(), names.end());
    const bool usable = int(names.size()) == bands && int(distinct.size()) == bands && !distinct.count("");
    if (!usable) {
        names.clear();
        for (int b = 1; b <= bands; ++b) names.push_back(std::string(1, 'B').append(std::to_string(b)));
    }
    return names;
}

OIIO::ImageSpec spec_for(const OutputRaster& raster, OutputFormat format, const WriteOptions& options) {
    const bool exr = format == OutputFormat::EXR;
    OIIO::ImageSpec spec(raster.width, raster.height, raster.band_count(), exr ? TypeDesc::FLOAT : TypeDesc::UINT8);
    if (exr) {
        spec.channelnames = exr_channel_names(raster);
        spec.alpha_channel = -1;  // no band is coverage, whatever its name
        spec.attribute("compression", "zip");
    }
    if (!options.software.empty()) spec.attribute("Software", options.software);
    if (!options.command_line.empty()) spec.attribute("ImageDescription", options.command_line);
    return spec;
}

// Pixel-interleaved copy of the bands, in the sample type OIIO is told about.
template <class Out, class In>
std::vector<Out> interleave(const std::vector<std::vector<In>>& bands, std::size_t pixels) {
    const std::size_t n = bands.size();
    std::vector<Out> out(pixels * n);
    for (std::size_t b = 0; b < n; ++b)
        for (std::size_t i = 0; i < pixels; ++i) out[i * n + b] = static_cast<Out>(bands[b][i]);
    return out;
}

}  // namespace

void write_with_oiio(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                     OutputFormat format, const WriteOptions& options) {
    const char* format_name = format == OutputFormat::EXR ? "openexr" : "png";
    auto out = OIIO::ImageOutput::create(format_name);
    if (!out) throw Error(target + ": cannot write: no " + format_name + " writer (" + one_line(OIIO::geterror()) + ")");
    const OIIO::ImageSpec spec = spec_for(raster, format, options);
    if (!out->open(file_path, spec)) throw Error(target + ": cannot write: " + one_line(out->geterror()));

    const std::size_t pixels = std::size_t(raster.width) * raster.height;
    bool ok = false;
    if (format == OutputFormat::EXR && raster.type == SampleType::Float32)
        ok = out->write_image(TypeDesc::FLOAT, interleave<float>(raster.bands_f32, pixels).data());
    else if (format == OutputFormat::EXR)
        // UInt8 classes become their float values (0..255), not OIIO's normalised 0..1.
        ok = out->write_image(TypeDesc::FLOAT, interleave<float>(raster.bands_u8, pixels).data());
    else
        ok = out->write_image(TypeDesc::UINT8, interleave<std::uint8_t>(raster.bands_u8, pixels).data());
    if (!ok || !out->close()) throw Error(target + ": cannot write: " + one_line(out->geterror()));
}

}  // namespace hillshadow::io
