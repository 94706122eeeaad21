// ShadowOptions::above_ground on the Vulkan device: the same masks as the CPU's SMap, 0
// mismatching pixels, for several offsets (the offset travels as a push constant).
#include <gtest/gtest.h>

#include "exactness.hpp"
#include "hillshadow/vulkan.hpp"
#include "terrains.hpp"
#include "test_vulkan_device.hpp"

namespace hillshadow::test {
namespace {

class VulkanAboveGround : public ::testing::Test {
protected:
    void SetUp() override { HILLSHADOW_NEED_VULKAN(); }
};

TEST_F(VulkanAboveGround, SameMasksAsTheCpu) {
    VulkanShadowEngine engine;
    const Terrain terrains[] = {with_voids(fbm(150, 110, 21, 90.0), 6), knife_ridges(80)};
    for (const Terrain& t : terrains)
        for (double offset : {0.0, 1.5, 30.0})
            for (double az : {20.0, 135.37, 250.0})
                for (double alt : {3.0, 20.0}) {
                    const CanonicalLight light = canonical_light({az, alt, 1.0, 1.0, 1.0, 1.0});
                    ShadowOptions o;
                    o.above_ground = offset;
                    const auto cpu = shadow_mask(t.h, t.width, t.height, light, o);
                    std::vector<std::uint8_t> gpu;
                    engine.compute(t.h, t.width, t.height, light, gpu, offset);
                    std::string where;
                    EXPECT_EQ(count_mismatches(gpu, cpu, t.width, &where), 0u)
                        << t.name << " offset " << offset << " az " << az << " alt " << alt << where;
                    o.backend = Backend::Vulkan;
                    EXPECT_EQ(shadow_mask(t.h, t.width, t.height, light, o), cpu);
                }
}

}  // namespace
}  // namespace hillshadow::test
