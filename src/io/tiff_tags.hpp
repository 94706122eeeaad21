// Reading and writing TIFF tags whose count libtiff passes alongside the value. Whether a count
// is passed, and whether it is 16 or 32 bits wide, depends on how the tag was registered (libtiff
// itself or libgeotiff's XTIFF extension), so it is looked up rather than assumed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tiffio.h>

namespace hillshadow::io {

std::vector<std::uint16_t> get_uint16_array(TIFF* tif, ttag_t tag);
std::vector<double> get_double_array(TIFF* tif, ttag_t tag);
std::optional<std::string> get_ascii(TIFF* tif, ttag_t tag);

/// Makes GDAL's private ASCII tags (GDAL_METADATA 42112, GDAL_NODATA 42113) writable: libtiff
/// defines their numbers but, unlike tags found in a file being read, does not register them.
void register_gdal_tags(TIFF* tif);

/// @return false when libtiff refused the tag.
bool set_uint16_array(TIFF* tif, ttag_t tag, const std::vector<std::uint16_t>& values);
bool set_double_array(TIFF* tif, ttag_t tag, const std::vector<double>& values);
bool set_ascii(TIFF* tif, ttag_t tag, const std::string& text);

}  // namespace hillshadow::io
