#include "io/geotiff_writer.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <libdeflate.h>

#include <geotiff/xtiffio.h>

#include "core/buffer.hpp"
#include "hillshadow/error.hpp"
#include "io/gdal_tiff_text.hpp"
#include "io/tiff_messages.hpp"
#include "io/tiff_tags.hpp"

namespace hillshadow::io {
namespace {

struct TiffCloser {
    void operator()(TIFF* tif) const { XTIFFClose(tif); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffCloser>;

// Where a write failed: libtiff's message names the temporary file, ours the target.
[[noreturn]] void fail(const std::string& target, const std::string& what) {
    const std::string why = first_libtiff_error();
    throw Error(target + ": cannot write: " + what + (why.empty() ? "" : " (" + why + ")"));
}

void set_or_fail(bool ok, const std::string& target, const char* tag_name) {
    if (!ok) fail(target, std::string("cannot set the TIFF tag ") + tag_name);
}

int bytes_per_sample(const OutputRaster& raster) { return raster.type == SampleType::UInt8 ? 1 : 4; }

const unsigned char* band_bytes(const OutputRaster& raster, int band) {
    if (raster.type == SampleType::UInt8) return raster.bands_u8[band].data();
    return reinterpret_cast<const unsigned char*>(raster.bands_f32[band].data());
}

bool wants_bigtiff(const OutputRaster& raster, BigTiffMode mode) {
    const double bytes = double(raster.width) * raster.height * raster.band_count() * bytes_per_sample(raster);
    switch (mode) {
        case BigTiffMode::Yes: return true;
        case BigTiffMode::No: return false;
        case BigTiffMode::IfNeeded: return bytes > 4.2e9;  // 4 GiB less room for tags and offsets
        case BigTiffMode::IfSafer: return bytes > 2.0e9;   // compression ratios are not promised
    }
    return false;
}

std::uint16_t libtiff_compression(Compression compression) {
    switch (compression) {
        case Compression::None: return COMPRESSION_NONE;
        case Compression::Lzw: return COMPRESSION_LZW;
        case Compression::Deflate: return COMPRESSION_ADOBE_DEFLATE;
        case Compression::PackBits: return COMPRESSION_PACKBITS;
    }
    return COMPRESSION_NONE;
}

void set_sample_tags(TIFF* tif, const OutputRaster& raster, const std::string& target) {
    const int bands = raster.band_count();
    bool ok = TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, std::uint32_t(raster.width)) &&
              TIFFSetField(tif, TIFFTAG_IMAGELENGTH, std::uint32_t(raster.height)) &&
              TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8 * bytes_per_sample(raster)) &&
              TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, bands) &&
              TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT,
                           raster.type == SampleType::UInt8 ? SAMPLEFORMAT_UINT : SAMPLEFORMAT_IEEEFP) &&
              TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK) &&
              // One plane per band: each band is then written exactly like a single-band file.
              TIFFSetField(tif, TIFFTAG_PLANARCONFIG, bands > 1 ? PLANARCONFIG_SEPARATE : PLANARCONFIG_CONTIG);
    if (ok && bands > 1) {
        // TIFF 6.0: samples beyond the first of a grey image are "extra" samples.
        const std::vector<std::uint16_t> extra(std::size_t(bands - 1), EXTRASAMPLE_UNSPECIFIED);
        ok = TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, std::uint16_t(extra.size()), extra.data());
    }
    set_or_fail(ok, target, "layout");
}

void set_compression_tags(TIFF* tif, const GTiffOptions& gtiff, int zlevel, const std::string& target) {
    const std::uint16_t scheme = libtiff_compression(gtiff.compression);
    if (!TIFFIsCODECConfigured(scheme)) fail(target, "this libtiff cannot compress with that scheme");
    set_or_fail(TIFFSetField(tif, TIFFTAG_COMPRESSION, scheme), target, "Compression");
    // Only the LZW and DEFLATE codecs register the predictor tag; libtiff ignores it elsewhere.
    const bool predicting = gtiff.compression == Compression::Lzw || gtiff.compression == Compression::Deflate;
    if (predicting && gtiff.predictor > 1)
        set_or_fail(TIFFSetField(tif, TIFFTAG_PREDICTOR, gtiff.predictor), target, "Predictor");
    if (gtiff.compression == Compression::Deflate)
        set_or_fail(TIFFSetField(tif, TIFFTAG_ZIPQUALITY, zlevel), target, "ZipQuality");
}

void set_block_tags(TIFF* tif, const OutputRaster& raster, const GTiffOptions& gtiff, const std::string& target) {
    if (gtiff.tiled) {
        set_or_fail(TIFFSetField(tif, TIFFTAG_TILEWIDTH, std::uint32_t(gtiff.block_x)) &&
                        TIFFSetField(tif, TIFFTAG_TILELENGTH, std::uint32_t(gtiff.block_y)),
                    target, "TileWidth/TileLength");
        return;
    }
    // Strips of about 64 KiB, not libtiff's and GDAL's 8 KiB: DEFLATE compresses a 2048^2 mask
    // in 20% less time and 10% smaller (measured with libdeflate, level 2: 13.7 -> 10.7 ms,
    // 236 -> 214 KB), with an eighth of the writes; a reader of a small window decodes at most
    // one strip's rows more per strip.
    constexpr std::uint64_t kStripBytes = 64 * 1024;
    const std::uint64_t row_bytes = std::max<std::uint64_t>(1, std::uint64_t(TIFFScanlineSize64(tif)));
    const std::uint64_t rows = gtiff.rows_per_strip_set ? std::uint64_t(gtiff.block_y) : kStripBytes / row_bytes;
    set_or_fail(TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, std::uint32_t(std::clamp<std::uint64_t>(rows, 1, std::uint64_t(raster.height)))),
                target, "RowsPerStrip");
}

// A Georef built without tags (no input GeoTIFF) still has its geotransform written.
GeoTiffTags tags_from_geotransform(const std::array<double, 6>& gt) {
    GeoTiffTags tags;
    if (gt[2] == 0.0 && gt[4] == 0.0) {
        tags.pixel_scale = {gt[1], -gt[5], 0.0};
        tags.tiepoints = {0.0, 0.0, 0.0, gt[0], gt[3], 0.0};
    } else {
        tags.transformation = {gt[1], gt[2], 0, gt[0], gt[4], gt[5], 0, gt[3], 0, 0, 0, 0, 0, 0, 0, 1};
    }
    return tags;
}

void set_georef_tags(TIFF* tif, const Georef& georef, const std::string& target) {
    GeoTiffTags tags = georef.tags;
    if (tags.empty() && georef.geotransform) tags = tags_from_geotransform(*georef.geotransform);
    auto put_doubles = [&](ttag_t tag, const std::vector<double>& values, const char* name) {
        if (!values.empty()) set_or_fail(set_double_array(tif, tag, values), target, name);
    };
    if (!tags.key_directory.empty())
        set_or_fail(set_uint16_array(tif, TIFFTAG_GEOKEYDIRECTORY, tags.key_directory), target, "GeoKeyDirectory");
    put_doubles(TIFFTAG_GEODOUBLEPARAMS, tags.double_params, "GeoDoubleParams");
    if (!tags.ascii_params.empty())
        set_or_fail(set_ascii(tif, TIFFTAG_GEOASCIIPARAMS, tags.ascii_params), target, "GeoAsciiParams");
    put_doubles(TIFFTAG_GEOPIXELSCALE, tags.pixel_scale, "ModelPixelScale");
    put_doubles(TIFFTAG_GEOTIEPOINTS, tags.tiepoints, "ModelTiepoint");
    put_doubles(TIFFTAG_GEOTRANSMATRIX, tags.transformation, "ModelTransformation");
}

void set_text_tags(TIFF* tif, const OutputRaster& raster, const WriteOptions& options, const std::string& target) {
    if (raster.nodata)
        set_or_fail(set_ascii(tif, TIFFTAG_GDAL_NODATA, gdal_nodata_text(*raster.nodata)), target, "GDAL_NODATA");
    const std::string metadata = gdal_metadata_xml(raster.band_descriptions);
    if (!metadata.empty()) set_or_fail(set_ascii(tif, TIFFTAG_GDAL_METADATA, metadata), target, "GDAL_METADATA");
    if (!options.software.empty())
        set_or_fail(TIFFSetField(tif, TIFFTAG_SOFTWARE, options.software.c_str()), target, "Software");
    if (!options.command_line.empty())
        set_or_fail(TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, options.command_line.c_str()), target,
                    "ImageDescription");
}

/// DEFLATE without a predictor (the default output): the strips are compressed in parallel
/// with libdeflate (a TIFF DEFLATE strip is one zlib stream; libdeflate makes the same format
/// 2-3x faster than zlib at the same level, and ZLEVEL keeps its meaning) and written raw, in
/// order. Compressing is the slowest step of writing a mask, and libtiff does it on one thread.
///
/// store_noise (the default level, no ZLEVEL given): a strip whose middle kProbeBytes DEFLATE
/// shrinks by less than an eighth is written in DEFLATE's stored blocks (libdeflate's level 0:
/// a valid zlib stream for every reader, 16 bytes more than a 64 KiB strip's raw bytes). Noisy
/// Float32 values gain little (a horizon's angles on the 2048^2 bench DEM: 10 %, 1.6 MB) at
/// a high price (0.13 s of CPU there, a sixth of the run); the probe costs a sixteenth of it.
/// The choice depends on the strip's bytes alone, so the file is the same for any thread count.
constexpr std::size_t kProbeBytes = 4096;

/// Whether DEFLATE at z shrinks the middle kProbeBytes of data by at least an eighth (the
/// middle: a strip's first cells are a row's edge, where products are often constant).
bool worth_compressing(libdeflate_compressor* z, const unsigned char* data, std::size_t bytes, unsigned char* scratch,
                       std::size_t scratch_size) {
    if (bytes < 2 * kProbeBytes) return true;
    const std::size_t size = libdeflate_zlib_compress(z, data + (bytes - kProbeBytes) / 2, kProbeBytes, scratch, scratch_size);
    return size > 0 && size <= kProbeBytes - kProbeBytes / 8;
}

void write_strips_deflate_parallel(TIFF* tif, const OutputRaster& raster, int band, int zlevel, bool store_noise,
                                   const std::string& target) {
    std::uint32_t rows_per_strip = 0;
    TIFFGetField(tif, TIFFTAG_ROWSPERSTRIP, &rows_per_strip);
    const std::size_t row_bytes = std::size_t(raster.width) * bytes_per_sample(raster);
    const unsigned char* data = band_bytes(raster, band);
    const long strips = long((std::uint32_t(raster.height) + rows_per_strip - 1) / rows_per_strip);
    constexpr long kBatch = 256;  // bounds the memory held by compressed strips
    // Not zero-filled: each holds a strip's compress bound, of which libdeflate writes what it
    // needs (zeroing them cost as much as writing a mask's raw pixels once more).
    std::vector<core::Buffer<unsigned char>> packed(std::size_t(std::min(strips, kBatch)));
    for (long first = 0; first < strips; first += kBatch) {
        const long count = std::min(kBatch, strips - first);
        bool ok = true;
#pragma omp parallel reduction(&& : ok)
        {
            libdeflate_compressor* z = libdeflate_alloc_compressor(zlevel);
            libdeflate_compressor* stored = store_noise ? libdeflate_alloc_compressor(0) : nullptr;
            ok = z != nullptr && (stored || !store_noise);
            std::vector<unsigned char> probe(z && store_noise ? libdeflate_zlib_compress_bound(z, kProbeBytes) : 0);
#pragma omp for schedule(dynamic, 4)
            for (long k = 0; k < count; ++k) {
                const std::size_t row = std::size_t(first + k) * rows_per_strip;
                const std::size_t bytes = std::min<std::size_t>(rows_per_strip, raster.height - row) * row_bytes;
                const unsigned char* strip = data + row * row_bytes;
                libdeflate_compressor* by = z;
                if (ok && store_noise && !worth_compressing(z, strip, bytes, probe.data(), probe.size())) by = stored;
                packed[k].resize(ok ? libdeflate_zlib_compress_bound(by, bytes) : 0);
                const std::size_t size = ok ? libdeflate_zlib_compress(by, strip, bytes, packed[k].data(), packed[k].size()) : 0;
                ok = size > 0 && ok;
                packed[k].resize(size);
            }
            if (z) libdeflate_free_compressor(z);
            if (stored) libdeflate_free_compressor(stored);
        }
        if (!ok) fail(target, "compressing a strip");
        for (long k = 0; k < count; ++k) {
            const tstrip_t strip = TIFFComputeStrip(tif, std::uint32_t((first + k) * rows_per_strip), tsample_t(band));
            if (TIFFWriteRawStrip(tif, strip, packed[k].data(), tmsize_t(packed[k].size())) < 0)
                fail(target, "writing strip " + std::to_string(strip));
        }
    }
}

// libtiff's predictors difference the buffer in place, so blocks are always built in scratch.
void write_strips(TIFF* tif, const OutputRaster& raster, int band, const std::string& target) {
    std::uint32_t rows_per_strip = 0;
    TIFFGetField(tif, TIFFTAG_ROWSPERSTRIP, &rows_per_strip);
    const std::size_t row_bytes = std::size_t(raster.width) * bytes_per_sample(raster);
    std::vector<unsigned char> scratch(row_bytes * rows_per_strip);
    const unsigned char* data = band_bytes(raster, band);
    for (std::uint32_t row = 0; row < std::uint32_t(raster.height); row += rows_per_strip) {
        const std::size_t rows = std::min<std::uint32_t>(rows_per_strip, raster.height - row);
        std::memcpy(scratch.data(), data + row * row_bytes, rows * row_bytes);
        const tstrip_t strip = TIFFComputeStrip(tif, row, tsample_t(band));
        if (TIFFWriteEncodedStrip(tif, strip, scratch.data(), tmsize_t(rows * row_bytes)) < 0)
            fail(target, "writing strip " + std::to_string(strip));
    }
}

void write_tiles(TIFF* tif, const OutputRaster& raster, int band, const GTiffOptions& gtiff,
                 const std::string& target) {
    const std::size_t sample = bytes_per_sample(raster);
    const std::size_t tile_row_bytes = std::size_t(gtiff.block_x) * sample;
    std::vector<unsigned char> tile(tile_row_bytes * gtiff.block_y);
    const unsigned char* data = band_bytes(raster, band);
    for (int y0 = 0; y0 < raster.height; y0 += gtiff.block_y) {
        for (int x0 = 0; x0 < raster.width; x0 += gtiff.block_x) {
            std::fill(tile.begin(), tile.end(), 0);  // edge tiles are padded
            const int rows = std::min(gtiff.block_y, raster.height - y0);
            const std::size_t bytes = std::size_t(std::min(gtiff.block_x, raster.width - x0)) * sample;
            for (int r = 0; r < rows; ++r)
                std::memcpy(tile.data() + r * tile_row_bytes,
                            data + (std::size_t(y0 + r) * raster.width + x0) * sample, bytes);
            const ttile_t index = TIFFComputeTile(tif, x0, y0, 0, tsample_t(band));
            if (TIFFWriteEncodedTile(tif, index, tile.data(), tmsize_t(tile.size())) < 0)
                fail(target, "writing tile " + std::to_string(index));
        }
    }
}

}  // namespace

void check_gtiff_options_for(const OutputRaster& raster, const GTiffOptions& gtiff) {
    if (gtiff.predictor == 3 && raster.type != SampleType::Float32)
        throw UsageError("-co " + gtiff.predictor_option + ": floating-point prediction needs Float32 data");
}

void write_geotiff(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                   const Georef& georef, const WriteOptions& options, const GTiffOptions& gtiff) {
    quiet_libtiff();
    TiffHandle tif(XTIFFOpen(file_path.c_str(), wants_bigtiff(raster, gtiff.bigtiff) ? "w8" : "w"));
    if (!tif) fail(target, "cannot create the TIFF file");
    register_gdal_tags(tif.get());
    set_sample_tags(tif.get(), raster, target);
    const int zlevel = deflate_level(gtiff, raster.type == SampleType::UInt8);
    set_compression_tags(tif.get(), gtiff, zlevel, target);
    set_block_tags(tif.get(), raster, gtiff, target);
    set_georef_tags(tif.get(), georef, target);
    set_text_tags(tif.get(), raster, options, target);
    for (int band = 0; band < raster.band_count(); ++band) {
        if (gtiff.tiled) write_tiles(tif.get(), raster, band, gtiff, target);
        else if (gtiff.compression == Compression::Deflate && gtiff.predictor <= 1)
            write_strips_deflate_parallel(tif.get(), raster, band, zlevel, gtiff.zlevel == 0, target);
        else write_strips(tif.get(), raster, band, target);
    }
    if (!TIFFWriteDirectory(tif.get())) fail(target, "writing the TIFF directory");
}

}  // namespace hillshadow::io
