#include "io/tiff_messages.hpp"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include <tiffio.h>

namespace hillshadow::io {
namespace {

std::mutex g_mutex;
std::string g_first_error;

void record_error(const char* module, const char* fmt, va_list ap) {
    char text[512];
    std::vsnprintf(text, sizeof text, fmt, ap);
    std::lock_guard lock(g_mutex);
    if (!g_first_error.empty()) return;  // later errors are usually consequences of the first
    g_first_error = (module && *module) ? std::string(module) + ": " + text : std::string(text);
}

// Warnings (unknown tags, odd but readable layouts) are not worth a line on stderr.
void ignore_warning(const char*, const char*, va_list) {}

}  // namespace

void quiet_libtiff() {
    TIFFSetErrorHandler(record_error);
    TIFFSetWarningHandler(ignore_warning);
    std::lock_guard lock(g_mutex);
    g_first_error.clear();
}

std::string first_libtiff_error() {
    std::lock_guard lock(g_mutex);
    return g_first_error;
}

}  // namespace hillshadow::io
