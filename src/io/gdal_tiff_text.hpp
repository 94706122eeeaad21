// The text GDAL keeps in its private TIFF tags, written the way GDAL itself writes it.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::io {

/// GDAL_NODATA (42113) text: "nan" for NaN, otherwise the shortest exact decimal ("255", "-32768").
std::string gdal_nodata_text(double nodata);

/// GDAL_METADATA (42112) XML carrying one DESCRIPTION item per non-empty band description
/// (GDAL's band descriptions), escaped twice as GDAL does, or "" when there is none.
std::string gdal_metadata_xml(const std::vector<std::string>& band_descriptions);

/// Escapes &, <, > and " for XML text and attribute values (as GDAL's CPLES_XML does).
std::string xml_escape(const std::string& text);

}  // namespace hillshadow::io
