// libFuzzer target: the GeoTIFF reader (libtiff pixels, libgeotiff georeferencing, the size
// checks) on arbitrary bytes. Any hillshadow::Error is a correct answer; a crash, a sanitizer
// report, a hang or an allocation beyond libFuzzer's limit is a bug.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "hillshadow/error.hpp"
#include "io/tiff_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static hillshadow::fuzz::InputFile file;
    const std::string& path = file.hold(data, size);
    try {
        // Band 1 whatever the band count, so that multi-band files reach the pixels too.
        const hillshadow::Dem dem = hillshadow::io::read_tiff_dem(path, size % 2 ? "1" : "");
        if (dem.heights.size() != dem.pixel_count()) __builtin_trap();
    } catch (const hillshadow::Error&) {
    }
    return 0;
}
