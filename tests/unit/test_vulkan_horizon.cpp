// HorizonEngine::Vulkan against the CPU's sweep: the same horizons bit for bit, flat and on the
// real Earth, on the adversarial terrains (planes whose slopes tie included, so that the rays
// the device leaves to the host are exercised), crops of the shared DEMs and a sky view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/horizon.hpp"
#include "cpu/cpu_backend.hpp"
#include "cpu/horizon_angle.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/io.hpp"
#include "shared_data.hpp"
#include "horizon_support.hpp"
#include "terrains.hpp"
#include "test_geodesy_support.hpp"
#include "test_vulkan_device.hpp"
#include "vulkan/horizon_device.hpp"

namespace hillshadow::test {
namespace {

class VulkanHorizon : public ::testing::Test {
protected:
    void SetUp() override { HILLSHADOW_NEED_VULKAN(); }
};

/// One workspace (and so one device) for every call of a test, as a sky view shares it.
HorizonOptions engine(HorizonEngine e, double above = 0.0) {
    HorizonOptions o;
    o.engine = e;
    o.above_ground = above;
    o.workspace = make_horizon_workspace();
    return o;
}

std::vector<float> flat_horizons(const Terrain& t, const LightParams& d, const HorizonOptions& o) {
    std::vector<float> out;
    horizon_angles(t.h, t.width, t.height, d, {0, 0, t.width, t.height}, o, out);
    return out;
}

TEST_F(VulkanHorizon, TheDeviceGivesTheSweepsBitsOnAdversarialTerrain) {
    std::vector<Terrain> terrains = horizon_terrains();
    terrains.push_back(blank("plain", 60, 50, 120.0f));
    for (double above : {0.0, 3.5}) {
        const HorizonOptions gpu = engine(HorizonEngine::Vulkan, above), cpu = engine(HorizonEngine::Sweep, above);
        for (const Terrain& t : terrains)
            for (double az : horizon_directions()) {
                const LightParams d = horizon_direction(az, 30.0, 20.0);
                EXPECT_EQ(bitwise_differences(flat_horizons(t, d, gpu), flat_horizons(t, d, cpu)), 0u)
                    << t.name << " azimuth " << az << " above " << above;
            }
    }
}

/// The device's rays one by one against the CPU's (core::horizon_row): a ray it does not mark
/// as a tie has the CPU's slope as a double, bit for bit, and candidate bounds no tighter than
/// the CPU's candidates; planes, whose slopes tie, must produce marked rays (the host's path).
TEST_F(VulkanHorizon, EachRayIsTheCpusOrMarkedForTheHost) {
    vulkan::HorizonDevice device(-1);
    const Terrain terrains[] = {tilted_plane(70, 0.3, -0.7), fbm(90, 80, 5, 300.0), with_voids(steps(60), 2)};
    std::size_t ties = 0, rays = 0;
    for (const Terrain& t : terrains)
        for (double az : horizon_directions()) {
            LightParams lp = horizon_direction(az, 30.0, 20.0);
            lp.altitude_deg = 45.0;
            const CanonicalLight light = canonical_light(lp);
            const core::CanonicalGrid g = cpu::make_canonical_grid(t.h, t.width, t.height, light.octant, nullptr);
            const core::LineSteps steps = core::line_steps(light.Lu, g.N);
            const core::ShearedPyramid pyramid = core::build_sheared_pyramid(g, steps);
            device.load(g, steps, pyramid);
            for (double above : {0.0, 1.25}) {
                std::vector<vulkan::DeviceRay> on_device;
                device.rays({0, 0, g.W, g.N}, above, on_device);
                std::vector<core::HorizonRay> row;
                std::size_t wrong = 0, loose = 0;
                for (int v = 0; v < g.N; ++v) {
                    core::horizon_row(g, pyramid, steps, v, 0, g.W, above, row);
                    for (int u = 0; u < g.W; ++u) {
                        const core::HorizonRay& cpu = row[std::size_t(u)];
                        const vulkan::DeviceRay& d = on_device[std::size_t(v) * std::size_t(g.W) + std::size_t(u)];
                        if (std::isnan(cpu.slope)) continue;
                        ++rays;
                        if (d.tie()) {
                            ++ties;
                            continue;
                        }
                        const double slope = d.k() > 0 ? d.rise / d.k() : -INFINITY;
                        wrong += std::memcmp(&slope, &cpu.slope, sizeof slope) != 0;
                        for (const core::HorizonCandidate& c : cpu.candidates)
                            loose += !(d.nearest <= c.k && d.tallest >= std::abs(c.h));
                    }
                }
                EXPECT_EQ(wrong, 0u) << t.name << " azimuth " << az << " above " << above;
                EXPECT_EQ(loose, 0u) << t.name << " azimuth " << az << " above " << above;
            }
        }
    EXPECT_GT(ties, 0u) << "no ray of " << rays << " tied: the host's casts went untested";
}

/// Random small terrains, directions (near the axes and diagonals too), pixel shapes and heights
/// above ground: the device's horizons are the CPU sweep's, bit for bit, every time.
TEST_F(VulkanHorizon, RandomTerrainsAndDirectionsGiveTheSweepsBits) {
    std::mt19937 rng(20261225);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const HorizonOptions gpu = engine(HorizonEngine::Vulkan), cpu = engine(HorizonEngine::Sweep);
    for (int trial = 0; trial < 24; ++trial) {
        const int w = 20 + int(unit(rng) * 90), h = 20 + int(unit(rng) * 90);
        Terrain t = fbm(w, h, std::uint32_t(trial + 100), 50.0 + 900.0 * unit(rng));
        if (trial % 3 == 0) t = with_voids(t, std::uint32_t(trial));
        // A quarter of the directions within a hundredth of a degree of an axis or a diagonal.
        const double az =
            trial % 4 == 0 ? 45.0 * std::floor(unit(rng) * 8) + 0.01 * (unit(rng) - 0.5) : 360.0 * unit(rng);
        LightParams d = horizon_direction(az, 5.0 + 50.0 * unit(rng), 5.0 + 50.0 * unit(rng));
        HorizonOptions g = gpu, c = cpu;
        g.above_ground = c.above_ground = trial % 2 ? 0.0 : 20.0 * unit(rng);
        EXPECT_EQ(bitwise_differences(flat_horizons(t, d, g), flat_horizons(t, d, c)), 0u)
            << "trial " << trial << ": " << t.name << " " << w << "x" << h << " azimuth " << az;
    }
}

TEST_F(VulkanHorizon, TheDeviceGivesTheSweepsBitsOnTheRealEarth) {
    // A located fbm (UTM 31N, 90 m) with a nodata pixel, several directions' frames.
    const int w = 260, h = 220;
    Dem dem = dem_around(epsg_projected_keys(32631), 667000.0, 4890000.0, 90.0, 90.0, w, h);
    const Terrain t = fbm(w, h, 21, 900.0);
    for (std::size_t i = 0; i < t.h.size(); ++i) dem.heights[i] = 1000.0f + t.h[i];
    dem.heights[std::size_t(h / 3) * w + w / 3] = NAN;
    const PixelWindow all{0, 0, w, h};
    const HorizonOptions gpu = engine(HorizonEngine::Vulkan, 2.0), cpu = engine(HorizonEngine::Sweep, 2.0);
    for (double az : {35.0, 100.0, 181.0, 300.0}) {
        const std::vector<EarthFrame> frames = earth_horizon_frames(dem.georef, all, az, {}, {});
        std::vector<float> on_device, on_cpu;
        earth_horizon_angles(dem.heights, w, h, 0, 0, all, frames, cpu, on_cpu);
        for (std::size_t band : {std::size_t(1) << 22, std::size_t(997)}) {  // one band; bands of a few rows
            cpu::set_horizon_device_band_points(band);
            earth_horizon_angles(dem.heights, w, h, 0, 0, all, frames, gpu, on_device);
            EXPECT_EQ(bitwise_differences(on_device, on_cpu), 0u) << "azimuth " << az << " band " << band;
        }
    }
    cpu::set_horizon_device_band_points(std::size_t(1) << 22);
}

TEST_F(VulkanHorizon, TheDeviceGivesTheSweepsBitsOnTheSharedDems) {
    if (shared_dems().empty()) GTEST_SKIP() << "shared DEM folder absent: " << shared_dem_dir();
    const HorizonOptions gpu = engine(HorizonEngine::Vulkan), cpu = engine(HorizonEngine::Sweep);
    for (const std::string& name : shared_dems()) {
        const Dem dem = read_dem((shared_dem_dir() / name).string());
        // A 200 x 200 crop from the middle (llvmpipe runs the tests: small grids).
        const Terrain t = centre_crop(name, dem.heights, dem.width, dem.height, 200);
        for (double az : {30.0, 135.0, 260.0}) {
            const LightParams d = horizon_direction(az, 30.0, 30.0);
            EXPECT_EQ(bitwise_differences(flat_horizons(t, d, gpu), flat_horizons(t, d, cpu)), 0u)
                << name << " azimuth " << az;
        }
    }
}

TEST_F(VulkanHorizon, ASkyViewOnTheDeviceIsTheCpusSkyView) {
    const Terrain t = with_voids(fbm(110, 90, 17, 500.0), 3);
    SkyViewRequest r;
    r.directions = 8;
    r.ground = horizon_direction(0.0, 30.0, 20.0);
    const PixelWindow all{0, 0, t.width, t.height};
    const SkyView gpu = sky_view(t.h, t.width, t.height, 0, 0, all, r, engine(HorizonEngine::Vulkan));
    const SkyView cpu = sky_view(t.h, t.width, t.height, 0, 0, all, r, engine(HorizonEngine::Sweep));
    EXPECT_EQ(bitwise_differences(gpu.svf(), cpu.svf()), 0u);
    EXPECT_EQ(bitwise_differences(gpu.openness(), cpu.openness()), 0u);
    EXPECT_EQ(bitwise_differences(gpu.skyfactor(), cpu.skyfactor()), 0u);
}

}  // namespace
}  // namespace hillshadow::test
