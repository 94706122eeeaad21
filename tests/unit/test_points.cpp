// Shadows at arbitrary points (points.hpp): at pixel centres at height 0 (and at an offset)
// both engines give the series rasters' values; off-grid points equal the reference ray cast;
// points outside the DEM or on nodata are reported as such.
#include <gtest/gtest.h>

#include <cmath>

#include "hillshadow/points.hpp"
#include "hillshadow/series.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

std::vector<SeriesSample> day_samples() {
    std::vector<SeriesSample> samples;
    for (int k = 0; k < 10; ++k) {
        const double az = 70.0 + 24.0 * k, alt = k == 9 ? -1.0 : 2.0 + 5.0 * k;
        SeriesSample s{1e9 + 1800.0 * k, 0.5, 7.0 + 0.5 * k, canonical_light({az, alt, 1.0, 1.0, 1.0, 1.0})};
        s.grid_azimuth_deg = az;
        s.altitude_deg = alt;
        s.dni_wm2 = alt > 0 ? 600.0 + 10 * k : 0.0;
        samples.push_back(s);
    }
    return samples;
}

TEST(Points, PixelCentresEqualTheSeriesRasters) {
    const Terrain t = with_voids(fbm(80, 70, 6, 70.0), 8);
    const auto samples = day_samples();
    for (double offset : {0.0, 4.0}) {
        SeriesProducts products;
        products.beam = true;
        ShadowOptions o;
        o.above_ground = offset;
        const SeriesResult r = run_series(t.h, t.width, t.height, {0, 0, t.width, t.height}, samples, products, o, {}, {});
        std::vector<GroundPoint> points;
        for (int y = 0; y < t.height; y += 3)
            for (int x = 0; x < t.width; x += 2) points.push_back({double(x), double(y), offset});
        for (PointEngine engine : {PointEngine::RayCast, PointEngine::SMap}) {
            const PointSeriesResult p =
                run_point_series(t.h, t.width, t.height, points, samples, products.ground, ShadowOptions{}, engine, false);
            for (std::size_t i = 0; i < points.size(); ++i) {
                const std::size_t pixel = std::size_t(points[i].row) * t.width + std::size_t(points[i].col);
                const auto same = [](double a, float b) { return (std::isnan(a) && std::isnan(b)) || a == double(b); };
                EXPECT_TRUE(same(p.sunhours[i], r.sunhours[pixel])) << i;
                EXPECT_TRUE(same(p.firstlight[i], r.firstlight[pixel])) << i;
                EXPECT_TRUE(same(p.lastlight[i], r.lastlight[pixel])) << i;
                EXPECT_TRUE(same(p.beam[i], r.beam[pixel])) << i << " " << p.beam[i] << " " << r.beam[pixel];
            }
        }
    }
}

TEST(Points, OffGridPointsEngineAgreementAndStatus) {
    const Terrain t = with_voids(fbm(90, 60, 2, 90.0), 3);
    std::vector<GroundPoint> points;
    for (int k = 0; k < 400; ++k) points.push_back({0.37 + (k * 7.31) - 90.0 * std::floor(k * 7.31 / 90.0), k * 0.1437, k % 3 * 1.5});
    points.push_back({-3.0, 5.0, 0.0});   // outside
    points.push_back({95.0, 5.0, 0.0});   // outside
    PointShadowEngine ray(t.h, t.width, t.height, points, {}, PointEngine::RayCast);
    PointShadowEngine smap(t.h, t.width, t.height, points, {}, PointEngine::SMap);
    EXPECT_EQ(ray.status()[400], PointStatus::Outside);
    EXPECT_EQ(ray.status()[401], PointStatus::Outside);
    EXPECT_EQ(ray.status(), smap.status());
    // The status of a point is its nearest pixel's (points.hpp): outside the DEM, a void
    // (nodata: reported, not dropped or guessed), or ok.
    std::size_t on_nodata = 0;
    for (std::size_t i = 0; i < 400; ++i) {
        const long col = std::lround(points[i].col), row = std::lround(points[i].row);
        PointStatus expected = PointStatus::Ok;
        if (col < 0 || row < 0 || col >= t.width || row >= t.height) expected = PointStatus::Outside;
        else if (std::isnan(t.h[std::size_t(row) * t.width + std::size_t(col)])) expected = PointStatus::Nodata;
        EXPECT_EQ(ray.status()[i], expected) << i;
        on_nodata += expected == PointStatus::Nodata;
    }
    EXPECT_GT(on_nodata, 0u);
    std::size_t shadowed = 0;
    for (const SeriesSample& s : day_samples()) {
        std::vector<std::uint8_t> a, b;
        ray.compute(s.light, a);
        smap.compute(s.light, b);
        EXPECT_EQ(a, b);
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (ray.status()[i] != PointStatus::Ok) {
                EXPECT_EQ(a[i], kMaskNodata);
            }
            shadowed += a[i] == kMaskShadow;
        }
    }
    EXPECT_GT(shadowed, 0u);
    EXPECT_EQ(choose_point_engine(10, 2048, 2048, PointEngine::Auto), PointEngine::RayCast);
    EXPECT_EQ(choose_point_engine(1000000, 2048, 2048, PointEngine::Auto), PointEngine::SMap);
}

}  // namespace
}  // namespace hillshadow::test
