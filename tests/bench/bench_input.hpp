// What the benchmark programs share: a DEM (a file, or "fbm:SIZE" for a synthetic fBm with
// 10 m pixels) with its ground pixel sizes, comma-separated lists, and wall-clock timing.
#pragma once

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "hillshadow/geodesy.hpp"
#include "hillshadow/raster.hpp"
#include "terrains.hpp"

namespace hillshadow::bench {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

inline std::vector<double> parse_list(const char* text) {
    std::vector<double> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stod(item));
    return out;
}

struct Input {
    std::string name;
    int width = 0, height = 0;
    std::vector<float> h;
    double px = 1, py = 1;  ///< ground pixel sizes
};

inline Input load(const std::string& spec) {
    if (spec.rfind("fbm:", 0) == 0) {
        const int n = std::stoi(spec.substr(4));
        test::Terrain t = test::fbm(n, n, 42, 300.0);
        return {spec, n, n, std::move(t.h), 10.0, 10.0};
    }
    Dem dem = read_dem(spec);
    Input in{spec.substr(spec.find_last_of('/') + 1), dem.width, dem.height, std::move(dem.heights)};
    if (dem.georef.geotransform) {
        const GroundPixelSize g = ground_pixel_size(dem);
        in.px = g.x;
        in.py = g.y;
    }
    return in;
}

}  // namespace hillshadow::bench
