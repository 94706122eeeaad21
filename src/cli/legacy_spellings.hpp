// GDAL's single-dash option spellings (-of, -co, ...), which CLI11 would read as bundles of
// one-letter flags, rewritten to this tool's double-dash names before parsing, so that a
// gdaldem command line keeps working.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::cli {

/// argv[1..] with GDAL spellings replaced; everything else unchanged.
std::vector<std::string> translate_gdal_spellings(int argc, char** argv);

/// For a parse error: what to use instead of --az or --alt when argv (before "--") holds one,
/// else "". They are no options, so that each spelling has one meaning: --azimuth is a true
/// azimuth and gdaldem's -az a grid azimuth (--grid-azimuth).
std::string retired_spelling_hint(int argc, char** argv);

}  // namespace hillshadow::cli
