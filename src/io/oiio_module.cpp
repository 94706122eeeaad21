// The OpenImageIO module's entry point (see oiio_module_api.hpp).
#include "hillshadow/version.hpp"
#include "io/oiio_module_api.hpp"
#include "io/oiio_reader.hpp"
#include "io/oiio_writer.hpp"

extern "C" const hillshadow::io::OiioModule* hillshadow_oiio_module() {
    static const hillshadow::io::OiioModule table = [] {
        hillshadow::io::OiioModule t;
        t.version = hillshadow::kVersion;
        t.read_dem = hillshadow::io::read_with_oiio;
        t.write_image = hillshadow::io::write_with_oiio;
        return t;
    }();
    return &table;
}
