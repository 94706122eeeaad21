#include "io/tiff_pixels.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <utility>

#include "hillshadow/error.hpp"
#include "io/geotiff_georef.hpp"
#include "io/sample_convert.hpp"
#include "io/tiff_messages.hpp"
#include "io/tiff_predictor.hpp"

namespace hillshadow::io {
namespace {

// Converts `count` samples of one decoded row, starting at sample `first` and `stride` samples
// apart (the bands of a pixel-interleaved file), into out; returns the nodata count.
using RowConverter = std::size_t (*)(const unsigned char* row, std::size_t first, std::size_t stride,
                                     std::size_t count, int bits, std::optional<double> nodata, float* out);

template <class T>
std::size_t convert_row(const unsigned char* row, std::size_t first, std::size_t stride, std::size_t count,
                        int, std::optional<double> nodata, float* out) {
    // The block buffer is 8-byte aligned and rows hold whole samples: every T is T-aligned.
    return convert_samples(reinterpret_cast<const T*>(row) + first, stride, count, nodata, out);
}

// An n-bit unsigned sample (GDAL's NBITS=9..31), packed most significant bit first.
std::uint32_t packed_sample(const unsigned char* row, std::size_t bit, int bits) {
    const std::size_t first_byte = bit >> 3;
    const int skip = int(bit & 7);
    const int bytes = (skip + bits + 7) >> 3;  // at most 5 for 31 bits
    std::uint64_t window = 0;
    for (int i = 0; i < bytes; ++i) window = (window << 8) | row[first_byte + std::size_t(i)];
    const int shift = bytes * 8 - skip - bits;
    return std::uint32_t((window >> shift) & ((std::uint64_t(1) << bits) - 1));
}

// The stored integers themselves, as GDAL reads them (OpenImageIO 2.4 rescaled them to the
// full 16-bit range, e.g. 12-bit 483 to 7729).
std::size_t convert_packed_row(const unsigned char* row, std::size_t first, std::size_t stride,
                               std::size_t count, int bits, std::optional<double> nodata, float* out) {
    std::vector<std::uint32_t> values(count);
    for (std::size_t i = 0; i < count; ++i)
        values[i] = packed_sample(row, (first + i * stride) * std::size_t(bits), bits);
    return convert_samples(values.data(), 1, count, nodata, out);
}

bool is_unsigned(const PixelLayout& l) {
    return l.format == SAMPLEFORMAT_UINT || l.format == SAMPLEFORMAT_VOID;
}

bool is_packed(const PixelLayout& l) {
    return is_unsigned(l) && l.bits > 8 && l.bits < 32 && l.bits != 16;
}

RowConverter converter_for(const PixelLayout& l) {
    if (is_packed(l)) return convert_packed_row;
    if (is_unsigned(l) && l.bits == 16) return convert_row<std::uint16_t>;
    if (is_unsigned(l) && l.bits == 32) return convert_row<std::uint32_t>;
    if (l.format == SAMPLEFORMAT_INT && l.bits == 16) return convert_row<std::int16_t>;
    if (l.format == SAMPLEFORMAT_INT && l.bits == 32) return convert_row<std::int32_t>;
    if (l.format == SAMPLEFORMAT_IEEEFP && l.bits == 16) return convert_row<Half16>;
    if (l.format == SAMPLEFORMAT_IEEEFP && l.bits == 32) return convert_row<float>;
    if (l.format == SAMPLEFORMAT_IEEEFP && l.bits == 64) return convert_row<double>;
    return nullptr;
}

[[noreturn]] void fail(const std::string& path) {
    const std::string why = first_libtiff_error();
    throw Error(path + ": cannot read the pixels (truncated or corrupt file?)" + (why.empty() ? "" : ": " + why));
}

// How one band is spread over the decoded blocks.
struct BandAccess {
    tsample_t plane = 0;    // the plane holding the band (PlanarConfig=Separate), else 0
    std::size_t first = 0;  // index of the band's first sample in a row
    std::size_t stride = 1; // samples from one pixel's band value to the next
    tmsize_t block_bytes = 0, row_bytes = 0;
    bool float_predictor = false;  // Predictor=3, undone here rather than by libtiff
};

BandAccess band_access(TIFF* tif, const PixelLayout& l, int channel) {
    BandAccess a;
    const bool separate = l.planar == PLANARCONFIG_SEPARATE && l.samples > 1;
    a.plane = tsample_t(separate ? channel : 0);
    a.first = separate ? 0 : std::size_t(channel);
    a.stride = separate ? 1 : l.samples;
    // Per plane for separate planes; a strip is rows-per-strip rows (fewer in the last one).
    a.block_bytes = l.tiled ? TIFFTileSize(tif) : TIFFStripSize(tif);
    a.row_bytes = l.tiled ? TIFFTileRowSize(tif) : TIFFScanlineSize(tif);
    a.float_predictor = (l.bits == 16 || l.bits == 32 || l.bits == 64) && take_over_float_predictor(tif);
    return a;
}

// Where decoded pixels go: the file's columns [x0, x1) and rows [y0, y1), pixel (x0, y0)
// at out[0], rows `stride` floats apart.
struct Clip {
    std::uint32_t x0, y0, x1, y1;
    float* out;
    std::size_t stride;
};

// Decodes blocks (strips or tiles) of one band and converts them into the heights.
class BandReader {
public:
    BandReader(TIFF* tif, const PixelLayout& l, int channel, std::optional<double> nodata, const std::string& path)
        : tif_(tif), l_(l), a_(band_access(tif, l, channel)), convert_(converter_for(l)), nodata_(nodata), path_(path) {
        if (!convert_ || a_.block_bytes <= 0 || a_.row_bytes <= 0 || l.block_width == 0 || l.block_height == 0)
            fail(path);
        // uint64_t elements: the buffer is aligned for every sample type.
        storage_.resize((std::size_t(a_.block_bytes) + 7) / 8);
    }

    // The part of the block whose top-left pixel is (x0, y0) that lies in `clip`.
    std::size_t read_block(std::uint32_t x0, std::uint32_t y0, const Clip& clip) {
        const std::uint32_t rows = std::min(l_.block_height, l_.height - y0);
        const std::uint32_t cols = std::min(l_.block_width, l_.width - x0);
        const std::uint32_t c0 = std::max(x0, clip.x0), c1 = std::min(x0 + cols, clip.x1);
        const std::uint32_t r0 = std::max(y0, clip.y0), r1 = std::min(y0 + rows, clip.y1);
        if (c0 >= c1 || r0 >= r1) return 0;
        unsigned char* buffer = reinterpret_cast<unsigned char*>(storage_.data());
        const std::uint32_t index = l_.tiled ? TIFFComputeTile(tif_, x0, y0, 0, a_.plane)
                                             : TIFFComputeStrip(tif_, y0, a_.plane);
        const tmsize_t got = l_.tiled ? TIFFReadEncodedTile(tif_, index, buffer, a_.block_bytes)
                                      : TIFFReadEncodedStrip(tif_, index, buffer, a_.block_bytes);
        if (got < tmsize_t(rows) * a_.row_bytes) fail_block(index);
        if (a_.float_predictor &&
            !undo_float_predictor(tif_, buffer, rows, std::size_t(a_.row_bytes), a_.stride, l_.bits / 8u, scratch_))
            fail_block(index);
        std::size_t invalid = 0;
        for (std::uint32_t r = r0; r < r1; ++r)
            invalid += convert_(buffer + std::size_t(r - y0) * std::size_t(a_.row_bytes),
                                a_.first + std::size_t(c0 - x0) * a_.stride, a_.stride, c1 - c0, l_.bits, nodata_,
                                clip.out + std::size_t(r - clip.y0) * clip.stride + (c0 - clip.x0));
        return invalid;
    }

private:
    // libtiff is silent about some failures (a tile past the end of a memory-mapped file), so
    // the reason is then worked out here.
    [[noreturn]] void fail_block(std::uint32_t index) const {
        std::string why = first_libtiff_error();
        if (why.empty()) why = block_problem(index);
        throw Error(path_ + ": cannot read the pixels (truncated or corrupt file?): " + why);
    }

    std::string block_problem(std::uint32_t index) const {
        const std::string block = (l_.tiled ? "tile " : "strip ") + std::to_string(index);
        const std::uint64_t end = TIFFGetStrileOffset(tif_, index) + TIFFGetStrileByteCount(tif_, index);
        std::error_code ec;
        const std::uintmax_t size = std::filesystem::file_size(path_, ec);
        if (!ec && end > size)
            return block + " ends at byte " + std::to_string(end) + ", past the end of the file (" +
                   std::to_string(size) + " bytes)";
        return block + " cannot be decoded";
    }

    TIFF* tif_;
    const PixelLayout& l_;
    BandAccess a_;
    RowConverter convert_;
    std::optional<double> nodata_;
    const std::string& path_;
    std::vector<std::uint64_t> storage_;
    std::vector<unsigned char> scratch_;
};

}  // namespace

PixelLayout pixel_layout(TIFF* tif) {
    PixelLayout l;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &l.width);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &l.height);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &l.samples);
    TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &l.bits);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &l.format);
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &l.planar);
    l.tiled = TIFFIsTiled(tif) != 0;
    if (l.tiled) {
        TIFFGetField(tif, TIFFTAG_TILEWIDTH, &l.block_width);
        TIFFGetField(tif, TIFFTAG_TILELENGTH, &l.block_height);
    } else {
        l.block_width = l.width;
        TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &l.block_height);
        l.block_height = std::min(l.block_height, l.height);  // the default is 2^32 - 1
    }
    return l;
}

std::string sample_type_of(const PixelLayout& l) {
    if (!converter_for(l)) return "";
    if (is_packed(l)) return l.bits < 16 ? "uint16" : "uint32";  // the type GDAL reports
    if (l.format == SAMPLEFORMAT_IEEEFP) return l.bits == 16 ? "half" : "float" + std::to_string(l.bits);
    return (is_unsigned(l) ? "uint" : "int") + std::to_string(l.bits);
}

std::string sample_type_name(const PixelLayout& l) {
    const std::string bits = std::to_string(l.bits);
    switch (l.format) {
        case SAMPLEFORMAT_INT: return "int" + bits;
        case SAMPLEFORMAT_IEEEFP: return l.bits == 16 ? "half" : "float" + bits;
        case SAMPLEFORMAT_COMPLEXINT: return "complex int" + std::to_string(l.bits / 2);
        case SAMPLEFORMAT_COMPLEXIEEEFP: return "complex float" + std::to_string(l.bits / 2);
        default: return "uint" + bits;
    }
}

namespace {

/// The top-left corners of the blocks that meet the clip.
std::vector<std::pair<std::uint32_t, std::uint32_t>> blocks_meeting(const PixelLayout& l, const Clip& clip) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> blocks;
    const std::uint32_t first_row = clip.y0 - clip.y0 % l.block_height, first_col = clip.x0 - clip.x0 % l.block_width;
    for (std::uint32_t by = first_row; by < clip.y1; by += l.block_height)
        for (std::uint32_t bx = first_col; bx < clip.x1; bx += l.block_width) blocks.emplace_back(bx, by);
    return blocks;
}

/// A second handle on the same file and directory for one decoding thread: libtiff's
/// decoder state lives in the handle, so handles decode in parallel.
TiffHandle open_for_thread(TIFF* tif, const std::string& path) {
    TiffHandle own(TIFFOpen(path.c_str(), "r"));
    if (!own || !TIFFSetDirectory(own.get(), TIFFCurrentDirectory(tif))) fail(path);
    return own;
}

/// Decodes the blocks that meet the clip. Many blocks are decoded in parallel, one handle
/// per thread (decoding DEFLATE is most of reading a DEM); the first error is rethrown.
std::size_t read_clip(TIFF* tif, const PixelLayout& l, int channel, std::optional<double> nodata, const Clip& clip,
                      const std::string& path) {
    quiet_libtiff();  // only errors from decoding belong in the message
    const auto blocks = blocks_meeting(l, clip);
    const long count = long(blocks.size());
    constexpr long kBlocksPerThread = 8;  // below this, opening more handles does not pay
    const int threads = int(std::min<long>(omp_get_max_threads(), count / kBlocksPerThread));
    if (threads <= 1) {
        BandReader reader(tif, l, channel, nodata, path);
        std::size_t invalid = 0;
        for (const auto& [bx, by] : blocks) invalid += reader.read_block(bx, by, clip);
        return invalid;
    }
    // An exception must not leave an OpenMP construct (that terminates the process): each is
    // caught where it is thrown, the first kept, and the remaining blocks skipped.
    std::size_t invalid = 0;
    std::exception_ptr error;
    std::mutex error_mutex;
    std::atomic<bool> failed{false};
    const auto keep_first = [&] {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
    };
#pragma omp parallel num_threads(threads) reduction(+ : invalid)
    {
        // Thread 0 decodes with the caller's handle, the others with their own.
        TiffHandle own;
        std::optional<BandReader> reader;
        try {
            if (omp_get_thread_num() != 0) own = open_for_thread(tif, path);
            reader.emplace(own ? own.get() : tif, l, channel, nodata, path);
        } catch (...) {
            keep_first();
        }
#pragma omp for schedule(dynamic, 4)
        for (long k = 0; k < count; ++k) {
            if (failed || !reader) continue;
            try {
                invalid += reader->read_block(blocks[k].first, blocks[k].second, clip);
            } catch (...) {
                keep_first();
            }
        }
    }
    if (error) std::rethrow_exception(error);
    return invalid;
}

}  // namespace

std::size_t read_band(TIFF* tif, const PixelLayout& l, int channel, std::optional<double> nodata,
                      std::vector<float>& out, const std::string& path) {
    out.resize(std::size_t(l.width) * l.height);
    return read_clip(tif, l, channel, nodata, Clip{0, 0, l.width, l.height, out.data(), l.width}, path);
}

std::size_t read_band_window(TIFF* tif, const PixelLayout& l, int channel, std::optional<double> nodata,
                             std::uint32_t x0, std::uint32_t y0, std::uint32_t width, std::uint32_t height,
                             float* out, std::size_t out_stride, const std::string& path) {
    return read_clip(tif, l, channel, nodata, Clip{x0, y0, x0 + width, y0 + height, out, out_stride}, path);
}

}  // namespace hillshadow::io
