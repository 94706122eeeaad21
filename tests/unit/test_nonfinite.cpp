// Non-finite heights are nodata on input: a Float32 GeoTIFF (and an OpenEXR) with +Inf, -Inf
// and NaN cells, written here and read back through read_dem, gives NaN at exactly those cells,
// and every backend (SMap, SMapPaper, Brute, Vulkan when there is a device) then returns the
// same mask, with those cells as nodata. An infinite height taken as a height breaks the exact
// agreement of the backends (the SMap's tolerances and the ray arithmetic become Inf and NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "exactness.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"
#include "hillshadow/vulkan.hpp"
#include "terrains.hpp"
#include "test_vulkan_device.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow::test {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// An fbm terrain with +Inf, -Inf and NaN cells scattered over it, some of them in lines across
// ridges (where rays pass), some on the edges.
Terrain with_nonfinite(Terrain t) {
    for (std::size_t i = 0; i < t.h.size(); ++i) {
        const int x = int(i % std::size_t(t.width)), y = int(i / std::size_t(t.width));
        if (i % 29 == 3) t.h[i] = kInf;
        else if (i % 31 == 7) t.h[i] = -kInf;
        else if (i % 37 == 11) t.h[i] = kNaN;
        else if (y == t.height / 2 && x % 3 == 0) t.h[i] = (x % 2) ? kInf : -kInf;
        else if (x == 0 && y % 5 == 0) t.h[i] = kInf;
    }
    return t;
}

std::size_t nonfinite_count(const std::vector<float>& h) {
    std::size_t n = 0;
    for (float v : h) n += !std::isfinite(v);
    return n;
}

std::string write_dem(const Terrain& t, const std::string& name, std::optional<double> nodata) {
    const std::string path = scratch_dir_for_this_test() + "/" + name;
    OutputRaster raster = OutputRaster::floats(t.width, t.height, t.h);
    raster.nodata = nodata;
    write_raster(path, raster, Georef{}, WriteOptions{});
    return path;
}

// Every backend on dem: the same mask, nodata exactly at the non-finite cells of `written`.
void expect_backends_agree(const Dem& dem, const std::vector<float>& written, const std::string& label) {
    ASSERT_EQ(dem.heights.size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
        ASSERT_EQ(std::isnan(dem.heights[i]), !std::isfinite(written[i])) << label << " cell " << i;
        if (std::isfinite(written[i])) {
            ASSERT_EQ(dem.heights[i], written[i]) << label << " cell " << i;
        }
    }
    std::vector<Backend> backends = {Backend::SMap, Backend::SMapPaper};
    if (vulkan_available()) backends.push_back(Backend::Vulkan);
    else if (vulkan_required()) ADD_FAILURE() << "HILLSHADOW_REQUIRE_VULKAN=1 but no usable Vulkan device";
    for (double alt : {3.0, 20.0})
        for (double az : {0.0, 47.3, 135.0, 210.37, 300.0}) {
            LightParams lp;
            lp.azimuth_deg = az;
            lp.altitude_deg = alt;
            const CanonicalLight light = canonical_light(lp);
            ShadowOptions brute;
            brute.backend = Backend::Brute;
            const auto reference = shadow_mask(dem.heights, dem.width, dem.height, light, brute);
            for (std::size_t i = 0; i < written.size(); ++i)
                ASSERT_EQ(reference[i] == kMaskNodata, !std::isfinite(written[i])) << label << " cell " << i;
            for (Backend b : backends) {
                ShadowOptions o;
                o.backend = b;
                std::string where;
                const std::size_t n =
                    count_mismatches(shadow_mask(dem.heights, dem.width, dem.height, light, o), reference, dem.width, &where);
                EXPECT_EQ(n, 0u) << label << " backend " << int(b) << " az=" << az << " alt=" << alt << where;
            }
        }
}

TEST(NonFiniteHeights, GeoTiffInfinitiesAreNodataForEveryBackend) {
    const Terrain t = with_nonfinite(fbm(96, 80, 5));
    ASSERT_GT(nonfinite_count(t.h), 300u);
    const std::string path = write_dem(t, "inf.tif", kNaN);
    const Dem dem = read_dem(path);
    EXPECT_EQ(dem.sample_type, "float32");
    EXPECT_EQ(dem.nodata_count, nonfinite_count(t.h));
    expect_backends_agree(dem, t.h, "GeoTIFF, NaN nodata");
}

TEST(NonFiniteHeights, InfinitiesAreNodataBesideADeclaredNodataValue) {
    Terrain t = with_nonfinite(fbm(64, 72, 9));
    std::vector<float> expected = t.h;
    for (std::size_t i = 0; i < t.h.size(); i += 41) {
        t.h[i] = -9999.0f;
        expected[i] = kNaN;
    }
    const std::string path = write_dem(t, "inf_nodata.tif", -9999.0);
    const Dem dem = read_dem(path);
    EXPECT_EQ(dem.nodata_count, nonfinite_count(expected));
    expect_backends_agree(dem, expected, "GeoTIFF, -9999 nodata");
}

TEST(NonFiniteHeights, OpenExrInfinitiesAreNodataToo) {
    const Terrain t = with_nonfinite(fbm(50, 40, 13));
    const std::string path = write_dem(t, "inf.exr", std::nullopt);
    const Dem dem = read_dem(path);
    EXPECT_EQ(dem.format, "openexr");
    EXPECT_EQ(dem.nodata_count, nonfinite_count(t.h));
    expect_backends_agree(dem, t.h, "OpenEXR");
}

}  // namespace
}  // namespace hillshadow::test
