// hillshade_byte against the installed `gdaldem hillshade` on synthetic Float32 DEMs written
// with write_raster: non-integral heights, flats, a cliff, nodata holes touching edges and
// corners (declared as NaN or as -9999), square and rectangular pixels, a geographic DEM
// shaded with -s 111120, a south-up raster, and rasters of one to three pixels a side.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hillshadow/hillshade.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "unit/test_hillshade_oracle.hpp"

namespace hillshadow::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Synthetic {
    std::string name;
    int width, height;
    std::array<double, 6> gt;
    bool geographic = false;
    std::optional<double> nodata;  ///< declared nodata; holes hold this value (NaN when unset)
    bool holes = true;
};

/// Rolling relief with fractional heights, an exactly flat plateau and a cliff.
float terrain(int r, int c) {
    if (r >= 10 && r < 22 && c >= 30 && c < 50) return 812.25f;  // flat: zero gradient
    const double wave = 300 * std::sin(c * 0.07) * std::cos(r * 0.05) + 0.37 * c - 0.21 * r;
    const double cliff = 40 * std::tanh((c - 0.6 * r - 40) / 3.0);
    const double grain = ((r * 7919 + c * 104729) % 1000) / 997.0;  // sub-metre roughness
    return static_cast<float>(800 + wave + cliff + grain);
}

/// Holes: a disc inside, notches on the top and right edges, a corner, isolated cells.
bool is_hole(int r, int c, int w, int h) {
    const int dr = r - h / 2, dc = c - w / 3;
    if (dr * dr + dc * dc < 36) return true;
    if (r == 0 && c >= 5 && c < 9) return true;
    if (c == w - 1 && r >= h / 4 && r < h / 4 + 3) return true;
    if (r == h - 1 && c == 0) return true;
    return (r * 31 + c * 17) % 211 == 0;
}

Georef georef_for(const Synthetic& s) {
    Georef g;
    g.geotransform = s.gt;
    g.geographic = s.geographic;
    g.projected = !s.geographic;
    // GeoKeyDirectory: version 1.1.0, three keys: model type, raster type (area), CRS code.
    g.tags.key_directory = {1, 1, 0, 3, 1024, 0, 1, std::uint16_t(s.geographic ? 2 : 1), 1025, 0, 1, 1,
                            std::uint16_t(s.geographic ? 2048 : 3072), 0, 1,
                            std::uint16_t(s.geographic ? 4326 : 32631)};
    const auto& t = s.gt;
    if (t[5] < 0) {
        g.tags.pixel_scale = {t[1], -t[5], 0};
        g.tags.tiepoints = {0, 0, 0, t[0], t[3], 0};
    } else {  // south-up: only the transformation matrix can say so
        g.tags.transformation = {t[1], 0, 0, t[0], 0, t[5], 0, t[3], 0, 0, 0, 0, 0, 0, 0, 1};
    }
    return g;
}

std::string write_synthetic(const Synthetic& s, const std::string& dir) {
    OutputRaster raster;
    raster.width = s.width, raster.height = s.height;
    raster.type = SampleType::Float32;
    raster.nodata = s.nodata;
    std::vector<float> h(static_cast<std::size_t>(s.width) * s.height);
    const float hole = s.nodata ? static_cast<float>(*s.nodata) : kNaN;
    for (int r = 0; r < s.height; ++r)
        for (int c = 0; c < s.width; ++c)
            h[static_cast<std::size_t>(r) * s.width + c] =
                s.holes && is_hole(r, c, s.width, s.height) ? hole : terrain(r, c);
    raster.bands_f32.push_back(std::move(h));
    const std::string path = dir + "/" + s.name + ".tif";
    write_raster(path, raster, georef_for(s), {});
    return path;
}

enum class Sweep { Full, Default, Edges };

/// Full: the 16 combinations on gdaldem's default light, then half of them (every mode and
/// algorithm, edges alternating) on two other lights; Default: the 16 only; Edges: the modes
/// and algorithms with compute_edges, plus plain without. -s 111120 for geographic DEMs.
std::vector<HillshadeParams> sweep(const Dem& dem, Sweep kind) {
    HillshadeParams base = params_for(dem);
    if (dem.georef.geographic) base.scale = 111120;
    const std::vector<HillshadeParams> all = all_combinations(base);
    std::vector<HillshadeParams> out;
    if (kind == Sweep::Edges) {
        for (std::size_t i : {0u, 3u, 5u, 7u, 9u, 11u, 13u, 15u}) out.push_back(all[i]);
        return out;
    }
    out = all;
    if (kind == Sweep::Default) return out;
    for (auto [az, alt, z, s] : {std::array<double, 4>{30, 20, 2.5, 1}, {200.5, 70, 1, 0.9}}) {
        HillshadeParams light = base;
        light.azimuth_deg = az, light.altitude_deg = alt, light.z_factor = z, light.scale *= s;
        const std::vector<HillshadeParams> combos = all_combinations(light);
        for (std::size_t i = 0; i < combos.size(); i += 2) out.push_back(combos[i + (i / 2) % 2]);
    }
    if (dem.georef.geographic) {  // raw degrees as horizontal units: gradients 1e5 times too steep
        HillshadeParams raw = base;
        raw.scale = 1;
        out.push_back(raw);
    }
    return out;
}

void check_against_gdaldem(const Synthetic& s, Sweep kind = Sweep::Full) {
    HILLSHADOW_NEED_TOOLS(have_gdaldem(), "gdaldem");
    const std::string dir = hillshade_scratch("synthetic_" + s.name);
    const std::string path = write_synthetic(s, dir);
    const Dem dem = read_dem(path);
    ASSERT_EQ(dem.georef.geotransform->at(5), s.gt[5]);
    const std::vector<char> skip = around(undeclared_nan_cells(path, dem, dir), dem.width, dem.height);
    for (const HillshadeParams& p : sweep(dem, kind)) {
        const auto ours = hillshade_byte(dem.heights, dem.width, dem.height, p);
        const auto ref = run_gdaldem(path, p, dir, dem.width, dem.height);
        expect_gdaldem_match(compare(ours, ref, dem.width, skip), s.name + " " + label(p));
    }
}

TEST(HillshadeSynthetic, SquarePixelsNanNodata) {
    check_against_gdaldem({"square_nan", 203, 157, {600000, 30, 0, 5000000, 0, -30}, false, kNaN});
}

TEST(HillshadeSynthetic, RectangularPixelsValueNodata) {
    check_against_gdaldem({"rect_9999", 160, 211, {600000, 25, 0, 5000000, 0, -40}, false, -9999.0});
}

TEST(HillshadeSynthetic, GeographicWithScale) {
    check_against_gdaldem({"geographic", 180, 150, {5.0, 1 / 1200.0, 0, 45.0, 0, -1 / 1200.0}, true, kNaN});
}

TEST(HillshadeSynthetic, SouthUp) {
    check_against_gdaldem({"south_up", 97, 88, {0, 10, 0, 0, 0, 10}, false, std::nullopt, false});
}

// NaN holes in a file without a declared nodata: gdaldem computes through them, the kernel
// treats them as nodata; only the pixels next to a NaN may differ (counted, not compared).
TEST(HillshadeSynthetic, UndeclaredNanHoles) {
    check_against_gdaldem({"undeclared_nan", 120, 90, {0, 5, 0, 450, 0, -5}, false, std::nullopt}, Sweep::Default);
}

TEST(HillshadeSynthetic, TinyRasters) {
    for (auto [w, h] : {std::array<int, 2>{1, 1}, {2, 2}, {3, 1}, {2, 5}, {4, 3}})
        check_against_gdaldem({"tiny_" + std::to_string(w) + "x" + std::to_string(h), w, h,
                               {1000, 2, 0, 2000, 0, -2}, false, std::nullopt, false},
                              Sweep::Edges);
}

}  // namespace
}  // namespace hillshadow::test
