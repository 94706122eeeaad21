// The public writing entry points: format resolution, early checks, atomic write_raster.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include <unistd.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "io/atomic_file.hpp"
#include "io/creation_options.hpp"
#include "io/geotiff_writer.hpp"
#include "io/oiio_loader.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

void check_bands(const OutputRaster& raster, const std::string& path) {
    if (raster.width <= 0 || raster.height <= 0 || raster.band_count() == 0)
        throw Error(path + ": cannot write an empty raster");
    const std::size_t pixels = std::size_t(raster.width) * std::size_t(raster.height);
    const bool sizes_ok = raster.type == SampleType::UInt8
        ? std::all_of(raster.bands_u8.begin(), raster.bands_u8.end(), [&](auto& b) { return b.size() == pixels; })
        : std::all_of(raster.bands_f32.begin(), raster.bands_f32.end(), [&](auto& b) { return b.size() == pixels; });
    if (!sizes_ok) throw Error(path + ": band size does not match the raster size");
    if (!raster.band_descriptions.empty() && int(raster.band_descriptions.size()) != raster.band_count())
        throw Error(path + ": one band description per band is needed");
}

// Checked here rather than in the OpenImageIO module, so that a bad request fails without
// loading it. EXR takes any band count and either sample type.
void check_image_output(const OutputRaster& raster, OutputFormat format, const std::string& path) {
    if (format != OutputFormat::PNG) return;
    if (raster.type != SampleType::UInt8)
        throw UsageError(path + ": PNG holds UInt8 data only; use -of GTiff or EXR for Float32");
    if (raster.band_count() > 4)
        throw UsageError(path + ": PNG holds at most 4 bands, not " + std::to_string(raster.band_count()));
}

}  // namespace

OutputFormat resolve_output_format(const std::string& format, const std::string& path) {
    const std::string name = lower(format.empty() ? fs::path(path).extension().string() : format);
    if (name == "gtiff" || name == ".tif" || name == ".tiff") return OutputFormat::GTiff;
    if (name == "exr" || name == ".exr") return OutputFormat::EXR;
    if (name == "png" || name == ".png") return OutputFormat::PNG;
    if (!format.empty())
        throw UsageError("-of " + format + ": unknown output format (expected GTiff, EXR or PNG)");
    throw UsageError("cannot tell the output format of '" + path + "'; use -of GTiff|EXR|PNG");
}

void validate_creation_options(const std::vector<std::string>& options, OutputFormat format) {
    if (options.empty()) return;
    if (format != OutputFormat::GTiff)
        throw UsageError("-co " + options.front() + ": creation options apply to GTiff output only");
    io::parse_gtiff_options(options);
}

void check_output_writable(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(path + ": cannot write: it is a directory");
    const fs::path parent = fs::path(path).parent_path();
    const std::string dir = parent.empty() ? "." : parent.string();
    if (!fs::exists(dir, ec)) throw Error(path + ": cannot write: directory '" + dir + "' does not exist");
    if (!fs::is_directory(dir, ec)) throw Error(path + ": cannot write: '" + dir + "' is not a directory");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw Error(path + ": cannot write: directory '" + dir + "' is not writable");
}

void write_raster(const std::string& path, const OutputRaster& raster, const Georef& georef,
                  const WriteOptions& options) {
    io::write_pending(path, raster, georef, options)->commit();
}

namespace io {

std::unique_ptr<PendingOutput> write_pending(const std::string& path, const OutputRaster& raster,
                                             const Georef& georef, const WriteOptions& options) {
    // Every check runs before the temporary file exists, so a rejected call touches nothing.
    const OutputFormat format = resolve_output_format(options.format, path);
    validate_creation_options(options.creation_options, format);
    check_bands(raster, path);
    const GTiffOptions gtiff = parse_gtiff_options(
        format == OutputFormat::GTiff ? options.creation_options : std::vector<std::string>{});
    if (format == OutputFormat::GTiff) check_gtiff_options_for(raster, gtiff);
    else check_image_output(raster, format, path);
    check_output_writable(path);
    // Loaded before the temporary exists, for the same reason.
    const OiioModule* oiio = format == OutputFormat::GTiff ? nullptr : &oiio_module("cannot write " + path);

    auto pending = std::make_unique<PendingOutput>(path);
    // The OpenImageIO module checks that every byte it was given reached the file (its writers
    // may not report a failed buffered write); libtiff reports every failed write itself.
    if (oiio)
        oiio->write_image(pending->temp_path(), path, raster, format, options);
    else
        write_geotiff(pending->temp_path(), path, raster, georef, options, gtiff);
    pending->verify();
    return pending;
}

}  // namespace io

}  // namespace hillshadow
