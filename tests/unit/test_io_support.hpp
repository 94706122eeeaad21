// Helpers shared by the I/O tests: fixture paths, shell commands, and `gdalinfo -json` as the
// oracle (with a minimal JSON reader, enough for gdalinfo's output).
#pragma once

#include "required_tools.hpp"
#include "test_shell.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hillshadow::test {

/// A parsed JSON value.
struct Json {
    enum class Kind { Null, Bool, Number, String, Array, Object };
    Kind kind = Kind::Null;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;

    /// Member lookup; a null value when absent or not an object.
    const Json& operator[](const std::string& key) const;
    const Json& operator[](std::size_t index) const;
    bool is_null() const { return kind == Kind::Null; }
};

/// @exception std::runtime_error on malformed text.
Json parse_json(const std::string& text);

/// The shared real-world DEM folder, or "" when it is absent.
std::string shared_dem_dir();
/// The *.tif files of the shared folder, sorted.
std::vector<std::string> shared_tifs();
/// A fresh, empty scratch folder for one test, under the build tree.
std::string scratch_dir(const std::string& name);
/// scratch_dir named after the running test ("Suite.Name"), so parallel tests never share one.
std::string scratch_dir_for_this_test();

/// Runs a shell command; returns its stdout, or nullopt when it exits non-zero.
inline std::optional<std::string> run(const std::string& command) { return run_shell(command); }
bool have_program(const std::string& name);
/// `gdalinfo -json path`, parsed. @exception std::runtime_error when gdalinfo fails.
Json gdalinfo(const std::string& path);
/// Runs gdal_translate quietly. @return false when it fails.
bool gdal_translate(const std::string& args, const std::string& from, const std::string& to);

inline std::string quoted(const std::string& path) { return shell_quote(path); }
std::vector<std::string> files_in(const std::string& dir);

}  // namespace hillshadow::test
