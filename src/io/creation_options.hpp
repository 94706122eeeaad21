// GTiff creation options (-co KEY=VALUE), parsed and checked once.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::io {

enum class Compression { None, Lzw, Deflate, PackBits };
enum class BigTiffMode { Yes, No, IfNeeded, IfSafer };

struct GTiffOptions {
    Compression compression = Compression::Deflate;
    /// DEFLATE level, 1..9. Default 1, not GDAL's 6: measured with libdeflate on 8 KB strips,
    /// a 2048^2 mask compresses 3.3x faster at level 1 for a file 22% larger (383 vs 313 KB,
    /// against 4.2 MB uncompressed), a Float32 product 3.7x faster for 26% larger; at level 6
    /// compressing was a sixth of a mask run's time.
    int zlevel = 1;
    int predictor = 1;    ///< 1 none, 2 horizontal, 3 floating point
    bool tiled = false;
    int block_x = 256;    ///< tile width (tiled only)
    int block_y = 256;    ///< tile height, or rows per strip when rows_per_strip_set
    bool rows_per_strip_set = false;  ///< BLOCKYSIZE given for a stripped file
    BigTiffMode bigtiff = BigTiffMode::IfNeeded;
    std::string predictor_option;     ///< the PREDICTOR=... text as given, for later errors
};

/// Parses "KEY=VALUE" strings (keys and values case-insensitive).
/// @exception UsageError  unknown key, bad value, or a block size that is not allowed.
GTiffOptions parse_gtiff_options(const std::vector<std::string>& options);

}  // namespace hillshadow::io
