// The real Earth's frames (include/hillshadow/earth.hpp): every backend gives the same mask on
// the curved definition; a tile equals its mosaic's pixels bit for bit (the lattice is anchored
// to the CRS); a flat plateau at sunrise is lit exactly where each pixel's own sun is up; the
// beam of a real-Earth series is the same on both builds of its loop and in batches.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

#include "exactness.hpp"
#include "hillshadow/earth.hpp"
#include "core/earth_frame.hpp"
#include "core/smap.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/tiles.hpp"
#include "hillshadow/vulkan.hpp"
#include "terrains.hpp"
#include "test_geodesy_support.hpp"

namespace hillshadow::test {
namespace {

/// An fbm DEM of 90 m UTM 31N pixels around Mont Ventoux (1200 x 900 pixels: 108 x 81 km, so
/// several lattice blocks of 512 pixels and their edges).
Dem utm_dem(int w = 1200, int h = 900) {
    Dem dem = dem_around(epsg_projected_keys(32631), 667000.0, 4890000.0, 90.0, 90.0, w, h);
    const Terrain t = fbm(w, h, 7, 900.0);
    for (std::size_t i = 0; i < t.h.size(); ++i) dem.heights[i] = 1000.0f + t.h[i];
    dem.heights[std::size_t(h / 3) * w + w / 3] = NAN;  // a void
    return dem;
}

EarthSun fixed_sun(double azimuth, double altitude, const Dem& dem) {
    EarthSun s;
    s.true_azimuth_deg = azimuth;
    s.altitude_deg = altitude;
    s.place = dem_geodesy(dem).center;
    return s;
}

std::vector<std::uint8_t> mask_of(const Dem& dem, const PixelWindow& target, const EarthSun& sun, Backend backend,
                                  const EarthModel& model = {}) {
    double lowest = INFINITY, highest = -INFINITY;
    for (float v : dem.heights)
        if (!std::isnan(v)) lowest = std::min(lowest, double(v)), highest = std::max(highest, double(v));
    LightParams base;
    const std::vector<EarthFrame> frames = earth_frames(dem.georef, target, sun, model, base, lowest, highest);
    ShadowOptions o;
    o.backend = backend;
    std::vector<std::uint8_t> mask;
    earth_shadow_mask(dem.heights, dem.width, dem.height, 0, 0, target, frames, o, mask);
    return mask;
}

TEST(EarthFrames, TheLatticeIsAnchoredToTheCrs) {
    const Dem dem = utm_dem();
    const EarthLattice whole = earth_lattice(dem.georef);
    EXPECT_EQ(whole.block, 512);  // 90 m: 46 km blocks
    const EarthLattice tile = earth_lattice(georef_of_window(dem.georef, {300, 200, 100, 100}));
    EXPECT_EQ(tile.col0, whole.col0 + 300);
    EXPECT_EQ(tile.row0, whole.row0 + 200);
    const std::vector<EarthFrame> frames =
        earth_frames(dem.georef, {0, 0, dem.width, dem.height}, fixed_sun(100, 5, dem), {}, {}, 100, 2000);
    EXPECT_GE(frames.size(), 4u);
    std::size_t pixels = 0;
    for (const EarthFrame& f : frames) pixels += f.block.pixel_count();
    EXPECT_EQ(pixels, std::size_t(dem.width) * dem.height);  // the blocks tile the target
}

TEST(EarthFrames, EveryBackendGivesTheSameCurvedMask) {
    const Dem dem = utm_dem(700, 560);  // still two blocks each way
    const PixelWindow all{0, 0, dem.width, dem.height};
    std::vector<Backend> others{Backend::Brute, Backend::SMapPaper};
    if (vulkan_available()) others.push_back(Backend::Vulkan);
    for (double alt : {1.0, 4.0, 20.0})
        for (double az : {35.0, 100.0, 181.0, 300.0}) {
            const EarthSun sun = fixed_sun(az, alt, dem);
            const std::vector<std::uint8_t> smap = mask_of(dem, all, sun, Backend::SMap);
            for (Backend b : others)
                EXPECT_EQ(count_mismatches(smap, mask_of(dem, all, sun, b), dem.width), 0u)
                    << "azimuth " << az << ", altitude " << alt << ", backend " << int(b);
        }
}

TEST(EarthFrames, LoweringWhereItCopiesGivesTheLoweredRegionsCanonicalCopy) {
    // Odd sizes (partial 16-cell blocks both ways), a window off the grid's origin, nodata.
    Terrain t = fbm(203, 150, 11, 700.0);
    t.at(40, 33) = NAN;
    const PixelWindow region{7, 5, 181, 141};
    const core::DropForm drop{3.1e-5, -4.7e-7, 2.2e-5};
    for (int o = 0; o < 8; ++o) {
        const Octant octant{(o & 1) != 0, (o & 2) != 0, (o & 4) != 0};
        const std::vector<float> lowered = core::lowered_region(t.h, t.width, region, 90, 70, drop);
        std::vector<float> expected(lowered.size());
        const core::CanonicalSize c = core::canonical_size(region.width, region.height, octant);
        for (int y = 0; y < region.height; ++y)
            for (int x = 0; x < region.width; ++x) {
                int u = 0, v = 0;
                core::original_to_canonical(x, y, region.width, region.height, octant, u, v);
                expected[std::size_t(v) * c.W + u] = lowered[std::size_t(y) * region.width + x];
            }
        std::vector<float> got(region.pixel_count(), -1.0f);
        const core::CellRange range = core::lowered_canonical(t.h, t.width, region, 90, 70, drop, octant, got.data());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < got.size(); ++i)
            differing += std::memcmp(&got[i], &expected[i], sizeof(float)) != 0;
        EXPECT_EQ(differing, 0u) << "octant " << o;
        const core::CellRange whole = core::cell_range(lowered.data(), lowered.size());
        EXPECT_EQ(range.lo, whole.lo);
        EXPECT_EQ(range.hi, whole.hi);
        EXPECT_EQ(range.nodata, 1u);
    }
}

TEST(EarthFrames, SpendingTheHeightsGivesTheSameMask) {
    // One frame over the whole grid (lowered in place) and several frames (the copy kept).
    const Dem big = utm_dem(1200, 1100);
    const EarthLattice lattice = earth_lattice(big.georef);
    const auto block_start = [&](std::int64_t first) { return int(((-first) % lattice.block + lattice.block) % lattice.block); };
    const PixelWindow in_one_block{block_start(lattice.col0), block_start(lattice.row0), 200, 150};
    for (const PixelWindow& window : {in_one_block, PixelWindow{0, 0, 700, 560}}) {
        Dem dem = big;
        dem.width = window.width;
        dem.height = window.height;
        dem.heights = crop_grid(big.heights, big.width, window);
        dem.georef = georef_of_window(big.georef, window);
        const int w = dem.width, h = dem.height;
        const PixelWindow all{0, 0, dem.width, dem.height};
        for (const EarthSun& sun : {fixed_sun(100, 3, dem), fixed_sun(300, 20, dem)}) {
            const std::vector<EarthFrame> frames = earth_frames(dem.georef, all, sun, {}, {}, 100, 2000);
            if (w == 200) {
                EXPECT_EQ(frames.size(), 1u);  // the in-place path is the one tried
            }
            ShadowOptions o;
            std::vector<std::uint8_t> kept, spent;
            earth_shadow_mask(dem.heights, dem.width, dem.height, 0, 0, all, frames, o, kept);
            std::vector<float> heights = dem.heights;
            earth_shadow_mask(std::move(heights), dem.width, dem.height, 0, 0, all, frames, o, spent);
            EXPECT_EQ(count_mismatches(kept, spent, dem.width), 0u) << w << " x " << h << ", azimuth " << sun.true_azimuth_deg;
        }
    }
}

TEST(EarthFrames, ATileEqualsItsMosaicBitForBit) {
    const Dem dem = utm_dem();
    const PixelWindow all{0, 0, dem.width, dem.height};
    EarthSun timed;
    timed.unix_seconds = 1766300000.0;  // 2025-12-21T06:53Z: a low morning sun at 44 N 5 E
    for (const EarthSun& sun : {fixed_sun(100, 4, dem), fixed_sun(250, 12, dem), timed}) {
        const std::vector<std::uint8_t> whole = mask_of(dem, all, sun, Backend::SMap);
        // A tile: its own grid (a window of the mosaic with its own origin), and a target inside.
        const PixelWindow tile_grid{250, 100, 800, 700}, target{400, 300, 300, 250};
        Dem tile;
        tile.width = tile_grid.width;
        tile.height = tile_grid.height;
        tile.heights = crop_grid(dem.heights, dem.width, tile_grid);
        tile.georef = georef_of_window(dem.georef, tile_grid);
        const PixelWindow in_tile{target.x0 - tile_grid.x0, target.y0 - tile_grid.y0, target.width, target.height};
        const std::vector<std::uint8_t> part = mask_of(tile, in_tile, sun, Backend::SMap);
        EXPECT_EQ(count_mismatches(part, crop_grid(whole, dem.width, target), target.width), 0u);
    }
}

TEST(EarthFrames, APlateauAtSunriseIsLitWhereEachPixelsOwnSunIsUp) {
    // A flat plateau 150 km wide; the sun rises from the east: at the place (the centre) it is
    // 0.3 deg high, and 0.3 deg spans ~33 km of the Earth's curvature, so the terminator crosses
    // the DEM. A pixel is lit iff its own sun (the one Earth-centred direction seen there) is up.
    Dem dem = dem_around(epsg_projected_keys(32631), 667000.0, 4890000.0, 90.0, 90.0, 1700, 200);
    for (float& v : dem.heights) v = 1000.0f;
    const EarthSun sun = fixed_sun(90.0, 0.3, dem);
    const std::vector<std::uint8_t> mask = mask_of(dem, {0, 0, dem.width, dem.height}, sun, Backend::SMap);
    const double kDeg = std::numbers::pi / 180.0;
    int wrong = 0, lit = 0;
    for (int c = 0; c < dem.width; ++c) {
        const GeoPoint p = pixel_to_geographic(dem, c + 0.5, 100.5);
        // The sun's elevation at p: the ECEF direction dotted with p's up (sphere-accurate).
        const double f0 = sun.place.lat_deg * kDeg, l0 = sun.place.lon_deg * kDeg;
        const double f = p.lat_deg * kDeg, l = p.lon_deg * kDeg, a = sun.altitude_deg * kDeg;
        const double e0[3] = {-std::sin(l0), std::cos(l0), 0}, u0[3] = {std::cos(f0) * std::cos(l0), std::cos(f0) * std::sin(l0), std::sin(f0)};
        const double s[3] = {std::cos(a) * e0[0] + std::sin(a) * u0[0], std::cos(a) * e0[1] + std::sin(a) * u0[1],
                             std::cos(a) * e0[2] + std::sin(a) * u0[2]};
        const double up[3] = {std::cos(f) * std::cos(l), std::cos(f) * std::sin(l), std::sin(f)};
        const double elevation = std::asin(s[0] * up[0] + s[1] * up[1] + s[2] * up[2]) / kDeg;
        const bool is_lit = mask[std::size_t(100) * dem.width + c] == kMaskLit;
        lit += is_lit;
        // One pixel of ground is 90 m / 6371 km = 0.0008 deg of the sun: a tie within that.
        if (std::abs(elevation) > 0.002 && is_lit != (elevation > 0)) ++wrong;
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(lit, 100);
    EXPECT_LT(lit, dem.width - 100);
}

TEST(EarthSeries, TheBeamIsTheSameOnEveryBuildAndInBatches) {
    // Several lattice blocks (their own suns), a void, the DNI varying with height; 11 samples
    // make a batch of 8 and one of 3. Each pixel's sums must be the running sums of the samples
    // one by one, in time order, and the AVX2 and portable beam loops must give the same bits.
    const Dem dem = utm_dem(700, 260);
    const PixelWindow all{0, 0, dem.width, dem.height};
    std::vector<SeriesSample> samples;
    for (int k = 0; k < 11; ++k) {
        SeriesSample s{1e9 + 1800.0 * k, 0.5, 8.0 + 0.5 * k, {}};
        s.frames = earth_frames(dem.georef, all, fixed_sun(80.0 + 18.0 * k, 4.0 + 3.5 * k, dem), {}, {}, 100, 2000);
        samples.push_back(s);
    }
    SeriesProducts p;
    p.beam = p.incidence = true;
    p.dni_at = [](const SeriesSample& s, double alt, double h) { return alt > 0 ? 650.0 + 0.03 * h + s.local_clock_hours : 0.0; };
    const auto run = [&](const std::vector<SeriesSample>& which) {
        return run_series(dem.heights, dem.width, dem.height, all, which, p, {}, {}, {});
    };
    const SeriesResult whole = run(samples);
    std::vector<double> beam(all.pixel_count(), 0.0), normal(all.pixel_count(), 0.0);
    for (const SeriesSample& s : samples) {
        const SeriesResult one = run({s});
        for (std::size_t i = 0; i < beam.size(); ++i) beam[i] += one.beam_sum[i], normal[i] += one.normal_sum[i];
    }
    core::set_pass0_kernel(core::Pass0Kernel::Portable);
    const SeriesResult portable = run(samples);
    core::set_pass0_kernel(core::Pass0Kernel::Best);
    std::size_t differ = 0, lit = 0;
    for (std::size_t i = 0; i < beam.size(); ++i) {
        differ += whole.beam_sum[i] != beam[i] || whole.normal_sum[i] != normal[i];
        differ += portable.beam_sum[i] != whole.beam_sum[i] || portable.normal_sum[i] != whole.normal_sum[i];
        lit += beam[i] > 0;
    }
    EXPECT_EQ(differ, 0u);
    EXPECT_GT(lit, beam.size() / 2);
}

}  // namespace
}  // namespace hillshadow::test
