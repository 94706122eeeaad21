// read_dem for TIFF files: pixels, georeferencing and nodata, all through libtiff/libgeotiff.
#pragma once

#include <string>

#include "hillshadow/raster.hpp"
#include "io/geotiff_georef.hpp"
#include "io/tiff_pixels.hpp"

namespace hillshadow::io {

/// Whether the file starts like a TIFF or BigTIFF (either byte order).
bool has_tiff_signature(const std::string& path);

/// An opened TIFF DEM whose header is read and checked, pixels not yet.
struct TiffRaster {
    TiffHandle tif;
    PixelLayout layout;
    int channel = 0;  ///< 0-based band
    Dem header;       ///< everything but the heights (and nodata_count)
};
/// @exception Error  as read_dem, for everything but the pixels.
/// like: as read_tiff_metadata's (the GeoKeys' interpretation reused when they are the same).
TiffRaster open_tiff_raster(const std::string& path, const std::string& band, const Georef* like = nullptr);

/// read_dem's work for a TIFF (see raster.hpp); Dem::format is "tiff". @exception Error
Dem read_tiff_dem(const std::string& path, const std::string& band);

}  // namespace hillshadow::io
