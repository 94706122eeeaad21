// The hillshade API around the kernel: the lights of each mode, the float/Byte mapping,
// parameters the modes ignore, the textbook formulas without shadows, and the error model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "hillshadow/error.hpp"
#include "hillshadow/hillshade.hpp"
#include "unit/test_hillshade_reference.hpp"

namespace hillshadow::test {
namespace {

constexpr int kW = 50, kH = 40;

std::vector<float> ridge_dem() {
    std::vector<float> h(std::size_t(kW) * kH);
    for (int r = 0; r < kH; ++r)
        for (int c = 0; c < kW; ++c) {
            const double v = 400 + 90 * std::sin(0.3 * c + 0.1 * r) + 60 * std::cos(0.25 * r);
            h[std::size_t(r) * kW + c] = static_cast<float>(std::round(8 * v) / 8);  // exact float sums
        }
    h[5 * kW + 7] = NAN;
    return h;
}

HillshadeParams base(ShadingMode mode, ShadingAlgorithm alg = ShadingAlgorithm::Horn) {
    HillshadeParams p;
    p.mode = mode, p.alg = alg;
    p.ewres = 12.5, p.nsres = -12.5;
    return p;
}

TEST(HillshadeApi, ShadingLights) {
    HillshadeParams p = base(ShadingMode::Plain);
    p.azimuth_deg = 123, p.altitude_deg = 33;
    for (auto mode : {ShadingMode::Plain, ShadingMode::Combined, ShadingMode::Igor}) {
        p.mode = mode;
        const auto lights = shading_lights(p);
        ASSERT_EQ(lights.size(), 1u);
        EXPECT_EQ(lights[0].azimuth_deg, 123);
        EXPECT_EQ(lights[0].altitude_deg, 33);
        EXPECT_EQ(lights[0].weight_hint, 1);
    }
    p.mode = ShadingMode::Multidirectional;
    const auto lights = shading_lights(p);
    ASSERT_EQ(lights.size(), 4u);
    const double az[4] = {225, 270, 315, 360};
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(lights[k].azimuth_deg, az[k]);
        EXPECT_EQ(lights[k].altitude_deg, 33);
        EXPECT_EQ(lights[k].weight_hint, 0.25);
    }
}

// byte = gdaldem's rounding of 1 + 254 x (Igor: 255 x), up to the float round trip of x.
TEST(HillshadeApi, FloatMapsToByte) {
    const auto h = ridge_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne})
        for (auto mode : {ShadingMode::Plain, ShadingMode::Combined, ShadingMode::Multidirectional, ShadingMode::Igor}) {
            HillshadeParams p = base(mode, alg);
            p.compute_edges = true;
            const auto b = hillshade_byte(h, kW, kH, p);
            const auto f = hillshade_float(h, kW, kH, p);
            for (std::size_t i = 0; i < h.size(); ++i) {
                if (std::isnan(f[i])) {
                    EXPECT_EQ(b[i], 0) << i;
                    continue;
                }
                EXPECT_GE(f[i], 0.0f);
                EXPECT_LE(f[i], 1.0f);
                const double g = mode == ShadingMode::Igor ? 255.0 * f[i] : 1.0 + 254.0 * f[i];
                EXPECT_NEAR(double(b[i]), g, 0.5 + 1e-4) << i;
            }
        }
}

TEST(HillshadeApi, EdgesAndNodataFollowGdaldem) {
    const auto h = ridge_dem();
    const auto b = hillshade_byte(h, kW, kH, base(ShadingMode::Plain));
    for (int c = 0; c < kW; ++c) EXPECT_EQ(b[c], 0) << "top row";
    for (int r = 0; r < kH; ++r) EXPECT_EQ(b[std::size_t(r) * kW + kW - 1], 0) << "right column";
    for (int r = 4; r <= 6; ++r)
        for (int c = 6; c <= 8; ++c) EXPECT_EQ(b[std::size_t(r) * kW + c], 0) << "window touching the NaN";
    HillshadeParams edges = base(ShadingMode::Plain);
    edges.compute_edges = true;
    const auto e = hillshade_byte(h, kW, kH, edges);
    for (std::size_t i = 0; i < h.size(); ++i) EXPECT_EQ(e[i] == 0, i == 5u * kW + 7) << i;
}

TEST(HillshadeApi, ModesIgnoreWhatGdaldemRefuses) {
    const auto h = ridge_dem();
    HillshadeParams multi = base(ShadingMode::Multidirectional), multi_az = multi;
    multi_az.azimuth_deg = 12;
    EXPECT_EQ(hillshade_byte(h, kW, kH, multi), hillshade_byte(h, kW, kH, multi_az));
    HillshadeParams igor = base(ShadingMode::Igor), igor_alt = igor;
    igor_alt.altitude_deg = 80;
    EXPECT_EQ(hillshade_byte(h, kW, kH, igor), hillshade_byte(h, kW, kH, igor_alt));
}

// Without shadows the optimised kernel equals the textbook formulas (up to the SSE estimate).
TEST(HillshadeApi, MatchesTextbookFormulas) {
    const auto h = ridge_dem();
    const double lit[4] = {1, 1, 1, 1};
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne})
        for (auto mode : {ShadingMode::Plain, ShadingMode::Combined, ShadingMode::Multidirectional, ShadingMode::Igor})
            for (double ewres : {12.5, 30.0}) {  // square pixels take gdaldem's other Horn variant
                HillshadeParams p = base(mode, alg);
                p.ewres = ewres, p.azimuth_deg = 75, p.altitude_deg = 35, p.z_factor = 2, p.scale = 0.8;
                const auto f = hillshade_float(h, kW, kH, p);
                for (int r = 1; r < kH - 1; ++r)
                    for (int c = 1; c < kW - 1; ++c) {
                        if (std::abs(r - 5) <= 1 && std::abs(c - 7) <= 1) continue;
                        const double want = ref_shading(ref_gradient(h, kW, r, c, p), p, lit);
                        ASSERT_NEAR(f[std::size_t(r) * kW + c], want, 1e-5) << r << " " << c;
                    }
            }
}

TEST(HillshadeApi, Errors) {
    const auto h = ridge_dem();
    HillshadeParams p = base(ShadingMode::Plain);
    EXPECT_THROW(hillshade_byte(h, kW + 1, kH, p), Error);
    HillshadeParams bad = p;
    bad.ewres = 0;
    EXPECT_THROW(hillshade_byte(h, kW, kH, bad), UsageError);
    bad = p;
    bad.nsres = NAN;
    EXPECT_THROW(hillshade_float(h, kW, kH, bad), UsageError);
    bad = p;
    bad.scale = 0;
    EXPECT_THROW(hillshade_byte(h, kW, kH, bad), UsageError);
    std::vector<std::uint8_t> mask(h.size(), 0);
    EXPECT_THROW(hillshade_byte(h, kW, kH, p, {mask.data()}, 1.5), UsageError);
    EXPECT_THROW(hillshade_byte(h, kW, kH, p, {mask.data()}, -0.1), UsageError);
    EXPECT_THROW(hillshade_byte(h, kW, kH, p, {mask.data(), mask.data()}, 1.0), Error);
    p.mode = ShadingMode::Multidirectional;
    EXPECT_THROW(hillshade_byte(h, kW, kH, p, {mask.data()}, 1.0), Error);
    EXPECT_THROW(hillshade_byte(h, kW, kH, p, {mask.data(), mask.data(), mask.data(), nullptr}, 1.0), Error);
    EXPECT_NO_THROW(hillshade_byte(h, kW, kH, p, {mask.data(), mask.data(), mask.data(), mask.data()}, 1.0));
    EXPECT_TRUE(hillshade_byte({}, 0, 0, base(ShadingMode::Plain)).empty());
}

}  // namespace
}  // namespace hillshadow::test
