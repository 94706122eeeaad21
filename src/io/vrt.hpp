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
    /// The sources of the band, with x0/y0 in the VRT's own pixel grid, in drawing order: not
    /// parsed yet (MosaicSource::vrt_text), only placed by their DstRect.
    std::vector<MosaicSource> sources;
};

/// Reads the VRT's header with tinyxml2 and finds its sources by a scan of the text: each
/// <SimpleSource>/<ComplexSource> element (they do not nest) and the four attributes of its
/// <DstRect>. A VRT with comments, CDATA or processing instructions (but an XML declaration),
/// which gdalbuildvrt never writes and which a scan could misread, is refused.
/// @param band  the band wanted ("" = the only one, else a 1-based number).
/// @exception Error  unreadable or unsupported VRT (one line naming it).
VrtMosaic read_vrt(const std::string& path, const std::string& band);

/// A source of read_vrt, parsed (tinyxml2) and checked: its file, band, SrcRect and NODATA,
/// placed where `pending` is. @exception Error  unsupported source, or a DstRect that is not
/// the one the scan read.
MosaicSource parse_vrt_source(const MosaicSource& pending);

}  // namespace hillshadow::io
