// The shared real-world DEMs: every GeoTIFF with a CRS is located, its centre agrees with
// `gdaltransform -t_srs EPSG:4326` and its ground pixel size with GeodSolve between the
// gdaltransform positions of neighbouring pixel centres.
#include <cctype>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "unit/shared_data.hpp"
#include "unit/test_geodesy_support.hpp"

namespace hillshadow {
namespace {

using test::fmt;

constexpr const char* kNoCrs = "volcano_maungawhau_10m_nocrs.tif";

std::vector<std::string> shared_tifs() {
    std::vector<std::string> out;
    for (const auto& name : test::shared_dems())
        if (name.size() > 4 && name.substr(name.size() - 4) == ".tif") out.push_back(name);
    return out;
}

std::string path_of(const std::string& name) { return (test::shared_dem_dir() / name).string(); }

/// gdaltransform's {lon, lat} of pixel coordinates (col, row) of the file, for each point.
std::vector<double> gdal_lonlat(const std::string& path, const std::vector<std::pair<double, double>>& pixels) {
    std::string lines;
    for (const auto& [c, r] : pixels) lines += fmt(c) + " " + fmt(r) + "\\n";
    const auto v = test::pipe_numbers(lines, "gdaltransform -t_srs EPSG:4326 '" + path + "'");
    std::vector<double> out;  // drop the height column
    for (std::size_t i = 0; i + 1 < v.size(); i += 3) out.insert(out.end(), {v[i], v[i + 1]});
    return out;
}

double geodsolve_distance(double lat1, double lon1, double lat2, double lon2) {
    const auto s = test::geodsolve_inverse(lat1, lon1, lat2, lon2);
    return s.size() == 3 ? s[2] : NAN;
}

class SharedDem : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        if (GetParam().empty()) GTEST_SKIP() << "shared DEM folder absent: " << test::shared_dem_dir();
    }
};

TEST_P(SharedDem, LocatedAndMatchesGdaltransform) {
    const Dem dem = read_dem(path_of(GetParam()));
    if (GetParam() == kNoCrs) {
        EXPECT_THROW(dem_geodesy(dem), Error);
        return;
    }
    const DemGeodesy g = dem_geodesy(dem);
    EXPECT_FALSE(g.crs_description.empty());
    HILLSHADOW_NEED_TOOLS(test::have_program("gdaltransform") && test::have_program("GeodSolve"),
        "gdaltransform or GeodSolve");
    const double c = std::floor(dem.width / 2.0) + 0.5, r = std::floor(dem.height / 2.0) + 0.5;
    const auto ll = gdal_lonlat(path_of(GetParam()), {{c, r}, {c + 1, r}, {c, r + 1}});
    ASSERT_EQ(ll.size(), 6u) << GetParam();
    static test::MaxError position("shared DEM centres vs gdaltransform (deg)");
    static test::MaxError size("shared DEM ground pixel size vs GeodSolve on gdaltransform positions (m)");
    position.add(g.center.lat_deg - ll[1]);
    position.add(test::lon_diff(g.center.lon_deg, ll[0]));
    EXPECT_NEAR(g.center.lat_deg, ll[1], 1e-6) << GetParam();
    EXPECT_NEAR(test::lon_diff(g.center.lon_deg, ll[0]), 0.0, 1e-6) << GetParam();
    const double sx = geodsolve_distance(ll[1], ll[0], ll[3], ll[2]);
    const double sy = geodsolve_distance(ll[1], ll[0], ll[5], ll[4]);
    size.add(g.pixel.x - sx);
    size.add(g.pixel.y - sy);
    EXPECT_NEAR(g.pixel.x, sx, 1e-4) << GetParam();
    EXPECT_NEAR(g.pixel.y, sy, 1e-4) << GetParam();
    EXPECT_EQ(ground_pixel_size(dem).x, g.pixel.x);
}

std::vector<std::string> tifs_or_placeholder() {
    auto names = shared_tifs();
    if (names.empty()) names.push_back("");
    return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
    if (info.param.empty()) return "absent";
    std::string name = info.param.substr(0, info.param.size() - 4);
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Geodesy, SharedDem, ::testing::ValuesIn(tifs_or_placeholder()), test_name);

bool have_shared(const std::string& name) {
    std::error_code ec;
    return std::filesystem::is_regular_file(test::shared_dem_dir() / name, ec);
}

TEST(GeodesySharedDems, OlindaIsAUserDefinedUtm25SNearOlinda) {
    if (!have_shared("olinda_dem_utm25s.tif")) GTEST_SKIP() << "olinda_dem_utm25s.tif absent";
    const DemGeodesy g = dem_geodesy(read_dem(path_of("olinda_dem_utm25s.tif")));
    EXPECT_NEAR(g.center.lat_deg, -8.0, 0.1);
    EXPECT_NEAR(g.center.lon_deg, -34.85, 0.1);
    EXPECT_NE(g.crs_description.find("user-defined UTM zone 25S on GRS 1980"), std::string::npos) << g.crs_description;
    // 1.86 degrees west of the central meridian -33: gamma = dlon sin(lat) is small and positive.
    EXPECT_NEAR(g.convergence_deg, -1.871 * std::sin(-8.0 * 3.14159265358979 / 180), 0.01);
    // 206 km from the central meridian UTM's scale is k = 0.9996 (1 + x^2 / 2R^2) ~ 1.00012, so
    // ground pixels are shorter than the grid's 89.994 m.
    EXPECT_NEAR(g.pixel.x, 89.99406734945116 / 1.000124, 1e-3);
    EXPECT_NEAR(g.pixel.y, 89.99406734945116 / 1.000124, 1e-3);
}

TEST(GeodesySharedDems, VolcanoHasNoCrsButAPixelSize) {
    if (!have_shared(kNoCrs)) GTEST_SKIP() << kNoCrs << " absent";
    const Dem dem = read_dem(path_of(kNoCrs));
    try {
        dem_geodesy(dem);
        ADD_FAILURE() << "dem_geodesy accepted a DEM without CRS";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "the DEM has no CRS (geotransform only): cannot locate CRS 'none' on the "
                               "ellipsoid: give --lat/--lon (and --convergence)");
    }
    EXPECT_THROW(pixel_to_geographic(dem, 0.5, 0.5), Error);
    const GroundPixelSize px = ground_pixel_size(dem);
    EXPECT_EQ(px.x, 10.0);
    EXPECT_EQ(px.y, 10.0);
    EXPECT_EQ(px.source, "geotransform (no CRS)");
}

TEST(GeodesySharedDems, ExrFilesCarryNoGeoreferencing) {
    // hillshadow reads no georeferencing from OpenEXR (its dem:* attributes are informational).
    for (const auto& name : test::shared_dems()) {
        if (name.size() < 4 || name.substr(name.size() - 4) != ".exr") continue;
        const Dem dem = read_dem(path_of(name));
        EXPECT_THROW(dem_geodesy(dem), Error) << name;
    }
}

}  // namespace
}  // namespace hillshadow
