// EXR and PNG output through OpenImageIO (no georeferencing in either).
#pragma once

#include <string>

#include "hillshadow/io.hpp"

namespace hillshadow::io {

/// Rejects data the format cannot hold (PNG: UInt8 only, at most 4 bands). @exception UsageError
void check_oiio_output(const OutputRaster& raster, OutputFormat format, const std::string& target);

/// Writes raster to file_path (a temporary; messages name target). @exception Error
void write_with_oiio(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                     OutputFormat format, const WriteOptions& options);

}  // namespace hillshadow::io
