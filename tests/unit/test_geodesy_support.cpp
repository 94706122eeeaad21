#include "unit/test_geodesy_support.hpp"

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace hillshadow::test {

KeyBuilder& KeyBuilder::code(int id, int value) {
    entries_.push_back({std::uint16_t(id), 0, 1, std::uint16_t(value)});
    return *this;
}

KeyBuilder& KeyBuilder::number(int id, double value) {
    tags_.double_params.push_back(value);
    entries_.push_back({std::uint16_t(id), 34736, 1, std::uint16_t(tags_.double_params.size() - 1)});
    return *this;
}

KeyBuilder& KeyBuilder::text(int id, const std::string& value) {
    const auto offset = std::uint16_t(tags_.ascii_params.size());
    tags_.ascii_params += value + "|";
    entries_.push_back({std::uint16_t(id), 34737, std::uint16_t(value.size() + 1), offset});
    return *this;
}

GeoTiffTags KeyBuilder::tags() const {
    std::vector<Entry> sorted = entries_;  // GeoTIFF wants increasing key ids
    std::stable_sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) { return a.id < b.id; });
    GeoTiffTags t = tags_;
    t.key_directory = {1, 1, 0, std::uint16_t(sorted.size())};
    for (const Entry& e : sorted) t.key_directory.insert(t.key_directory.end(), {e.id, e.location, e.count, e.value});
    return t;
}

GeoTiffTags epsg_projected_keys(int code) { return KeyBuilder().code(1024, 1).code(3072, code).tags(); }

GeoTiffTags epsg_geographic_keys(int code) { return KeyBuilder().code(1024, 2).code(2048, code).tags(); }

Dem dem_around(const GeoTiffTags& tags, double x, double y, double px, double py, int w, int h) {
    Dem dem;
    dem.width = w;
    dem.height = h;
    dem.heights.assign(std::size_t(w) * std::size_t(h), 0.0f);
    dem.georef.tags = tags;
    const double cx = std::floor(w / 2.0) + 0.5, cy = std::floor(h / 2.0) + 0.5;
    dem.georef.geotransform = std::array<double, 6>{x - cx * px, px, 0.0, y + cy * py, 0.0, -py};
    return dem;
}

bool have_program(const std::string& name) {
    return std::system(("command -v '" + name + "' >/dev/null 2>&1").c_str()) == 0;
}

std::vector<double> numbers_in(const std::string& text) {
    std::vector<double> out;
    std::istringstream in(text);
    for (std::string token; in >> token;) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() && *end == '\0') out.push_back(v);
    }
    return out;
}

std::vector<double> pipe_numbers(const std::string& lines, const std::string& command) {
    const auto out = run("printf '%b' '" + lines + "' | " + command + " 2>/dev/null");
    return out ? numbers_in(*out) : std::vector<double>{};
}

std::string fmt(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.12f", v);
    return text;
}

std::vector<double> geodsolve_inverse(double lat1, double lon1, double lat2, double lon2,
                                      const std::string& options) {
    const std::string line = fmt(lat1) + " " + fmt(lon1) + " " + fmt(lat2) + " " + fmt(lon2) + "\\n";
    auto out = pipe_numbers(line, "GeodSolve -i -p 9 " + options);
    if (out.size() != 3) out.clear();
    return out;
}

double lon_diff(double a, double b) { return std::remainder(a - b, 360.0); }

void MaxError::add(double error) { max_ = std::max(max_, std::abs(error)); }

MaxError::~MaxError() { std::cout << "[ max error ] " << what_ << ": " << max_ << "\n"; }

std::string error_of(const Dem& dem) {
    try {
        dem_geodesy(dem);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace hillshadow::test
