// Access to the shared real-world DEMs; tests skip cleanly when the folder is absent.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace hillshadow::test {

inline std::filesystem::path shared_dem_dir() { return HILLSHADOW_SHARED_DEM_DIR; }

/// Every DEM (.tif, .exr) in the shared folder, sorted; empty when the folder is absent.
inline std::vector<std::string> shared_dems() {
    std::vector<std::string> out;
    std::error_code ec;
    if (!std::filesystem::is_directory(shared_dem_dir(), ec)) return out;
    for (const auto& e : std::filesystem::directory_iterator(shared_dem_dir()))
        if (e.path().extension() == ".tif" || e.path().extension() == ".exr") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

/// A GoogleTest parameter name for a file name: every character but letters and digits as '_'.
inline std::string test_name_of(std::string file) {
    for (char& c : file)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return file;
}

}  // namespace hillshadow::test
