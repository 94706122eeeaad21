// hillshadow — writing rasters, atomically.
//
// Conventions:
//  * Every output is written to a temporary file in the target directory and renamed into
//    place only when complete and verified: the writer, its close and an fsync() succeeded,
//    and for EXR and PNG (whose library may not report a failed buffered write) every byte
//    written reached the file. A failed run, an exception or a terminating signal (after
//    install_interrupt_cleanup()) leaves no partial file behind.
//  * OutputBatch commits several outputs together: all of them appear, or none.
//  * GeoTIFF outputs carry the input's georeferencing verbatim (every GeoKey, the model tags)
//    and declare their own nodata value with the GDAL_NODATA tag, so `gdalinfo` shows the same
//    CRS and geotransform as for the input DEM.
//  * Errors: hillshadow::Error, one line naming the file; UsageError for bad -of / -co values.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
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
    /// A single-band Byte raster. The band is moved in: a braced list of bands would copy it
    /// (the elements of an initializer_list are const).
    static OutputRaster byte_band(int width, int height, std::vector<std::uint8_t> band, double nodata) {
        OutputRaster r = bytes(width, height, {}, nodata);
        r.bands_u8.push_back(std::move(band));
        return r;
    }
    /// A Float32 raster of width x height with no band yet and NaN as nodata.
    static OutputRaster float_bands(int width, int height) {
        OutputRaster r;
        r.width = width;
        r.height = height;
        r.type = SampleType::Float32;
        r.nodata = std::numeric_limits<double>::quiet_NaN();
        return r;
    }
    /// A single-band Float32 raster with NaN as nodata.
    static OutputRaster floats(int width, int height, std::vector<float> band) {
        OutputRaster r = float_bands(width, height);
        r.bands_f32.push_back(std::move(band));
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

/// Outputs committed together, all or nothing. write_raster() writes and verifies each raster
/// into a hidden temporary beside its path (as the free write_raster does, without renaming);
/// commit() then renames every one into place. When a write or the commit fails, or the batch
/// is destroyed without commit(), none of the new files appears and files that already had
/// those names are left as they were (a commit that fails half-way puts the earlier files back
/// from hard links it made first). Terminating signals remove the temporaries, as for
/// write_raster. Not thread-safe; a batch commits once.
///
///     OutputBatch batch;
///     batch.write_raster("a.tif", a, georef, options);   // throws: nothing appears
///     batch.write_raster("b.png", b, georef, options);
///     batch.commit();                                     // a.tif and b.png, or neither
class OutputBatch {
public:
    OutputBatch();
    ~OutputBatch();  ///< removes the temporaries of an uncommitted batch
    OutputBatch(const OutputBatch&) = delete;
    OutputBatch& operator=(const OutputBatch&) = delete;

    /// Writes and verifies raster for path. @exception Error (also: path already in the batch,
    /// or the batch committed), UsageError  as write_raster; the batch itself stays usable.
    void write_raster(const std::string& path, const OutputRaster& raster, const Georef& georef,
                      const WriteOptions& options);

    /// Renames every output into place. @exception Error  then none of them is in place.
    void commit();

    /// The paths written so far, in order.
    std::vector<std::string> paths() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

/// Installs handlers for every catchable signal whose default action ends the process
/// (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1/2, SIGXCPU, SIGXFSZ, SIGVTALRM,
/// SIGPROF, SIGPOLL, the real-time signals, and the faults SIGABRT, SIGBUS, SIGFPE, SIGILL,
/// SIGSEGV, SIGSYS, SIGTRAP) that delete pending temporary outputs and then re-raise the signal
/// (so the shell sees the usual "killed by signal" status). Signals already ignored (nohup,
/// SIGXFSZ ignored so that writes fail with EFBIG) stay ignored.
void install_interrupt_cleanup();

}  // namespace hillshadow
