// read_dem: TIFFs through libtiff/libgeotiff here; every other raster through the OpenImageIO
// module, loaded only then (see oiio_module_api.hpp for why it is a separate module).
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "hillshadow/error.hpp"
#include "hillshadow/raster.hpp"
#include "io/input_file.hpp"
#include "io/oiio_loader.hpp"
#include "io/tiff_reader.hpp"

namespace hillshadow {
namespace io {

namespace fs = std::filesystem;

void require_regular_file(const std::string& path) {
    // Decided by one stat() alone, before anything opens the path: opening a FIFO blocks until
    // a writer appears, and a device such as /dev/zero never ends. (One call gives the type and
    // the size: a 900-tile --context asks it of every tile.)
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) throw Error(path + ": no such file");
        throw Error(path + ": cannot access: " + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) throw Error(path + ": is a directory, not a raster");
    if (S_ISFIFO(st.st_mode)) throw Error(path + ": is a FIFO (named pipe), not a regular file");
    if (S_ISCHR(st.st_mode)) throw Error(path + ": is a character device, not a regular file");
    if (S_ISBLK(st.st_mode)) throw Error(path + ": is a block device, not a regular file");
    if (S_ISSOCK(st.st_mode)) throw Error(path + ": is a socket, not a regular file");
    if (!S_ISREG(st.st_mode)) throw Error(path + ": not a regular file");
    if (st.st_size == 0) throw Error(path + ": empty file, not a raster");
}

}  // namespace io

Dem read_dem(const std::string& path, const std::string& band) {
    io::require_regular_file(path);
    // By content, not by extension: OpenImageIO, too, recognises a TIFF whatever its name.
    if (io::has_tiff_signature(path)) return io::read_tiff_dem(path, band);
    return io::oiio_module("cannot read " + path).read_dem(path, band);
}

}  // namespace hillshadow
