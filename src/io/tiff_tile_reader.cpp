#include "io/tiff_tile_reader.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>

#include <tiffio.h>

#include "hillshadow/error.hpp"
#include "io/tiff_messages.hpp"

namespace hillshadow::io {
namespace {

struct TiffCloser {
    void operator()(TIFF* tif) const { TIFFClose(tif); }
};

struct TileLayout {
    std::uint32_t width = 0, height = 0, tile_width = 0, tile_height = 0;
    std::uint16_t samples = 1, planar = PLANARCONFIG_CONTIG;
};

[[noreturn]] void fail(const std::string& path) {
    const std::string why = first_libtiff_error();
    throw Error(path + ": cannot read the pixels (truncated or corrupt file?)" + (why.empty() ? "" : ": " + why));
}

TileLayout layout_of(TIFF* tif) {
    TileLayout l;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &l.width);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &l.height);
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &l.tile_width);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &l.tile_height);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &l.samples);
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &l.planar);
    return l;
}

}  // namespace

bool oiio_misreads_tiff(int bits_per_sample, bool floating_point, bool tiled) {
    return tiled && floating_point && bits_per_sample == 64;
}

std::vector<unsigned char> read_tiled_tiff_channel(const std::string& path, int channel,
                                                   std::size_t sample_bytes) {
    quiet_libtiff();
    std::unique_ptr<TIFF, TiffCloser> tif(TIFFOpen(path.c_str(), "r"));
    if (!tif) fail(path);
    const TileLayout l = layout_of(tif.get());
    if (l.tile_width == 0 || l.tile_height == 0 || channel >= l.samples) fail(path);

    const bool separate = l.planar == PLANARCONFIG_SEPARATE;
    const std::size_t pixel_bytes = sample_bytes * (separate ? 1 : l.samples);
    const std::size_t offset = separate ? 0 : sample_bytes * std::size_t(channel);
    std::vector<unsigned char> tile(std::size_t(TIFFTileSize(tif.get())));
    std::vector<unsigned char> out(std::size_t(l.width) * l.height * sample_bytes);
    for (std::uint32_t y0 = 0; y0 < l.height; y0 += l.tile_height) {
        for (std::uint32_t x0 = 0; x0 < l.width; x0 += l.tile_width) {
            const auto sample = tsample_t(separate ? channel : 0);
            if (TIFFReadTile(tif.get(), tile.data(), x0, y0, 0, sample) < 0) fail(path);
            const std::uint32_t rows = std::min(l.tile_height, l.height - y0);
            const std::uint32_t cols = std::min(l.tile_width, l.width - x0);
            for (std::uint32_t r = 0; r < rows; ++r) {
                const unsigned char* src = tile.data() + std::size_t(r) * l.tile_width * pixel_bytes + offset;
                unsigned char* dst = out.data() + (std::size_t(y0 + r) * l.width + x0) * sample_bytes;
                for (std::uint32_t c = 0; c < cols; ++c)
                    std::memcpy(dst + c * sample_bytes, src + c * pixel_bytes, sample_bytes);
            }
        }
    }
    return out;
}

}  // namespace hillshadow::io
