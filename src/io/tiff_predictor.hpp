// The floating-point predictor (TIFF Technical Note 3, Predictor=3), undone here instead of by
// libtiff: libtiff accumulates the bytes through memory, one store-to-load round trip per
// byte, which made it most of the read time of a compressed Float32 DEM (~45 ms of ~65 ms
// for 2048 x 2048 on a desktop core); the loops below do the same work several times faster.
#pragma once

#include <cstddef>
#include <vector>

#include <tiffio.h>

namespace hillshadow::io {

/// When the file uses Predictor=3, turns libtiff's decoding of it off, so that blocks decode
/// to the predicted bytes; the caller then undoes it with undo_float_predictor. Call before the
/// first block is decoded. @return whether the caller must undo the predictor.
bool take_over_float_predictor(TIFF* tif);

/// Undoes Predictor=3 on `rows` decoded rows of row_bytes bytes each (libtiff's strip or tile
/// rows); afterwards they hold samples in the machine's byte order.
/// @param stride        samples per pixel in a row (1 for planar-separate files)
/// @param sample_bytes  2, 4 or 8
/// @return false when the rows are not made of whole pixels (corrupt file).
bool undo_float_predictor(TIFF* tif, unsigned char* rows_start, std::size_t rows, std::size_t row_bytes,
                          std::size_t stride, std::size_t sample_bytes, std::vector<unsigned char>& scratch);

}  // namespace hillshadow::io
