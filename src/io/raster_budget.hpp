// Plausibility of a raster's claimed size, checked before anything of that size is allocated:
// against the file (compressed data cannot expand beyond its codec's ratio) and against the
// machine (the estimated peak of a run against the memory available). Header-only: both the
// libtiff reader in the library and the OpenImageIO module use it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include <sys/resource.h>

#include "hillshadow/error.hpp"

namespace hillshadow::io {

/// Bytes a run may hold per pixel at its peak (heights, the canonical copy, the SMap buffers,
/// masks and the output), rounded up.
inline constexpr double kPeakBytesPerPixel = 20.0;

/// The largest expansion of a few codecs: DEFLATE emits at most 258 bytes per 2 bits
/// (~1032:1); LZW at most 4096 bytes per 9-bit code; PackBits and RLE 128 bytes per 2.
inline constexpr double kDeflateMaxRatio = 1032.0;
inline constexpr double kLzwMaxRatio = 4096.0 * 8.0 / 9.0;
inline constexpr double kRunLengthMaxRatio = 64.0;
/// For codecs without a small bound (ZSTD, LZMA, PIZ, ...): still rejects a header alone.
inline constexpr double kUnknownMaxRatio = 1 << 20;

/// MemAvailable of /proc/meminfo, lowered to RLIMIT_AS when that is set; 0 when unknown.
inline double available_memory_bytes() {
    double available = 0;
    if (std::FILE* f = std::fopen("/proc/meminfo", "re")) {
        char line[256];
        while (std::fgets(line, sizeof line, f)) {
            unsigned long long kb = 0;
            if (std::sscanf(line, "MemAvailable: %llu kB", &kb) == 1) {
                available = double(kb) * 1024.0;
                break;
            }
        }
        std::fclose(f);
    }
    struct rlimit limit {};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        const double as = double(limit.rlim_cur);
        if (available == 0 || as < available) available = as;
    }
    return available;
}

inline std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
    return text;
}

inline std::string size_text(double width, double height) {
    char text[64];
    std::snprintf(text, sizeof text, "%.0f x %.0f", width, height);
    return text;
}

/// @exception Error  the estimated peak of a run on width x height pixels exceeds the memory
///                   available (nothing is checked when that is unknown).
inline void check_memory_for(const std::string& path, double width, double height) {
    const double needed = width * height * kPeakBytesPerPixel;
    const double available = available_memory_bytes();
    if (available > 0 && needed > available)
        throw Error(path + ": " + size_text(width, height) + " pixels need about " + gigabytes(needed) +
                    " of memory; only " + gigabytes(available) + " is available");
}

/// @exception Error  `decoded` bytes of samples cannot come out of `stored` bytes of data
///                   compressed with a codec of ratio at most max_ratio.
inline void check_expansion(const std::string& path, double width, double height, double decoded, double stored,
                            double max_ratio, const std::string& codec) {
    if (decoded <= stored * max_ratio + 4096.0) return;  // a block's worth of slack for headers and padding
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.0f", max_ratio);
    throw Error(path + ": claims " + size_text(width, height) + " pixels (" + gigabytes(decoded) +
                ") but holds " + std::to_string(std::uint64_t(stored)) + " bytes of " + codec +
                " data, more than a " + ratio + ":1 expansion (truncated or corrupt file?)");
}

}  // namespace hillshadow::io
