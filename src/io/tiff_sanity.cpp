#include "io/tiff_sanity.hpp"

#include <cstdint>
#include <filesystem>

#include "hillshadow/error.hpp"
#include "io/raster_budget.hpp"

namespace hillshadow::io {
namespace {

// The largest expansion of a TIFF compression scheme, and its name for messages.
double max_ratio(std::uint16_t compression, std::string& codec) {
    switch (compression) {
        case COMPRESSION_NONE: codec = "uncompressed"; return 1.0;
        case COMPRESSION_ADOBE_DEFLATE:
        case COMPRESSION_DEFLATE: codec = "DEFLATE"; return kDeflateMaxRatio;
        case COMPRESSION_LZW: codec = "LZW"; return kLzwMaxRatio;
        case COMPRESSION_PACKBITS: codec = "PackBits"; return kRunLengthMaxRatio;
        case COMPRESSION_ZSTD: codec = "ZSTD"; return kZstdMaxRatio;
        default: codec = "compressed (scheme " + std::to_string(compression) + ")"; return kUnknownMaxRatio;
    }
}

}  // namespace

void check_tiff_claims(TIFF* tif, const PixelLayout& l, int channel, const std::string& path) {
    std::error_code ec;
    const std::uint64_t file_size = std::filesystem::file_size(path, ec);
    if (ec) return;  // read_band reports what is wrong with the file

    const bool separate = l.planar == PLANARCONFIG_SEPARATE && l.samples > 1;
    const std::uint64_t blocks = l.tiled ? TIFFNumberOfTiles(tif) : TIFFNumberOfStrips(tif);
    const std::uint64_t per_plane = separate ? blocks / l.samples : blocks;
    const std::uint64_t first = separate ? per_plane * std::uint64_t(channel) : 0;
    const std::uint64_t block_bytes = std::uint64_t(l.tiled ? TIFFTileSize64(tif) : TIFFStripSize64(tif));
    if (per_plane == 0 || block_bytes == 0) return;  // read_band reports it

    // Each block in the file: a block past its end is what a truncated file looks like.
    double stored = 0;
    for (std::uint64_t i = first; i < first + per_plane; ++i) {
        const std::uint64_t offset = TIFFGetStrileOffset(tif, std::uint32_t(i));
        const std::uint64_t count = TIFFGetStrileByteCount(tif, std::uint32_t(i));
        if (count > file_size || offset > file_size - count)
            throw Error(path + ": cannot read the pixels (truncated or corrupt file?): " +
                        (l.tiled ? "tile " : "strip ") + std::to_string(i) + " ends at byte " +
                        std::to_string(offset + count) + ", past the end of the file (" +
                        std::to_string(file_size) + " bytes)");
        stored += double(count);
    }

    // What decoding them yields: whole tiles, or the plane's rows.
    const double decoded = l.tiled ? double(per_plane) * double(block_bytes)
                                   : double(TIFFScanlineSize64(tif)) * double(l.height);
    std::uint16_t compression = COMPRESSION_NONE;
    TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &compression);
    std::string codec;
    const double ratio = max_ratio(compression, codec);
    check_expansion(path, l.width, l.height, decoded, stored, ratio, codec);
    check_memory_for(path, l.width, l.height, kSplitWithSrcwin);
}

}  // namespace hillshadow::io
