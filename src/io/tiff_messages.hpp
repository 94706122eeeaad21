// libtiff reports problems through process-wide handlers that print to stderr by default. The
// command line promises a single error line, so every libtiff call made here goes through
// quiet_libtiff(), which routes those messages into a buffer instead; the caller can then fold
// the first one into its exception text. libtiff's handlers are process-wide, so the buffer
// is too (guarded by a mutex), rather than per thread.
#pragma once

#include <string>

namespace hillshadow::io {

/// Installs the silent warning and error handlers (again each time: OpenImageIO, once loaded,
/// installs its own when it tries a file as a TIFF) and forgets the messages recorded so far.
void quiet_libtiff();

/// The first libtiff error recorded since quiet_libtiff(), or "".
std::string first_libtiff_error();

}  // namespace hillshadow::io
