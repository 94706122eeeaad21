// read_dem: TIFFs through libtiff/libgeotiff here; every other raster through the OpenImageIO
// module, loaded only then (see oiio_module_api.hpp for why it is a separate module).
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
    // Decided by stat() alone, before anything opens the path: opening a FIFO blocks until a
    // writer appears, and a device such as /dev/zero never ends.
    std::error_code ec;
    const auto status = fs::status(path, ec);
    switch (status.type()) {
        case fs::file_type::not_found: throw Error(path + ": no such file");
        case fs::file_type::regular: break;
        case fs::file_type::directory: throw Error(path + ": is a directory, not a raster");
        case fs::file_type::fifo: throw Error(path + ": is a FIFO (named pipe), not a regular file");
        case fs::file_type::character: throw Error(path + ": is a character device, not a regular file");
        case fs::file_type::block: throw Error(path + ": is a block device, not a regular file");
        case fs::file_type::socket: throw Error(path + ": is a socket, not a regular file");
        default:
            throw Error(path + (ec ? ": cannot access: " + ec.message() : std::string(": not a regular file")));
    }
    if (fs::file_size(path, ec) == 0 && !ec) throw Error(path + ": empty file, not a raster");
}

}  // namespace io

Dem read_dem(const std::string& path, const std::string& band) {
    io::require_regular_file(path);
    // By content, not by extension: OpenImageIO, too, recognises a TIFF whatever its name.
    if (io::has_tiff_signature(path)) return io::read_tiff_dem(path, band);
    return io::oiio_module("cannot read " + path).read_dem(path, band);
}

}  // namespace hillshadow
