// Helpers shared by the geodesy tests: hand-made GeoKey directories, small DEMs around a
// chosen point, and the command-line oracles (GeographicLib's tools, PROJ, GDAL) run via popen.
#pragma once

#include "required_tools.hpp"
#include "test_shell.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hillshadow/raster.hpp"

namespace hillshadow::test {

/// Builds GeoTiffTags' GeoKey directory; entries may be added in any order.
class KeyBuilder {
public:
    KeyBuilder& code(int id, int value);
    KeyBuilder& number(int id, double value);
    KeyBuilder& text(int id, const std::string& value);
    GeoTiffTags tags() const;

private:
    struct Entry {
        std::uint16_t id, location, count, value;
    };
    std::vector<Entry> entries_;
    GeoTiffTags tags_;
};

/// Keys of a projected CRS named by its EPSG code.
GeoTiffTags epsg_projected_keys(int code);
/// Keys of a geographic CRS named by its EPSG code.
GeoTiffTags epsg_geographic_keys(int code);

/// A north-up DEM of w x h pixels of size (px, py) in CRS units, whose centre pixel's centre
/// is at (x, y).
Dem dem_around(const GeoTiffTags& tags, double x, double y, double px, double py, int w = 3, int h = 3);

/// Runs a shell command; its stdout, or nullopt when it fails.
inline std::optional<std::string> run(const std::string& command) { return run_shell(command); }
bool have_program(const std::string& name);
/// The whitespace-separated numbers of `text`, in order (other tokens are skipped).
std::vector<double> numbers_in(const std::string& text);
/// `printf 'lines' | command`, the numbers of its output; empty when it fails.
std::vector<double> pipe_numbers(const std::string& lines, const std::string& command);

/// A number with 12 decimals, for the tools' input.
std::string fmt(double v);
/// `GeodSolve -i -p 9 options` from (lat1, lon1) to (lat2, lon2): {azi1, azi2, s12}, or empty.
std::vector<double> geodsolve_inverse(double lat1, double lon1, double lat2, double lon2,
                                      const std::string& options = "");

/// Difference of two longitudes, reduced to [-180, 180].
double lon_diff(double a, double b);

/// dem_geodesy's error message for dem, or "(no error)".
std::string error_of(const Dem& dem);

/// Running maximum of an error, printed at the end of a test for the record.
class MaxError {
public:
    explicit MaxError(std::string what) : what_(std::move(what)) {}
    ~MaxError();
    void add(double error);
    double value() const { return max_; }

private:
    std::string what_;
    double max_ = 0;
};

}  // namespace hillshadow::test
