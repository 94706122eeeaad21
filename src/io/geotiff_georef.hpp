// Georeferencing and nodata of a TIFF, read with libtiff + libgeotiff.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow::io {

struct TiffMetadata {
    Georef georef;
    std::optional<std::string> gdal_nodata;  ///< the GDAL_NODATA tag's text, if present
};

/// Reads the GeoTIFF tags, interprets the GeoKeys hillshadow uses, and the GDAL_NODATA tag.
/// @exception Error  unreadable file, rotated/sheared transform, zero pixel size.
TiffMetadata read_tiff_metadata(const std::string& path);

/// GDAL's geotransform from the model tags (PixelScale + Tiepoint, or ModelTransformation),
/// shifted by half a pixel for PixelIsPoint. nullopt when the tags do not define one (no tags,
/// or ground control points only). @exception Error  rotated/sheared, zero pixel size.
std::optional<std::array<double, 6>> geotransform_of(const GeoTiffTags& tags, bool pixel_is_point,
                                                     const std::string& path);

}  // namespace hillshadow::io
