// The placement of a GeoTIFF context tile from its first directory's tags alone, without
// libtiff: what a --context of many tiles needs of each one it does not read (its size and
// model tags), at the cost of a few small reads. libtiff's open sets up and sorts its tables
// of every known tag per file (TIFFReadDirectory), most of a 900-tile glob's cost.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow::io {

struct TiffProbe {
    std::uint64_t width = 0, height = 0;
    GeoTiffTags tags;  ///< the model and GeoKey tags, as read_tiff_metadata reads them
};

/// The first directory's ImageWidth, ImageLength and GeoTIFF tags of a classic TIFF or
/// BigTIFF, either byte order; nullopt for anything unexpected (the caller then opens the
/// file with libtiff, which says what is wrong). Never throws for a bad file.
std::optional<TiffProbe> probe_tiff(const std::string& path);

}  // namespace hillshadow::io
