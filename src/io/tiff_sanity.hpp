// Before a TIFF band is decoded: is the raster its header claims plausible for this file and
// this machine? A 17 KB file can claim 46341 x 46341 pixels; without this check the reader
// allocates the heights (8.6 GB) before finding that the strips are not there.
#pragma once

#include <string>

#include <tiffio.h>

#include "io/tiff_pixels.hpp"

namespace hillshadow::io {

/// Checks, without allocating anything of the raster's size, that every strip or tile of band
/// `channel` lies inside the file, that their bytes can decode to the claimed size under the
/// file's compression (e.g. DEFLATE expands at most ~1032:1), and that the estimated peak of a
/// run (raster_budget.hpp) fits in the memory available.
/// @exception Error  "<path>: cannot read the pixels (truncated or corrupt file?): strip N ends
///                   at byte B, past the end of the file (S bytes)", "<path>: claims W x H
///                   pixels ...", "<path>: W x H pixels need about N GB of memory; ..."
void check_tiff_claims(TIFF* tif, const PixelLayout& layout, int channel, const std::string& path);

}  // namespace hillshadow::io
