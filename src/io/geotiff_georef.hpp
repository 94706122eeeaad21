// Georeferencing and nodata of a TIFF, read with libtiff + libgeotiff.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <tiffio.h>

#include "hillshadow/raster.hpp"

namespace hillshadow::io {

struct TiffMetadata {
    Georef georef;
    std::optional<std::string> gdal_nodata;  ///< the GDAL_NODATA tag's text, if present
};

struct TiffCloser {
    void operator()(TIFF* tif) const { TIFFClose(tif); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffCloser>;

/// Opens a TIFF for reading with libgeotiff's tags registered (XTIFFOpen), after
/// quiet_libtiff(); null when libtiff refuses it (first_libtiff_error() says why).
TiffHandle open_geotiff(const std::string& path);

/// Reads the GeoTIFF tags, interprets the GeoKeys hillshadow uses, and the GDAL_NODATA tag.
/// @param tif  opened with open_geotiff; path is for messages.
/// @exception Error  rotated/sheared transform, zero pixel size.
/// like: a Georef (the input's) whose interpretation is reused when the file's GeoKeys are the
/// same, verbatim (the tiles of one folder): libgeotiff's GTIFNew, which clears a table of
/// every possible key, cost 290 000 instructions per tile, most of a 900-tile --context.
TiffMetadata read_tiff_metadata(TIFF* tif, const std::string& path, const Georef* like = nullptr);

/// As above, opening path itself. @exception Error  also when the file cannot be opened.
TiffMetadata read_tiff_metadata(const std::string& path);

/// Refuses a north-up geotransform that cannot place pixels: an origin that is not a finite
/// number; a pixel size that is zero, NaN, infinite or subnormal; or one below 1e-9 of the
/// origin's magnitude (or of 1), where neighbouring pixels' coordinates round together.
/// @exception Error  naming `path` and the offending value.
void check_geotransform(const std::array<double, 6>& gt, const std::string& path);

/// GDAL's geotransform from the model tags (PixelScale + Tiepoint, or ModelTransformation),
/// shifted by half a pixel for PixelIsPoint. nullopt when the tags do not define one (no tags,
/// or ground control points only). @exception Error  rotated/sheared, check_geotransform.
std::optional<std::array<double, 6>> geotransform_of(const GeoTiffTags& tags, bool pixel_is_point,
                                                     const std::string& path);

}  // namespace hillshadow::io
