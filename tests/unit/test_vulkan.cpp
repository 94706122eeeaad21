// The Vulkan backend against the CPU's SMap (hillshadow::shadow_mask, Backend::SMap), through
// the public API and the whole pipeline (octant transform included): identical masks, 0
// mismatching pixels, on the synthetic adversarial terrains and on shared real DEMs.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "exactness.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/vulkan.hpp"
#include "shared_data.hpp"
#include "terrains.hpp"
#include "test_vulkan_device.hpp"

namespace hillshadow::test {
namespace {

/// One engine for the whole suite: the device and pipelines are made once per process.
VulkanShadowEngine& shared_engine() {
    static std::unique_ptr<VulkanShadowEngine> engine = std::make_unique<VulkanShadowEngine>();
    return *engine;
}

/// Vulkan vs CPU for one light; 0 mismatches expected.
void expect_same_mask(const Terrain& t, const LightParams& lp) {
    const CanonicalLight light = canonical_light(lp);
    const std::vector<std::uint8_t> cpu = shadow_mask(t.h, t.width, t.height, light, ShadowOptions{});
    std::vector<std::uint8_t> gpu;
    shared_engine().compute(t.h, t.width, t.height, light, gpu);
    std::string where;
    ASSERT_EQ(gpu.size(), cpu.size());
    EXPECT_EQ(count_mismatches(gpu, cpu, t.width, &where), 0u)
        << t.name << " az=" << lp.azimuth_deg << " alt=" << lp.altitude_deg << where;
}

/// 24 azimuths x altitudes {2, 5, 15, 30, 60}.
void sweep_lights(const Terrain& t, double pixel_x = 1.0, double pixel_y = 1.0) {
    for (double alt : test_altitudes())
        for (double az : test_azimuths()) expect_same_mask(t, {az, alt, pixel_x, pixel_y, 1.0, 1.0});
}

class VulkanMasks : public ::testing::Test {
protected:
    void SetUp() override { HILLSHADOW_NEED_VULKAN(); }
};

TEST_F(VulkanMasks, Fbm256) { sweep_lights(fbm(256, 256, 7)); }
TEST_F(VulkanMasks, FbmNonSquarePixelsAndGrid) { sweep_lights(fbm(200, 150, 11, 50.0), 30.0, 21.5); }
TEST_F(VulkanMasks, FbmWithVoids) { sweep_lights(with_voids(fbm(160, 190, 3), 5)); }
TEST_F(VulkanMasks, KnifeRidges) { sweep_lights(knife_ridges(128)); }
TEST_F(VulkanMasks, Spike) { sweep_lights(spike(128)); }
TEST_F(VulkanMasks, StepsWithVoids) { sweep_lights(with_voids(steps(100), 9)); }
TEST_F(VulkanMasks, TiltedPlanes) {
    sweep_lights(tilted_plane(96, 0.5, -0.25));
    sweep_lights(tilted_plane(96, -1.0, 0.0));
}
TEST_F(VulkanMasks, ConstantPlane) { sweep_lights(blank("constant", 64, 80, 123.0f)); }

TEST_F(VulkanMasks, BelowHorizonAndAllNodata) {
    Terrain t = with_voids(fbm(64, 48, 5), 2);
    expect_same_mask(t, {315.0, -3.0, 1.0, 1.0, 1.0, 1.0});
    Terrain voids = blank("all_nodata", 40, 30, std::numeric_limits<float>::quiet_NaN());
    expect_same_mask(voids, {100.0, 20.0, 1.0, 1.0, 1.0, 1.0});
}

TEST_F(VulkanMasks, TinyAndThinGrids) {
    for (auto [w, h] : {std::pair{1, 1}, {1, 7}, {9, 1}, {2, 2}, {3, 50}, {61, 4}}) {
        Terrain t = fbm(w, h, 13, 20.0);
        t.name = "fbm" + std::to_string(w) + "x" + std::to_string(h);
        for (double az : {0.0, 30.0, 135.0, 200.37, 270.0}) expect_same_mask(t, {az, 4.0, 1.0, 1.0, 1.0, 1.0});
    }
}

TEST_F(VulkanMasks, SwitchingDemsKeepsResultsExact) {
    // The DEM stays resident while the same vector comes back; another vector replaces it.
    const Terrain a = fbm(96, 80, 21), b = steps(90);
    for (int round = 0; round < 2; ++round) {
        expect_same_mask(a, {75.0, 10.0, 1.0, 1.0, 1.0, 1.0});
        expect_same_mask(a, {250.0, 3.0, 1.0, 1.0, 1.0, 1.0});
        expect_same_mask(b, {75.0, 10.0, 1.0, 1.0, 1.0, 1.0});
    }
}

TEST_F(VulkanMasks, ContentsChangedInPlaceAreUploadedAgain) {
    // Same vector, same size: only the contents tell the DEMs apart (as when a freed vector's
    // memory is reused for another DEM of the same size).
    Terrain t = knife_ridges(100);
    expect_same_mask(t, {120.0, 8.0, 1.0, 1.0, 1.0, 1.0});
    t.at(50, 50) = 500.0f;
    expect_same_mask(t, {120.0, 8.0, 1.0, 1.0, 1.0, 1.0});
}

TEST_F(VulkanMasks, RejectsMismatchedSize) {
    std::vector<std::uint8_t> mask;
    const std::vector<float> h(10, 1.0f);
    EXPECT_THROW(shared_engine().compute(h, 3, 4, canonical_light({}), mask), Error);
    EXPECT_FALSE(shared_engine().device_name().empty());
}

// --- Shared real DEMs: a few lights each --------------------------------------------------

class VulkanRealDem : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override { HILLSHADOW_NEED_VULKAN(); }
};

TEST_P(VulkanRealDem, SameMaskAsCpu) {
    if (shared_dems().empty()) GTEST_SKIP() << "shared DEM folder absent: " << shared_dem_dir();
    const std::filesystem::path path = shared_dem_dir() / GetParam();
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared DEM absent: " << path;
    const Dem dem = read_dem(path.string());
    GroundPixelSize px;
    if (dem.georef.geotransform) px = ground_pixel_size(dem);
    Terrain t{GetParam(), dem.width, dem.height, dem.heights};
    for (const auto& [az, alt] : {std::pair{315.0, 5.0}, {100.37, 15.0}, {200.0, 2.0}, {45.0, 30.0}})
        expect_same_mask(t, {az, alt, px.x, px.y, 1.0, 1.0});
}

// A few DEMs covering declared nodata, NaN voids, no CRS, geographic pixels and a
// non-square grid; every one of them gets the full light sweep on the CPU side elsewhere.
INSTANTIATE_TEST_SUITE_P(SharedDems, VulkanRealDem,
                         ::testing::Values("luxembourg_elev_30as_nodata.tif", "volcano_maungawhau_10m_nocrs.tif",
                                           "philondenx_dtm_1m_utm30n_nan.tif", "bigtujunga_srtm30_utm11n.tif",
                                           "srtm3_N42E001_pyrenees_voids.tif"),
                         [](const auto& info) { return test_name_of(info.param); });

}  // namespace
}  // namespace hillshadow::test
