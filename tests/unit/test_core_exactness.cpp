// SMap (improved and paper links) against the reference ray cast on synthetic adversarial
// terrains, through the whole pipeline (octant transform included): 0 mismatching pixels.
#include <gtest/gtest.h>

#include "terrains.hpp"
#include "exactness.hpp"

namespace hillshadow::test {
namespace {

void sweep_lights(const Terrain& t, double pixel_x = 1.0, double pixel_y = 1.0) {
    for (double alt : test_altitudes())
        for (double az : test_azimuths()) {
            LightParams lp;
            lp.azimuth_deg = az;
            lp.altitude_deg = alt;
            lp.pixel_size_x = pixel_x;
            lp.pixel_size_y = pixel_y;
            expect_backends_match(t.h, t.width, t.height, lp, t.name);
        }
}

TEST(Exactness, Fbm512) { sweep_lights(fbm(512, 512, 7)); }
TEST(Exactness, FbmNonSquarePixels) { sweep_lights(fbm(200, 150, 11, 50.0), 30.0, 21.5); }
TEST(Exactness, FbmWithVoids) { sweep_lights(with_voids(fbm(160, 190, 3), 5)); }
TEST(Exactness, GentleHills) { sweep_lights(gentle_hills(256)); }
TEST(Exactness, KnifeRidges) { sweep_lights(knife_ridges(128)); }
TEST(Exactness, Spike) { sweep_lights(spike(128)); }
TEST(Exactness, ConstantPlane) { sweep_lights(blank("constant", 64, 80, 123.0f)); }
TEST(Exactness, TiltedPlanes) {
    sweep_lights(tilted_plane(96, 0.5, -0.25));
    sweep_lights(tilted_plane(96, -1.0, 0.0));
}
TEST(Exactness, Steps) { sweep_lights(steps(120)); }
TEST(Exactness, StepsWithVoids) { sweep_lights(with_voids(steps(100), 9)); }

}  // namespace
}  // namespace hillshadow::test
