// libFuzzer target: the VRT reader (the one-pass scan of the sources and their DstRect, the
// header's parse with tinyxml2, and each source's own parse) on arbitrary bytes. Any
// hillshadow::Error is a correct answer; a crash, a sanitizer report or a hang is a bug, and
// so is a parsed source that is not where the scan placed it.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "hillshadow/error.hpp"
#include "io/vrt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static hillshadow::fuzz::InputFile file;
    const std::string& path = file.hold(data, size);
    try {
        const hillshadow::io::VrtMosaic vrt = hillshadow::io::read_vrt(path, size % 2 ? "1" : "");
        for (const hillshadow::MosaicSource& pending : vrt.sources) {
            try {
                const hillshadow::MosaicSource s = hillshadow::io::parse_vrt_source(pending);
                if (s.x0 != pending.x0 || s.y0 != pending.y0 || s.file_window.width != pending.file_window.width ||
                    s.file_window.height != pending.file_window.height)
                    __builtin_trap();
            } catch (const hillshadow::Error&) {
            }
        }
    } catch (const hillshadow::Error&) {
    }
    return 0;
}
