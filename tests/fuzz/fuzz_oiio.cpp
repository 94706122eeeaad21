// libFuzzer target: the OpenImageIO reader of the module (format chosen by signature, size
// checks, channel choice, sample conversion) on arbitrary bytes, OpenEXR and PNG above all.
// Any hillshadow::Error is a correct answer; a crash, a sanitizer report, a hang or an
// allocation beyond libFuzzer's limit is a bug (in hillshadow or in what it hands the bytes to).
#include <cstddef>
#include <cstdint>

#include <OpenImageIO/imageio.h>

#include "fuzz_input.hpp"
#include "hillshadow/error.hpp"
#include "io/oiio_reader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    OIIO::attribute("threads", 1);  // reproducible runs, and no pool of idle threads per process
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static hillshadow::fuzz::InputFile file;
    const std::string& path = file.hold(data, size);
    try {
        const hillshadow::Dem dem = hillshadow::io::read_with_oiio(path, size % 2 ? "1" : "");
        if (dem.heights.size() != dem.pixel_count()) __builtin_trap();
    } catch (const hillshadow::Error&) {
    }
    return 0;
}
