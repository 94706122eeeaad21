// Horizons (include/hillshadow/horizon.hpp): the fast sweep equals the brute force bit for bit;
// horizon > altitude is exactly the mask, flat and on the real Earth, for many directions and
// altitudes on adversarial terrain; the analytic cases (a V-valley, a plain, a tilted plane).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "core/smap.hpp"
#include "exactness.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/shadow.hpp"
#include "shared_data.hpp"
#include "horizon_support.hpp"
#include "terrains.hpp"
#include "test_geodesy_support.hpp"

namespace hillshadow::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Float32 numbers all (the flat comparison is exact for those).
const std::vector<double>& altitudes() {
    static const std::vector<double> a = {0.5, 2.0, 5.25, 10.0, 20.5, 45.0};
    return a;
}


std::vector<float> horizons(const Terrain& t, const LightParams& d, HorizonEngine e, double above = 0.0) {
    HorizonOptions o;
    o.engine = e;
    o.above_ground = above;
    std::vector<float> out;
    horizon_angles(t.h, t.width, t.height, d, {0, 0, t.width, t.height}, o, out);
    return out;
}


/// Pixels where "horizon > altitude" is not the mask's shadow.
std::size_t inconsistent(const std::vector<float>& horizon, const std::vector<std::uint8_t>& mask, double altitude) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i] == kMaskNodata) {
            n += !std::isnan(horizon[i]);
            continue;
        }
        n += (double(horizon[i]) > altitude) != (mask[i] == kMaskShadow);
    }
    return n;
}

TEST(Horizon, TheSweepEqualsTheBruteForceBitForBit) {
    for (const Terrain& t : horizon_terrains())
        for (double az : horizon_directions())
            for (double above : {0.0, 3.5}) {
                const LightParams d = horizon_direction(az, 30.0, 20.0);
                EXPECT_EQ(bitwise_differences(horizons(t, d, HorizonEngine::Sweep, above),
                                              horizons(t, d, HorizonEngine::Brute, above)),
                          0u)
                    << t.name << " azimuth " << az << " above " << above;
            }
}

/// The point sweep (square-block pyramid) against the brute force at the same points: pixel
/// centres and points between them, on the ground and above it, bit for bit, with one
/// workspace for all the directions as a sky view of points shares it.
TEST(Horizon, ThePointSweepEqualsTheBruteForceBitForBit) {
    for (const Terrain& t : horizon_terrains()) {
        std::vector<GroundPoint> points;
        for (int k = 0; k < 150; ++k) {
            const double col = std::fmod(k * 7.31, t.width - 1.0), row = std::fmod(k * 3.17 + 0.5, t.height - 1.0);
            points.push_back({k % 3 == 0 ? std::round(col) : col, k % 3 == 0 ? std::round(row) : row, k % 4 == 0 ? 2.5 : 0.0});
        }
        HorizonOptions sweep, brute;
        sweep.workspace = make_horizon_workspace();
        brute.engine = HorizonEngine::Brute;
        for (double az : horizon_directions()) {
            const LightParams d = horizon_direction(az, 30.0, 20.0);
            EXPECT_EQ(bitwise_differences(horizon_at_points(t.h, t.width, t.height, points, d, sweep),
                                          horizon_at_points(t.h, t.width, t.height, points, d, brute)),
                      0u)
                << t.name << " azimuth " << az;
        }
    }
}

TEST(Horizon, ThePortableSweepEqualsTheBruteForceBitForBit) {
    // The near lines run as AVX2 where the CPU has it (as the SMap's pass 0): the portable
    // machine code must give the same bits.
    core::set_pass0_kernel(core::Pass0Kernel::Portable);
    for (const Terrain& t : horizon_terrains())
        for (double az : horizon_directions()) {
            const LightParams d = horizon_direction(az, 30.0, 20.0);
            EXPECT_EQ(bitwise_differences(horizons(t, d, HorizonEngine::Sweep), horizons(t, d, HorizonEngine::Brute)), 0u)
                << t.name << " azimuth " << az;
        }
    core::set_pass0_kernel(core::Pass0Kernel::Best);
}

TEST(Horizon, AboveTheAltitudeExactlyWhereTheMaskSaysShadow) {
    for (const Terrain& t : horizon_terrains())
        for (double az : horizon_directions())
            for (double above : {0.0, 2.0}) {
                const LightParams d = horizon_direction(az, 30.0, 25.0);
                const std::vector<float> h = horizons(t, d, HorizonEngine::Sweep, above);
                for (double alt : altitudes()) {
                    LightParams lp = d;
                    lp.altitude_deg = alt;
                    ShadowOptions so;
                    so.above_ground = above;
                    const std::vector<std::uint8_t> mask = shadow_mask(t.h, t.width, t.height, canonical_light(lp), so);
                    EXPECT_EQ(inconsistent(h, mask, alt), 0u)
                        << t.name << " azimuth " << az << " altitude " << alt << " above " << above;
                }
            }
}

TEST(Horizon, TheThresholdItselfIsExact) {
    // At the horizon's own value the mask is lit, one float32 step below it is shadow: the
    // search lands on the mask's own rounding, not beside it.
    const Terrain t = fbm(120, 100, 11, 400.0);
    const LightParams d = horizon_direction(200.0);
    const std::vector<float> h = horizons(t, d, HorizonEngine::Sweep);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < h.size() && checked < 40; i += 97) {
        if (!(h[i] > 0.0f && h[i] < 89.0f)) continue;
        for (float alt : {h[i], std::nextafter(h[i], 0.0f)}) {
            LightParams lp = d;
            lp.altitude_deg = alt;
            const std::vector<std::uint8_t> mask = shadow_mask(t.h, t.width, t.height, canonical_light(lp), {});
            EXPECT_EQ(mask[i] == kMaskShadow, alt < h[i]) << "pixel " << i << " horizon " << h[i];
        }
        ++checked;
    }
    EXPECT_GT(checked, 20u);
}

TEST(Horizon, AVValleyFloorSeesItsWallsAnalytically) {
    const int n = 201;
    Terrain t = blank("v_valley", n, n);
    const double wall = std::tan(30.0 * kDeg);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) t.at(x, y) = float(wall * std::abs(x - n / 2) * 10.0);  // 10 m pixels
    const std::size_t floor_pixel = std::size_t(n / 2) * n + n / 2;
    for (double phi : {0.0, 10.0, 30.0, 45.0, 80.0, 90.0, 135.0, 200.0, 290.0}) {
        const std::vector<float> h = horizons(t, horizon_direction(phi, 10.0, 10.0), HorizonEngine::Sweep);
        const double expected = std::atan(wall * std::abs(std::sin(phi * kDeg))) / kDeg;
        EXPECT_NEAR(h[floor_pixel], expected, 1e-4) << "phi " << phi;
    }
}

TEST(Horizon, APlainIsLevelAndFullyOpen) {
    const Terrain t = blank("plain", 60, 50, 120.0f);
    for (double az : horizon_directions()) {
        const std::vector<float> h = horizons(t, horizon_direction(az), HorizonEngine::Sweep);
        for (int y = 1; y < t.height - 1; ++y)
            for (int x = 1; x < t.width - 1; ++x) EXPECT_EQ(h[std::size_t(y) * t.width + x], 0.0f);
    }
}

TEST(Horizon, TheEdgeFacingTheDirectionIsOpenSky) {
    const Terrain t = fbm(40, 40, 5);
    const std::vector<float> h = horizons(t, horizon_direction(0.0), HorizonEngine::Sweep);  // north: row 0 has no line beyond
    for (int x = 0; x < t.width; ++x) EXPECT_EQ(h[std::size_t(x)], kHorizonOpenSky);
}

TEST(SkyView, ATiltedPlaneSeesHalfPlusHalfTheCosineOfItsSlope) {
    for (double slope : {0.0, 10.0, 30.0, 55.0})
        for (double aspect : {0.0, 37.0, 180.0, 300.0}) {
            const double S = slope * kDeg, A = aspect * kDeg;
            const double up = std::cos(S);
            SkyView v(1, 16);
            for (int i = 0; i < 16; ++i) {
                const double phi = 22.5 * i * kDeg;
                const double along = std::sin(S) * std::cos(phi - A);
                // The plane's own horizon in that direction: it rises uphill (away from A).
                const double own = -std::atan(std::tan(S) * std::cos(phi - A)) / kDeg;
                v.add({float(own)}, {along}, {up});
            }
            EXPECT_NEAR(v.skyfactor()[0], 0.5 * (1.0 + std::cos(S)), 1e-6) << slope << " " << aspect;
        }
}

TEST(SkyView, AFlatOpenPixelHasSkyViewOneAndAValleyItsWalls) {
    SkyView open(1, 8), valley(1, 8);
    double expected_svf = 0, expected_sf = 0;
    for (int i = 0; i < 8; ++i) {
        open.add({0.0f}, {0.0}, {1.0});
        const double H = std::atan(std::tan(30.0 * kDeg) * std::abs(std::sin(45.0 * i * kDeg)));
        valley.add({float(H / kDeg)}, {0.0}, {1.0});
        expected_svf += std::sin(H) / 8;
        expected_sf += std::sin(H) * std::sin(H) / 8;
    }
    EXPECT_FLOAT_EQ(open.svf()[0], 1.0f);
    EXPECT_FLOAT_EQ(open.skyfactor()[0], 1.0f);
    EXPECT_FLOAT_EQ(open.openness()[0], 90.0f);
    EXPECT_NEAR(valley.svf()[0], 1.0 - expected_svf, 1e-6);
    EXPECT_NEAR(valley.skyfactor()[0], 1.0 - expected_sf, 1e-6);
}

TEST(SkyView, EachSumKeptAloneGivesTheSameBitsAndTheOthersAreRefused) {
    const std::vector<float> horizon = {12.5f, -3.0f, NAN, 40.0f, 0.0f};
    const std::vector<double> along = {0.3, -0.2, 0.1, NAN, 0.0}, up = {0.9, 0.95, 0.99, NAN, 1.0};
    SkyView all(5, 4), svf(5, 4, {true, false, false, false}), openness(5, 4, {false, true, false, false});
    SkyView skyfactor(5, 4, {false, false, true, false}), band(5, 4, {false, false, false, true});
    for (int d = 0; d < 4; ++d) {
        std::vector<float> h = horizon;
        for (float& x : h) x += float(d);
        for (SkyView* v : {&all, &svf, &openness, &skyfactor, &band}) v->add(h, along, up);
    }
    const auto same = [](const std::vector<float>& a, const std::vector<float>& b) {
        return std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
    };
    EXPECT_TRUE(same(all.svf(), svf.svf()));
    EXPECT_TRUE(same(all.openness(), openness.openness()));
    EXPECT_TRUE(same(all.skyfactor(), skyfactor.skyfactor()));
    EXPECT_TRUE(same(all.horizon_band(), band.horizon_band()));
    EXPECT_TRUE(std::isnan(band.horizon_band()[2]));  // nodata without the skyfactor's sums too
    EXPECT_THROW(svf.skyfactor(), Error);
    EXPECT_THROW(skyfactor.svf(), Error);
    EXPECT_THROW(band.openness(), Error);
    EXPECT_THROW(openness.horizon_band(), Error);
}

/// The real Earth: a located fbm DEM (UTM 31N, 90 m), several lattice blocks.
Dem utm_dem(int w, int h) {
    Dem dem = dem_around(epsg_projected_keys(32631), 667000.0, 4890000.0, 90.0, 90.0, w, h);
    const Terrain t = fbm(w, h, 21, 900.0);
    for (std::size_t i = 0; i < t.h.size(); ++i) dem.heights[i] = 1000.0f + t.h[i];
    dem.heights[std::size_t(h / 3) * w + w / 3] = NAN;
    return dem;
}

/// horizon > each pixel's local altitude exactly where the real-Earth mask says shadow, for a
/// DEM read with its georeferencing, under a fixed sun seen from its centre.
void expect_earth_consistency(const Dem& dem, double az, double alt, const std::string& label) {
    const PixelWindow all{0, 0, dem.width, dem.height};
    double lowest = INFINITY, highest = -INFINITY;
    for (float v : dem.heights)
        if (!std::isnan(v)) lowest = std::min(lowest, double(v)), highest = std::max(highest, double(v));
    EarthSun sun;
    sun.true_azimuth_deg = az;
    sun.altitude_deg = alt;
    sun.place = dem_geodesy(dem).center;
    std::vector<EarthFrame> frames = earth_frames(dem.georef, all, sun, {}, {}, lowest, highest);
    std::vector<std::uint8_t> mask;
    earth_shadow_mask(dem.heights, dem.width, dem.height, 0, 0, all, frames, {}, mask);
    const std::vector<double> local = earth_local_altitudes(frames, all);
    for (EarthFrame& f : frames) f.region = all;  // the horizon reads every sample
    std::vector<float> h;
    earth_horizon_angles(dem.heights, dem.width, dem.height, 0, 0, all, frames, {}, h);
    std::size_t wrong = 0, within = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i] == kMaskNodata) {
            wrong += !std::isnan(h[i]);
            continue;
        }
        if (!(local[i] > 0) || (double(h[i]) > local[i]) == (mask[i] == kMaskShadow)) continue;
        (std::abs(double(h[i]) - local[i]) <= kEarthHorizonRounding ? within : wrong) += 1;
    }
    EXPECT_EQ(wrong, 0u) << label << " azimuth " << az << " altitude " << alt;
    EXPECT_LE(within, 2u) << label << " azimuth " << az << " altitude " << alt;
}

TEST(EarthHorizon, AboveEachPixelsLocalAltitudeExactlyWhereTheMaskSaysShadow) {
    const Dem dem = utm_dem(640, 560);
    for (double az : {35.0, 100.0, 181.0, 300.0})
        for (double alt : {1.5, 4.0, 12.0}) expect_earth_consistency(dem, az, alt, "fbm");
}

TEST(EarthHorizon, AWorkspaceSharedByDirectionsChangesNoBit) {
    // sky_view's directions share one workspace (the lowered terrain, the canonical copy's and
    // the pyramid's memory): every direction's horizons are those of a call on its own.
    // Inside one block of the lattice: its lowered terrain is every direction's.
    Dem dem = dem_around(epsg_projected_keys(32631), 675000.0, 4875000.0, 90.0, 90.0, 160, 150);
    const Terrain t = fbm(160, 150, 5, 800.0);
    for (std::size_t i = 0; i < t.h.size(); ++i) dem.heights[i] = 1200.0f + t.h[i];
    const PixelWindow all{0, 0, dem.width, dem.height};
    HorizonOptions shared;
    shared.workspace = make_horizon_workspace();
    for (double az : {10.0, 100.0, 190.0, 280.0, 20.0}) {
        const std::vector<EarthFrame> frames = earth_horizon_frames(dem.georef, all, az, {}, {});
        std::vector<float> alone, with;
        earth_horizon_angles(dem.heights, dem.width, dem.height, 0, 0, all, frames, {}, alone);
        earth_horizon_angles(dem.heights, dem.width, dem.height, 0, 0, all, frames, shared, with);
        EXPECT_EQ(bitwise_differences(alone, with), 0u) << "azimuth " << az;
    }
}

TEST(EarthHorizon, TheSharedDemsAgreeWithTheirMasks) {
    if (shared_dems().empty()) GTEST_SKIP() << "shared DEM folder absent: " << shared_dem_dir();
    for (const char* name : {"ventoux_srtm3_utm31n_90m.tif", "srtm3_N42E001_pyrenees_voids.tif"}) {
        const Dem dem = read_dem((shared_dem_dir() / name).string());
        for (double az : {70.0, 250.0})
            for (double alt : {3.0, 15.0}) expect_earth_consistency(dem, az, alt, name);
    }
}

TEST(Horizon, TheSweepEqualsTheBruteForceOnTheSharedDems) {
    if (shared_dems().empty()) GTEST_SKIP() << "shared DEM folder absent: " << shared_dem_dir();
    for (const std::string& name : shared_dems()) {
        const Dem dem = read_dem((shared_dem_dir() / name).string());
        // A 300 x 300 crop from the middle: the brute force visits every sample of it.
        const Terrain t = centre_crop(name, dem.heights, dem.width, dem.height, 300);
        for (double az : {30.0, 135.0, 260.0}) {
            const LightParams d = horizon_direction(az, 30.0, 30.0);
            EXPECT_EQ(bitwise_differences(horizons(t, d, HorizonEngine::Sweep), horizons(t, d, HorizonEngine::Brute)), 0u)
                << name << " azimuth " << az;
        }
    }
}

TEST(EarthHorizon, APlainIsJustBelowLevelOnTheCurvedEarth) {
    Dem dem = dem_around(epsg_projected_keys(32631), 667000.0, 4890000.0, 90.0, 90.0, 300, 300);
    std::fill(dem.heights.begin(), dem.heights.end(), 500.0f);
    const PixelWindow all{0, 0, dem.width, dem.height};
    const std::vector<EarthFrame> frames = earth_horizon_frames(dem.georef, all, 90.0, {}, {});
    std::vector<float> h;
    earth_horizon_angles(dem.heights, dem.width, dem.height, 0, 0, all, frames, {}, h);
    const float centre = h[std::size_t(150) * 300 + 150];
    // The next line is 90 m away: 90 / (2 R) rad below the horizontal, about 4e-3 degrees.
    EXPECT_LT(centre, 0.0f);
    EXPECT_GT(centre, -0.01f);
}

}  // namespace
}  // namespace hillshadow::test
