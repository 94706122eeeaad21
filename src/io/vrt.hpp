// Reading a VRT mosaic as gdalbuildvrt writes it over GeoTIFF tiles: which file supplies
// which pixels. Only what such a mosaic holds is accepted (Simple/ComplexSource without
// resampling, scaling or look-up tables); anything else is a clear error, never a guess.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hillshadow/tiles.hpp"

namespace hillshadow::io {

/// Whether the file is a VRT (it starts with "<VRTDataset", after optional white space).
bool is_vrt(const std::string& path);

struct VrtMosaic {
    int width = 0, height = 0;
    std::array<double, 6> geotransform{};
    /// The sources of the band, with x0/y0 in the VRT's own pixel grid, in drawing order.
    std::vector<MosaicSource> sources;
};

/// @param band  the band wanted ("" = the only one, else a 1-based number).
/// @exception Error  unreadable or unsupported VRT (one line naming it).
VrtMosaic read_vrt(const std::string& path, const std::string& band);

}  // namespace hillshadow::io
