// The first check of every input path (the DEM, context rasters): a regular, non-empty file.
#pragma once

#include <string>

namespace hillshadow::io {

/// Decided by stat() alone, before anything opens the path (a FIFO would block, /dev/zero
/// never end). @exception Error  missing, a directory, FIFO, device or socket, or empty.
void require_regular_file(const std::string& path);

}  // namespace hillshadow::io
