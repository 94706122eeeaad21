// Decoding one band of a TIFF with libtiff: whole strips or tiles at a time (libtiff undoes the
// compression, the predictor, the byte order and the fill order), converted to float heights
// row by row straight out of the decoded block.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tiffio.h>

namespace hillshadow::io {

/// The tags that decide how the pixels are laid out and what a sample is.
struct PixelLayout {
    std::uint32_t width = 0, height = 0;
    std::uint16_t samples = 1;  ///< SamplesPerPixel: the bands
    std::uint16_t bits = 1;     ///< BitsPerSample
    std::uint16_t format = SAMPLEFORMAT_UINT;
    std::uint16_t planar = PLANARCONFIG_CONTIG;
    bool tiled = false;
    std::uint32_t block_width = 0, block_height = 0;  ///< the tile size, or (width, rows per strip)
};

PixelLayout pixel_layout(TIFF* tif);

/// Dem::sample_type for the layout's samples, or "" when read_dem does not read them.
std::string sample_type_of(const PixelLayout& layout);

/// A name for any sample type, for messages ("uint8", "int64", "complex float32", ...).
std::string sample_type_name(const PixelLayout& layout);

/// Decodes band `channel` (0-based) into out (width * height floats, row-major), nodata and NaN
/// as quiet NaN. Requires sample_type_of(layout) to be non-empty. @return the nodata count.
/// @exception Error  a block cannot be decoded ("cannot read the pixels (truncated or corrupt
///                   file?): <libtiff's first error>").
std::size_t read_band(TIFF* tif, const PixelLayout& layout, int channel, std::optional<double> nodata,
                      std::vector<float>& out, const std::string& path);

/// The same for the file's columns [x0, x0 + width) and rows [y0, y0 + height) only (inside
/// the raster): only the strips or tiles that meet them are decoded. Pixel (x0, y0) goes to
/// out[0], rows out_stride floats apart.
std::size_t read_band_window(TIFF* tif, const PixelLayout& layout, int channel, std::optional<double> nodata,
                             std::uint32_t x0, std::uint32_t y0, std::uint32_t width, std::uint32_t height,
                             float* out, std::size_t out_stride, const std::string& path);

}  // namespace hillshadow::io
