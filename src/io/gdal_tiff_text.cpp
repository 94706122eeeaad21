#include "io/gdal_tiff_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace hillshadow::io {

std::string gdal_nodata_text(double nodata) {
    if (std::isnan(nodata)) return "nan";
    // The shortest %.*g that reads back to the same double: "255" rather than "255.00000000000000".
    char text[40];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, nodata);
        if (std::strtod(text, nullptr) == nodata) break;
    }
    return text;
}

std::string xml_escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string gdal_metadata_xml(const std::vector<std::string>& band_descriptions) {
    std::string items;
    for (std::size_t band = 0; band < band_descriptions.size(); ++band) {
        if (band_descriptions[band].empty()) continue;
        // GDAL escapes item values once itself and once more when serialising the XML, and
        // unescapes twice when reading; a single escape would lose text after a '&'.
        items += "  <Item name=\"DESCRIPTION\" sample=\"" + std::to_string(band) +
                 "\" role=\"description\">" + xml_escape(xml_escape(band_descriptions[band])) + "</Item>\n";
    }
    return items.empty() ? "" : "<GDALMetadata>\n" + items + "</GDALMetadata>";
}

}  // namespace hillshadow::io
