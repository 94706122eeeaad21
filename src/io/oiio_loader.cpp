#include "io/oiio_loader.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <dlfcn.h>

#include "hillshadow/error.hpp"
#include "hillshadow/version.hpp"

// Defined by the build: the install directory of the module, and the build tree with the
// module built in it.
#ifndef HILLSHADOW_OIIO_LIBDIR_NAME
#define HILLSHADOW_OIIO_LIBDIR_NAME "lib"
#endif
#ifndef HILLSHADOW_OIIO_INSTALL_DIR
#define HILLSHADOW_OIIO_INSTALL_DIR "/usr/local/lib/hillshadow"
#endif

namespace hillshadow::io {
namespace {

namespace fs = std::filesystem;

#if defined(HILLSHADOW_BUILD_TREE) && defined(HILLSHADOW_OIIO_BUILD_MODULE)
bool is_inside(const fs::path& file, const fs::path& dir) {
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(dir, ec);
    if (ec || root.empty()) return false;
    const fs::path relative = file.lexically_relative(root);
    return !relative.empty() && *relative.begin() != "..";
}
#endif

std::vector<fs::path> candidate_locations() {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path() / kOiioModuleFile);
#if defined(HILLSHADOW_BUILD_TREE) && defined(HILLSHADOW_OIIO_BUILD_MODULE)
        // Test and benchmark programs live in subdirectories of the build tree. An installed
        // program never uses the build tree's module, which may be stale or gone.
        if (is_inside(exe, HILLSHADOW_BUILD_TREE)) candidates.push_back(HILLSHADOW_OIIO_BUILD_MODULE);
#endif
        // An installation moved as a whole (cmake --install --prefix P): P/bin/../lib/hillshadow.
        candidates.push_back(exe.parent_path().parent_path() / HILLSHADOW_OIIO_LIBDIR_NAME / "hillshadow" / kOiioModuleFile);
    }
    candidates.push_back(fs::path(HILLSHADOW_OIIO_INSTALL_DIR) / kOiioModuleFile);
    return candidates;
}

// The first candidate that exists; the last when none does, so that dlerror() names it.
std::string module_location() {
    if (const char* chosen = std::getenv("HILLSHADOW_OIIO_MODULE"); chosen && *chosen) return chosen;
    const std::vector<fs::path> candidates = candidate_locations();
    std::error_code ec;
    for (const fs::path& candidate : candidates)
        if (fs::exists(candidate, ec)) return candidate.string();
    return candidates.back().string();
}

std::string dl_reason(const std::string& file) {
    const char* reason = dlerror();
    return reason ? std::string(reason) : file + ": unknown error";
}

bool matches_this_build(const OiioModule& module) {
    return module.abi == kOiioModuleAbi && std::strcmp(module.version, kVersion) == 0 &&
           module.dem_size == sizeof(Dem) && module.raster_size == sizeof(OutputRaster) &&
           module.options_size == sizeof(WriteOptions) && module.read_dem && module.write_image;
}

// nullptr, with the reason in `why`, when the module cannot be used.
const OiioModule* load(const std::string& file, std::string& why) {
    // RTLD_LOCAL: nothing in the program resolves to the module. The handle is never closed:
    // OpenImageIO leaves threads and exit handlers behind in the libraries it loaded.
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        why = dl_reason(file);
        return nullptr;
    }
    using Entry = const OiioModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, kOiioModuleEntry));
    if (!entry) {
        why = dl_reason(file);
        return nullptr;
    }
    const OiioModule* module = entry();
    if (!module || !matches_this_build(*module)) {
        why = file + ": built for another version of hillshadow";
        return nullptr;
    }
    return module;
}

}  // namespace

const OiioModule& oiio_module(const std::string& action) {
    // Loading again is cheap: dlopen() returns the handle of a module already loaded.
    const std::string file = module_location();
    std::string why;
    if (const OiioModule* module = load(file, why)) return *module;
    throw Error(action + ": the OpenImageIO module (" + kOiioModuleFile + ") could not be loaded: " + why);
}

}  // namespace hillshadow::io
