// The interface between the library and its OpenImageIO module (hillshadow_oiio.so). The
// library dlopen()s the module the first time a raster needs OpenImageIO (a non-TIFF input, an
// EXR or PNG output), so that runs on GeoTIFFs never load OpenImageIO and the ~250 libraries
// it depends on: loading those alone costs more time than a typical run.
//
// The module is built in the same build as the library, by the same compiler, from the same
// headers. C++ types (std::string, std::vector, Dem, OutputRaster, WriteOptions) therefore
// cross the interface, by reference and by value, and the module's functions report failure by
// throwing hillshadow::Error / UsageError like the rest of the library. Those classes are
// header-only, so the module and the program each hold a copy of their type_info; both sides
// are compiled with default visibility and libstdc++ compares type_info by mangled name, so
// `catch (const hillshadow::Error&)` in the program catches what the module throws. The
// version and the sizes below reject a module left over from another build.
#pragma once

#include <cstddef>
#include <string>

#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow::io {

inline constexpr int kOiioModuleAbi = 1;  ///< bump when OiioModule changes
inline constexpr char kOiioModuleFile[] = "hillshadow_oiio.so";
inline constexpr char kOiioModuleEntry[] = "hillshadow_oiio_module";

struct OiioModule {
    int abi = kOiioModuleAbi;  ///< first, so that any module can be checked
    const char* version = "";  ///< hillshadow::kVersion of the module's build
    std::size_t dem_size = sizeof(Dem);
    std::size_t raster_size = sizeof(OutputRaster);
    std::size_t options_size = sizeof(WriteOptions);

    /// read_dem for a raster that is not a TIFF (Dem::format is OpenImageIO's format name).
    Dem (*read_dem)(const std::string& path, const std::string& band) = nullptr;

    /// Writes an EXR or PNG raster to file_path (a temporary; messages name target). The raster
    /// has passed write_raster's checks. @exception Error
    void (*write_image)(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                        OutputFormat format, const WriteOptions& options) = nullptr;
};

}  // namespace hillshadow::io

/// The module's only exported entry point (looked up by the name kOiioModuleEntry); the table
/// it returns lives as long as the process.
extern "C" const hillshadow::io::OiioModule* hillshadow_oiio_module();
