// GDAL's single-dash option spellings (-of, -co, ...), which CLI11 would read as bundles of
// one-letter flags, rewritten to this tool's double-dash names before parsing, so that a
// gdaldem command line keeps working.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::cli {

/// argv[1..] with GDAL spellings replaced; everything else unchanged.
std::vector<std::string> translate_gdal_spellings(int argc, char** argv);

}  // namespace hillshadow::cli
