// read_dem: TIFFs through libtiff/libgeotiff here; every other raster through the OpenImageIO
// module, loaded only then (see oiio_module_api.hpp for why it is a separate module).
#include <filesystem>
#include <string>

#include "hillshadow/error.hpp"
#include "hillshadow/raster.hpp"
#include "io/oiio_loader.hpp"
#include "io/tiff_reader.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

void require_regular_file(const std::string& path) {
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (!fs::exists(status)) throw Error(path + ": no such file");
    if (fs::is_directory(status)) throw Error(path + ": is a directory, not a raster");
    if (fs::is_regular_file(status) && fs::file_size(path, ec) == 0)
        throw Error(path + ": empty file, not a raster");
}

}  // namespace

Dem read_dem(const std::string& path, const std::string& band) {
    require_regular_file(path);
    // By content, not by extension: OpenImageIO, too, recognises a TIFF whatever its name.
    if (io::has_tiff_signature(path)) return io::read_tiff_dem(path, band);
    return io::oiio_module("cannot read " + path).read_dem(path, band);
}

}  // namespace hillshadow
