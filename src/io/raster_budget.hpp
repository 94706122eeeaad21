// Plausibility of a raster's claimed size, checked before anything of that size is allocated:
// against the file (compressed data cannot expand beyond its codec's ratio) and against the
// machine (the estimated peak of a run against the memory available). Header-only: both the
// libtiff reader in the library and the OpenImageIO module use it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
/// ZSTD: a 4-byte RLE block stands for up to 128 KiB.
inline constexpr double kZstdMaxRatio = 32768.0;
/// For codecs without a small bound (LZMA, PIZ, ...): generous, and still rejects a header alone.
inline constexpr double kUnknownMaxRatio = 65536.0;

namespace budget_detail {

inline void lower_to(double& available, double candidate) {
    if (candidate > 0 && (available == 0 || candidate < available)) available = candidate;
}

// The first number of the first line of a file starting with `prefix` (or of the file).
inline double number_in(const char* path, const char* format) {
    double value = 0;
    if (std::FILE* f = std::fopen(path, "re")) {
        char line[512];
        while (std::fgets(line, sizeof line, f)) {
            unsigned long long n = 0;
            if (std::sscanf(line, format, &n) == 1) {
                value = double(n);
                break;
            }
        }
        std::fclose(f);
    }
    return value;
}

// What the process's cgroup (v2) still allows: memory.max less memory.current; 0 without limit.
inline double cgroup_room() {
    char line[512] = {};
    std::FILE* f = std::fopen("/proc/self/cgroup", "re");
    if (!f) return 0;
    std::string group;
    while (std::fgets(line, sizeof line, f))
        if (std::strncmp(line, "0::", 3) == 0) {
            group = line + 3;
            while (!group.empty() && (group.back() == '\n' || group.back() == '\r')) group.pop_back();
            break;
        }
    std::fclose(f);
    if (group.empty()) return 0;
    const std::string dir = "/sys/fs/cgroup" + (group == "/" ? std::string() : group);
    const double max = number_in((dir + "/memory.max").c_str(), "%llu");  // "max": no number, 0
    if (max == 0) return 0;
    const double current = number_in((dir + "/memory.current").c_str(), "%llu");
    return max > current ? max - current : 1;
}

}  // namespace budget_detail

/// The memory a run may count on, in bytes: the smallest of MemAvailable (/proc/meminfo), the
/// room left in the cgroup's memory.max, RLIMIT_AS, and HILLSHADOW_MEMORY_MB when set; 0 when
/// none is known.
inline double available_memory_bytes() {
    double available = 0;
    budget_detail::lower_to(available, budget_detail::number_in("/proc/meminfo", "MemAvailable: %llu kB") * 1024.0);
    budget_detail::lower_to(available, budget_detail::cgroup_room());
    struct rlimit limit {};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        budget_detail::lower_to(available, double(limit.rlim_cur));
    if (const char* mb = std::getenv("HILLSHADOW_MEMORY_MB"); mb && *mb) {
        char* end = nullptr;
        const double value = std::strtod(mb, &end);
        if (end != mb && *end == '\0' && value > 0) budget_detail::lower_to(available, value * 1e6);
    }
    return available;
}

inline std::string gigabytes(double bytes) {
    char text[32];
    if (bytes < 1e9) std::snprintf(text, sizeof text, "%.0f MB", bytes / 1e6);
    else std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
    return text;
}

inline std::string size_text(double width, double height) {
    char text[64];
    std::snprintf(text, sizeof text, "%.0f x %.0f", width, height);
    return text;
}

/// What a user can do about a DEM too large for the memory (a GeoTIFF is read by windows).
inline constexpr const char* kSplitWithSrcwin =
    "compute it in parts with --srcwin XOFF YOFF XSIZE YSIZE (the rest of the DEM stays context; see TILES in "
    "hillshadow(1))";
inline constexpr const char* kSplitIntoTiles =
    "cut it into GeoTIFF tiles (gdal_translate -srcwin) and compute each with --context (see TILES in hillshadow(1))";

namespace budget_detail {
/// The refusal of both checks below: "HEAD about N of memory; only M is available: ADVICE".
inline void refuse_beyond_available(const std::string& head, double needed, const char* advice) {
    const double available = available_memory_bytes();
    if (available > 0 && needed > available)
        throw Error(head + " about " + gigabytes(needed) + " of memory; only " + gigabytes(available) +
                    " is available: " + advice);
}
}  // namespace budget_detail

/// @exception Error  the estimated peak of a run on width x height pixels, bytes_per_pixel
///                   each, exceeds the memory available (nothing is checked when that is
///                   unknown); the message ends with `advice`.
inline void check_memory_for(const std::string& path, double width, double height, const char* advice,
                             double bytes_per_pixel = kPeakBytesPerPixel) {
    budget_detail::refuse_beyond_available(path + ": " + size_text(width, height) + " pixels need",
                                           width * height * bytes_per_pixel, advice);
}

/// @exception Error  `needed` bytes exceed the memory available (nothing is checked when that
///                   is unknown); the message names `what` and ends with `advice`.
inline void check_bytes_for(const std::string& what, double needed, const char* advice) {
    budget_detail::refuse_beyond_available(what + ": needs", needed, advice);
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
