// The Vulkan SMap element by element: the device's links equal the CPU's LinkKind::Improved
// links (core::SMap::next) one for one, also when beams outgrow the first sweep's stack and are
// swept again; the off switch; the masks of the internal engine.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "exactness.hpp"
#include "terrains.hpp"
#include "test_vulkan_device.hpp"
#include "vulkan/engine.hpp"

namespace hillshadow::test {
namespace {

class VulkanLinks : public ::testing::Test {
protected:
    void SetUp() override { HILLSHADOW_NEED_VULKAN(); }

    /// Computes one light on the device and compares links and mask with the CPU's.
    static void expect_same_links(vulkan::Engine& engine, const Terrain& t, const LightParams& lp) {
        const CanonicalLight light = canonical_light(lp);
        std::vector<std::uint8_t> mask;
        engine.compute(t.h, t.width, t.height, light, mask);
        const core::CanonicalGrid g = cpu::make_canonical_grid(t.h, t.width, t.height, light.octant);
        const core::RayLight ray{light.Lu, light.s};
        const core::SMap smap = cpu::build_smap(g, ray, core::LinkKind::Improved, cpu::Pass1::Sweep, 0);
        const std::string label = t.name + " az=" + std::to_string(lp.azimuth_deg) + " alt=" + std::to_string(lp.altitude_deg);
        ASSERT_EQ(engine.geometry().stride, smap.geo.stride) << label;
        ASSERT_EQ(engine.geometry().delta, smap.geo.delta) << label;
        // The device stores line indices, the CPU distances back from the element's line.
        const std::vector<std::int32_t> links = engine.download_links();
        ASSERT_EQ(links.size(), smap.next.size()) << label;
        const auto cpu_line = [&](std::size_t i) { return core::linked_line(int(i / smap.geo.stride), smap.next[i]); };
        std::size_t differ = 0, first = links.size();
        for (std::size_t i = 0; i < links.size(); ++i)
            if (links[i] != cpu_line(i)) {
                if (!differ) first = i;
                ++differ;
            }
        EXPECT_EQ(differ, 0u) << label << ": first at element " << first << " (v=" << first / smap.geo.stride
                              << ", column " << first % smap.geo.stride << "): "
                              << (differ ? links[first] : 0) << " vs " << (differ ? cpu_line(first) : 0);
        const auto cpu_mask = core::from_canonical(cpu::query_grid_smap(smap, g, 0), t.width, t.height, light.octant);
        std::string where;
        EXPECT_EQ(count_mismatches(mask, cpu_mask, t.width, &where), 0u) << label << where;
    }
};

TEST_F(VulkanLinks, EqualTheCpuLinks) {
    vulkan::Engine engine(-1, 0);
    const Terrain terrains[] = {with_voids(fbm(150, 130, 17), 4), knife_ridges(90), with_voids(steps(80), 3)};
    for (const Terrain& t : terrains)
        for (double az : {10.0, 45.0, 100.37, 180.0, 225.0, 301.0})
            for (double alt : {2.0, 15.0}) expect_same_links(engine, t, {az, alt, 1.0, 1.0, 1.0, 1.0});
}

TEST_F(VulkanLinks, BeamsThatOutgrowTheStackAreSweptAgainExactly) {
    vulkan::Engine engine(-1, 0);
    engine.set_stack_capacity(1);  // every beam with two stacked Black lines overflows
    const Terrain t = with_voids(fbm(120, 100, 23), 6);
    for (double az : {30.0, 135.0, 260.0}) {
        expect_same_links(engine, t, {az, 5.0, 1.0, 1.0, 1.0, 1.0});
        EXPECT_GT(engine.overflowed_beams(), 0u) << "the test must exercise the second sweep";
    }
    engine.set_stack_capacity(vulkan::kDefaultStackCapacity);
    expect_same_links(engine, t, {30.0, 5.0, 1.0, 1.0, 1.0, 1.0});
}

TEST_F(VulkanLinks, DispatchesSplitOverYAreExact) {
    vulkan::Engine engine(-1, 0);
    engine.limit_groups_x(3);  // as a grid beyond maxComputeWorkGroupCount[0] groups
    const Terrain t = with_voids(fbm(130, 110, 29), 8);
    for (double az : {20.0, 160.0, 290.0}) expect_same_links(engine, t, {az, 6.0, 1.0, 1.0, 1.0, 1.0});
}

TEST_F(VulkanLinks, LongSweepsAreExactOrRefused) {
    // A tall, thin grid lit from the south: few beams, 6000 lines each, some 100 000 loop
    // iterations for one invocation that sweeps a whole beam.
    const Terrain t = fbm(40, 6000, 31, 100.0);
    const LightParams lp{180.0, 10.0, 1.0, 1.0, 1.0, 1.0};
    vulkan::Engine engine(-1, 0);
    expect_same_links(engine, t, lp);  // in bands: exact everywhere
    engine.set_sweep_band_lines(1 << 30);
    if (engine.device_name().find("llvmpipe") == std::string::npos) {
        expect_same_links(engine, t, lp);
    } else {  // llvmpipe ends loops after 65 535 iterations: an error, not a wrong mask
        std::vector<std::uint8_t> mask;
        try {
            engine.compute(t.h, t.width, t.height, canonical_light(lp), mask);
            ADD_FAILURE() << "expected the loop limit to be reported";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("ended a shader loop"), std::string::npos) << e.what();
        }
    }
}

TEST_F(VulkanLinks, TimingsAreReported) {
    vulkan::Engine engine(-1, 0);
    const Terrain t = fbm(64, 64, 2);
    std::vector<std::uint8_t> mask;
    engine.compute(t.h, t.width, t.height, canonical_light({}), mask);
    EXPECT_GT(engine.timings().total_ms, 0.0);
    EXPECT_GE(engine.timings().total_ms, engine.timings().build_ms + engine.timings().query_ms);
}

// Not a fixture test: the off switch works without any device.
TEST(VulkanSwitch, EnvironmentTurnsTheBackendOff) {
    ::setenv("HILLSHADOW_NO_VULKAN", "1", 1);
    EXPECT_TRUE(vulkan_devices().empty());
    EXPECT_FALSE(vulkan_available());
    EXPECT_THROW(VulkanShadowEngine engine, Error);
    ::unsetenv("HILLSHADOW_NO_VULKAN");
}

}  // namespace
}  // namespace hillshadow::test
