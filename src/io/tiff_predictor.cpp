#include "io/tiff_predictor.hpp"

#include <type_traits>
#include <cstdint>
#include <cstring>

namespace hillshadow::io {
namespace {

// Each byte is the difference from the byte `stride` places before it, along the whole row.
void accumulate(unsigned char* row, std::size_t size, std::size_t stride) {
    if (stride == 1) {
        unsigned char sum = 0;  // carried in a register: the point of doing this ourselves
        for (std::size_t i = 0; i < size; ++i) row[i] = sum = static_cast<unsigned char>(sum + row[i]);
        return;
    }
    for (std::size_t i = stride; i < size; ++i) row[i] = static_cast<unsigned char>(row[i] + row[i - stride]);
}

// The row holds byte planes: first the most significant byte of every sample, then the next
// byte of every sample, ...; out receives whole samples in the machine's byte order.
template <std::size_t B>
void planes_to_samples(const unsigned char* planes, std::size_t n, unsigned char* out) {
    using Word = std::conditional_t<B == 2, std::uint16_t, std::conditional_t<B == 4, std::uint32_t, std::uint64_t>>;
    for (std::size_t j = 0; j < n; ++j) {
        Word value = 0;
        for (std::size_t k = 0; k < B; ++k) value = Word(value << 8) | planes[k * n + j];
        std::memcpy(out + j * B, &value, B);
    }
}

// libtiff byte-swaps the decoded block of a file in the other byte order; with its predictor
// turned off that swap lands on the byte planes, so it is reverted (the swap is an involution).
void unswap(TIFF* tif, unsigned char* data, std::size_t bytes, std::size_t sample_bytes) {
    if (!TIFFIsByteSwapped(tif)) return;
    if (sample_bytes == 2) TIFFSwabArrayOfShort(reinterpret_cast<std::uint16_t*>(data), tmsize_t(bytes / 2));
    if (sample_bytes == 4) TIFFSwabArrayOfLong(reinterpret_cast<std::uint32_t*>(data), tmsize_t(bytes / 4));
    if (sample_bytes == 8) TIFFSwabArrayOfLong8(reinterpret_cast<std::uint64_t*>(data), tmsize_t(bytes / 8));
}

}  // namespace

bool take_over_float_predictor(TIFF* tif) {
    std::uint16_t predictor = PREDICTOR_NONE;
    if (!TIFFGetField(tif, TIFFTAG_PREDICTOR, &predictor) || predictor != PREDICTOR_FLOATINGPOINT) return false;
    // Allowed on a file opened for reading: it only changes how libtiff sets up its decoder
    // (on the first block), and a read-only file is never rewritten.
    return TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_NONE) == 1;
}

bool undo_float_predictor(TIFF* tif, unsigned char* rows_start, std::size_t rows, std::size_t row_bytes,
                          std::size_t stride, std::size_t sample_bytes, std::vector<unsigned char>& scratch) {
    if (row_bytes % (sample_bytes * stride) != 0) return false;
    unswap(tif, rows_start, rows * row_bytes, sample_bytes);
    scratch.resize(row_bytes);
    const std::size_t n = row_bytes / sample_bytes;
    for (std::size_t r = 0; r < rows; ++r) {
        unsigned char* row = rows_start + r * row_bytes;
        accumulate(row, row_bytes, stride);
        if (sample_bytes == 2) planes_to_samples<2>(row, n, scratch.data());
        else if (sample_bytes == 4) planes_to_samples<4>(row, n, scratch.data());
        else planes_to_samples<8>(row, n, scratch.data());
        std::memcpy(row, scratch.data(), row_bytes);
    }
    return true;
}

}  // namespace hillshadow::io
