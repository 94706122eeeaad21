// hillshadow — writing rasters, atomically.
//
// Conventions:
//  * Every output is written to a temporary file in the target directory and renamed into
//    place only when complete. A failed run, an exception or SIGINT/SIGTERM/SIGHUP (after
//    install_interrupt_cleanup()) leaves no partial file behind.
//  * GeoTIFF outputs carry the input's georeferencing verbatim (every GeoKey, the model tags)
//    and declare their own nodata value with the GDAL_NODATA tag, so `gdalinfo` shows the same
//    CRS and geotransform as for the input DEM.
//  * Errors: hillshadow::Error, one line naming the file; UsageError for bad -of / -co values.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hillshadow/raster.hpp"

namespace hillshadow {

enum class SampleType { UInt8, Float32 };

/// An output raster: one or more bands of one sample type, row-major, row 0 on top.
struct OutputRaster {
    int width = 0;
    int height = 0;
    SampleType type = SampleType::UInt8;
    std::vector<std::vector<std::uint8_t>> bands_u8;   ///< used when type == UInt8
    std::vector<std::vector<float>> bands_f32;         ///< used when type == Float32
    std::vector<std::string> band_descriptions;        ///< empty, or one per band
    std::optional<double> nodata;                      ///< declared nodata of the output

    int band_count() const {
        return type == SampleType::UInt8 ? int(bands_u8.size()) : int(bands_f32.size());
    }

    /// A Byte raster of width x height with `bands` (possibly none yet) and declared nodata.
    static OutputRaster bytes(int width, int height, std::vector<std::vector<std::uint8_t>> bands,
                              double nodata) {
        OutputRaster r;
        r.width = width;
        r.height = height;
        r.type = SampleType::UInt8;
        r.bands_u8 = std::move(bands);
        r.nodata = nodata;
        return r;
    }
    /// A single-band Float32 raster with NaN as nodata.
    static OutputRaster floats(int width, int height, std::vector<float> band) {
        OutputRaster r;
        r.width = width;
        r.height = height;
        r.type = SampleType::Float32;
        r.bands_f32.push_back(std::move(band));
        r.nodata = std::numeric_limits<double>::quiet_NaN();
        return r;
    }
};

enum class OutputFormat { GTiff, EXR, PNG };

struct WriteOptions {
    std::string format;                          ///< "GTiff", "EXR", "PNG"; "" = from the extension
    std::vector<std::string> creation_options;   ///< "KEY=VALUE" (GTiff only): COMPRESS, PREDICTOR,
                                                 ///< TILED, BLOCKXSIZE, BLOCKYSIZE, BIGTIFF, ZLEVEL
    std::string software;                        ///< recorded in TIFFTAG_SOFTWARE, e.g. "hillshadow 0.1.0"
    std::string command_line;                    ///< recorded in TIFFTAG_IMAGEDESCRIPTION when non-empty
};

/// Resolves -of (case-insensitive "GTiff", "EXR", "PNG") or, when empty, the extension of path
/// (.tif/.tiff, .exr, .png). @exception UsageError unknown format or extension.
OutputFormat resolve_output_format(const std::string& format, const std::string& path);

/// Checks creation options without writing anything (for validating at the command line).
/// @exception UsageError unknown key or bad value, or options given for a non-GTiff format.
void validate_creation_options(const std::vector<std::string>& options, OutputFormat format);

/// Fails early, before any computation, when the output cannot be created: its directory is
/// missing or unwritable, or path is a directory. @exception Error with the reason.
void check_output_writable(const std::string& path);

/// Writes raster to path atomically. GeoTIFF: libtiff + libgeotiff with georef's tags; default
/// COMPRESS=DEFLATE. EXR and PNG: OpenImageIO, no georeferencing (PNG: UInt8 only).
/// @exception Error, UsageError
void write_raster(const std::string& path, const OutputRaster& raster, const Georef& georef,
                  const WriteOptions& options);

/// Installs SIGINT/SIGTERM/SIGHUP handlers that delete pending temporary outputs and then
/// re-raise the signal (so the shell sees the usual "killed by signal" status).
void install_interrupt_cleanup();

}  // namespace hillshadow
