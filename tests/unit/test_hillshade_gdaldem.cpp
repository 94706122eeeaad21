// hillshade_byte against the installed `gdaldem hillshade` on every shared real DEM: both
// gradient algorithms x the four modes x with and without -compute_edges, and a few other
// lights, z factors and scales. Geographic DEMs are shaded with -s 111120 (metres over
// degrees), as gdaldem's documentation advises. Large DEMs get a subset of the combinations.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "hillshadow/hillshade.hpp"
#include "hillshadow/raster.hpp"
#include "shared_data.hpp"
#include "unit/test_hillshade_oracle.hpp"

namespace hillshadow::test {
namespace {

constexpr std::size_t kLargeDem = 4'000'000;  // pixels; above this only a subset runs

/// The combinations for one DEM: all 16 (a subset of 5 on large DEMs) on the DEM's natural
/// scale, plus other lights and scales.
std::vector<HillshadeParams> cases_for(const Dem& dem) {
    HillshadeParams base = params_for(dem);
    if (dem.georef.geographic) base.scale = 111120;
    std::vector<HillshadeParams> all = all_combinations(base);
    std::vector<HillshadeParams> cases;
    if (dem.pixel_count() > kLargeDem) {
        // Horn plain, Horn combined + edges, Horn multidirectional + edges, ZT plain + edges, ZT Igor.
        for (std::size_t i : {0u, 3u, 5u, 9u, 14u}) cases.push_back(all[i]);
    } else {
        cases = all;
    }
    HillshadeParams p = base;  // another light, exaggerated
    p.alg = ShadingAlgorithm::ZevenbergenThorne, p.mode = ShadingMode::Combined;
    p.azimuth_deg = 30, p.altitude_deg = 20, p.z_factor = 2.5, p.compute_edges = true;
    cases.push_back(p);
    p = base;  // another scale: raw degrees on geographic DEMs, feet over metres on projected ones
    p.mode = ShadingMode::Multidirectional, p.altitude_deg = 62.5;
    p.scale = dem.georef.geographic ? 1.0 : 0.3048;
    cases.push_back(p);
    return cases;
}

class SharedDemHillshade : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedDemHillshade, MatchesGdaldem) {
    if (shared_dems().empty()) GTEST_SKIP() << "shared DEM folder absent: " << shared_dem_dir();
    HILLSHADOW_NEED_TOOLS(have_gdaldem(), "gdaldem");
    const std::string name = GetParam();
    if (name.size() < 4 || name.substr(name.size() - 4) != ".tif") GTEST_SKIP() << "not a GeoTIFF: gdaldem cannot read EXR (a skip by design)";
    const std::string path = (shared_dem_dir() / name).string();
    const std::string scratch = hillshade_scratch("shared_" + name);
    const Dem dem = read_dem(path);
    const std::vector<char> skip = around(undeclared_nan_cells(path, dem, scratch), dem.width, dem.height);
    for (const HillshadeParams& p : cases_for(dem)) {
        const auto ours = hillshade_byte(dem.heights, dem.width, dem.height, p);
        const auto ref = run_gdaldem(path, p, scratch, dem.width, dem.height);
        expect_gdaldem_match(compare(ours, ref, dem.width, skip), name + " " + label(p));
    }
}

std::vector<std::string> dems_or_placeholder() {
    std::vector<std::string> d = shared_dems();
    if (d.empty()) d.push_back("(no shared DEM folder)");
    return d;
}

INSTANTIATE_TEST_SUITE_P(SharedDems, SharedDemHillshade, ::testing::ValuesIn(dems_or_placeholder()),
                         [](const auto& info) { return test_name_of(info.param); });

// gdaldem's default GeoTIFF output and the raw ENVI output the suite reads are the same bytes
// (both go through the same Create path and the same Float32 -> Byte conversion).
TEST(HillshadeOracle, EnviOutputEqualsGeoTiffOutput) {
    HILLSHADOW_NEED_TOOLS(have_gdaldem(), "gdaldem");
    const std::string dir = hillshade_scratch("envi_vs_gtiff");
    const std::string dem = dir + "/ramp.tif", tif = dir + "/shade.tif", bin = dir + "/shade.bin";
    // A small DEM with relief in both directions, written by gdal_translate from an ASCII grid.
    std::string grid = "ncols 6\nnrows 5\nxllcorner 0\nyllcorner 0\ncellsize 10\n";
    for (int r = 0; r < 5; ++r) {
        for (int c = 0; c < 6; ++c) grid += std::to_string(r * r * 3 + c * 7 + (r * c) % 4) + " ";
        grid += "\n";
    }
    ASSERT_TRUE(shell("printf '%s' " + shell_quoted(grid) + " > " + shell_quoted(dir + "/g.asc")));
    ASSERT_TRUE(shell("gdal_translate -q -ot Float32 -a_srs EPSG:32631 " + shell_quoted(dir + "/g.asc") + " " +
                      shell_quoted(dem)));
    ASSERT_TRUE(shell("gdaldem hillshade -q -compute_edges " + shell_quoted(dem) + " " + shell_quoted(tif)));
    ASSERT_TRUE(shell("gdal_translate -q -of ENVI " + shell_quoted(tif) + " " + shell_quoted(bin)));
    HillshadeParams p;
    p.ewres = 10, p.nsres = -10, p.compute_edges = true;
    const auto envi = run_gdaldem(dem, p, dir, 6, 5);
    const auto via_tif = shell("cat " + shell_quoted(bin));
    ASSERT_TRUE(via_tif);
    EXPECT_EQ(std::string(envi.begin(), envi.end()), *via_tif);
    const Dem d = read_dem(dem);
    EXPECT_EQ(hillshade_byte(d.heights, d.width, d.height, p), envi);
}

}  // namespace
}  // namespace hillshadow::test
