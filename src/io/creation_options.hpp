// GTiff creation options (-co KEY=VALUE), parsed and checked once.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::io {

enum class Compression { None, Lzw, Deflate, PackBits };
enum class BigTiffMode { Yes, No, IfNeeded, IfSafer };

struct GTiffOptions {
    Compression compression = Compression::Deflate;
    /// DEFLATE level, 1..9, or 0 for the default of the sample type (deflate_level), not
    /// GDAL's 6: measured with libdeflate on 8 KB strips, a Float32 product compresses 3.7x
    /// faster at level 1 than at 6 for a file 26% larger; at level 6 compressing was a sixth of
    /// a mask run's time. A Byte mask compresses faster still at level 2 than at 1, and smaller
    /// (its long runs of one value are level 1's slow case): 2048^2 fBm mask 14.7 against 19.7
    /// ms on one core, the Olympic SRTM mask 29 against 37 ms; the Pyrenees and Big Tujunga
    /// masks within 10%.
    int zlevel = 0;
    int predictor = 1;    ///< 1 none, 2 horizontal, 3 floating point
    bool tiled = false;
    int block_x = 256;    ///< tile width (tiled only)
    int block_y = 256;    ///< tile height, or rows per strip when rows_per_strip_set
    bool rows_per_strip_set = false;  ///< BLOCKYSIZE given for a stripped file
    BigTiffMode bigtiff = BigTiffMode::IfNeeded;
    std::string predictor_option;     ///< the PREDICTOR=... text as given, for later errors
};

/// The DEFLATE level a raster of that sample type is written at.
inline int deflate_level(const GTiffOptions& o, bool byte_samples) {
    return o.zlevel > 0 ? o.zlevel : byte_samples ? 2 : 1;
}

/// Parses "KEY=VALUE" strings (keys and values case-insensitive).
/// @exception UsageError  unknown key, bad value, or a block size that is not allowed.
GTiffOptions parse_gtiff_options(const std::vector<std::string>& options);

}  // namespace hillshadow::io
