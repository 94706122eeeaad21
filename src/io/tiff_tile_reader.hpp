// Pixels of tiled TIFFs that OpenImageIO 2.4 misreads: it returns zeros, and reports success,
// for tiled 64-bit floating-point TIFFs (stripped ones and every other sample type read fine).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hillshadow::io {

/// Whether read_dem must bypass OpenImageIO for this TIFF layout.
bool oiio_misreads_tiff(int bits_per_sample, bool floating_point, bool tiled);

/// One channel of a tiled TIFF, decoded by libtiff in the file's sample type, row-major.
/// @exception Error  the file cannot be opened or a tile cannot be decoded (truncated file).
std::vector<unsigned char> read_tiled_tiff_channel(const std::string& path, int channel,
                                                   std::size_t sample_bytes);

}  // namespace hillshadow::io
