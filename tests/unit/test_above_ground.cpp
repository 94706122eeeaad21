// ShadowOptions::above_ground: every backend (and target windows) equals the reference ray cast
// of each pixel centre at its height + offset; 0 is today's mask; an offset never adds shadow;
// a narrow valley's floor is lit from 50 m above it but not on the ground.
#include <gtest/gtest.h>

#include <cmath>

#include "core/canonical.hpp"
#include "core/ray.hpp"
#include "cpu/cpu_backend.hpp"
#include "exactness.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

/// The definition, pixel by pixel: the brute-force ray of (u, v, h + offset), no early exit.
std::vector<std::uint8_t> reference(const Terrain& t, const CanonicalLight& light, double offset) {
    const core::CanonicalGrid g = cpu::make_canonical_grid(t.h, t.width, t.height, light.octant);
    std::vector<std::uint8_t> canonical(std::size_t(g.W) * std::size_t(g.N));
    for (int v = 0; v < g.N; ++v)
        for (int u = 0; u < g.W; ++u) {
            const float h = g.row(v)[u];
            const core::QueryPoint P{double(u), double(v), double(h) + offset};
            canonical[std::size_t(v) * g.W + u] =
                std::isnan(h) ? kMaskNodata
                              : (core::brute_is_shadowed(g, {light.Lu, light.s}, P, false) ? kMaskShadow : kMaskLit);
        }
    return core::from_canonical(canonical, t.width, t.height, light.octant);
}

std::vector<std::uint8_t> mask_of(const Terrain& t, const CanonicalLight& light, Backend b, double offset,
                                  const PixelWindow* window = nullptr) {
    ShadowOptions o;
    o.backend = b;
    o.above_ground = offset;
    std::vector<std::uint8_t> m;
    ShadowEngine e(t.h, t.width, t.height, o);
    if (window) e.compute(light, *window, m);
    else e.compute(light, m);
    return m;
}

TEST(AboveGround, EveryBackendEqualsTheDefinition) {
    const Terrain terrains[] = {with_voids(fbm(120, 90, 5, 80.0), 3), knife_ridges(64), steps(70)};
    for (const Terrain& t : terrains)
        for (double offset : {0.0, 0.75, 3.0, 25.0})
            for (double alt : {4.0, 15.0})
                for (double az : {0.0, 37.0, 135.37, 200.0, 290.0}) {
                    const CanonicalLight light = canonical_light({az, alt, 1.0, 1.0, 1.0, 1.0});
                    const auto ref = reference(t, light, offset);
                    for (Backend b : {Backend::SMap, Backend::SMapPaper, Backend::Brute}) {
                        std::string where;
                        EXPECT_EQ(count_mismatches(mask_of(t, light, b, offset), ref, t.width, &where), 0u)
                            << t.name << " offset " << offset << " az " << az << " alt " << alt << where;
                    }
                }
}

TEST(AboveGround, TargetWindowsAreCropsOfTheWholeMask) {
    const Terrain t = fbm(100, 80, 9, 60.0);
    const PixelWindow w{17, 23, 40, 31};
    for (double az : {45.0, 160.0, 300.0}) {
        const CanonicalLight light = canonical_light({az, 6.0, 1.0, 1.0, 1.0, 1.0});
        const auto whole = mask_of(t, light, Backend::SMap, 4.0);
        const auto part = mask_of(t, light, Backend::SMap, 4.0, &w);
        for (int r = 0; r < w.height; ++r)
            for (int c = 0; c < w.width; ++c)
                ASSERT_EQ(part[std::size_t(r) * w.width + c], whole[std::size_t(w.y0 + r) * t.width + w.x0 + c]);
    }
}

TEST(AboveGround, ZeroIsTheGroundMaskAndAnOffsetNeverAddsShadow) {
    const Terrain t = with_voids(fbm(110, 100, 12, 120.0), 4);
    for (double az : {10.0, 100.0, 250.0}) {
        const CanonicalLight light = canonical_light({az, 5.0, 1.0, 1.0, 1.0, 1.0});
        const auto ground = shadow_mask(t.h, t.width, t.height, light, ShadowOptions{});
        EXPECT_EQ(mask_of(t, light, Backend::SMap, 0.0), ground);
        std::size_t fewer = 0;
        for (double offset : {0.5, 5.0, 50.0}) {
            const auto up = mask_of(t, light, Backend::SMap, offset);
            for (std::size_t i = 0; i < up.size(); ++i) {
                if (ground[i] != kMaskShadow) {
                    EXPECT_EQ(up[i], ground[i]) << i;
                }
                fewer += up[i] != ground[i];
            }
        }
        EXPECT_GT(fewer, 0u);
    }
}

TEST(AboveGround, NarrowValleyLitFromFiftyMetres) {
    // A 5-pixel-wide valley between 40 m walls, 10 m pixels, the sun 30 degrees high across it:
    // the floor is in the walls' shadow, a point 50 m up sees over the wall.
    Terrain t = blank("valley", 60, 40, 40.0f);
    for (int y = 0; y < t.height; ++y)
        for (int x = 28; x < 33; ++x) t.at(x, y) = 0.0f;
    const CanonicalLight light = canonical_light({90.0, 30.0, 10.0, 10.0, 1.0, 1.0});  // from the east
    const std::size_t floor_pixel = std::size_t(20) * t.width + 30;
    EXPECT_EQ(mask_of(t, light, Backend::SMap, 0.0)[floor_pixel], kMaskShadow);
    EXPECT_EQ(mask_of(t, light, Backend::SMap, 50.0)[floor_pixel], kMaskLit);
    EXPECT_EQ(mask_of(t, light, Backend::Brute, 50.0)[floor_pixel], kMaskLit);
}

TEST(AboveGround, RejectsNegativeOrInfiniteOffsets) {
    const Terrain t = blank("flat", 8, 8);
    for (double bad : {-1.0, double(INFINITY), double(NAN)}) {
        ShadowOptions o;
        o.above_ground = bad;
        EXPECT_THROW(ShadowEngine(t.h, t.width, t.height, o), Error);
    }
}

}  // namespace
}  // namespace hillshadow::test
