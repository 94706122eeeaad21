// Cast-shadow blending of the hillshade kernel: strength 0 and lit masks change nothing, strength
// 1 gives gdaldem's value for an unlit pixel, and partial strengths and single shadowed lights
// follow the textbook formulas of test_hillshade_reference.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "hillshadow/hillshade.hpp"
#include "hillshadow/shadow.hpp"
#include "unit/test_hillshade_reference.hpp"

namespace hillshadow::test {
namespace {

constexpr int kW = 64, kH = 48;

/// Heights in eighths of a metre below 2048 m, so that every Horn sum is exact in float and the
/// reference differs from the kernel by the reciprocal-square-root estimate only. Includes a
/// flat plateau and a NaN hole.
std::vector<float> test_dem() {
    std::vector<float> h(std::size_t(kW) * kH);
    for (int r = 0; r < kH; ++r)
        for (int c = 0; c < kW; ++c) {
            double v = 600 + 150 * std::sin(c * 0.21) * std::cos(r * 0.17) + 2.5 * c - 1.5 * r;
            if (r >= 30 && r < 38 && c >= 8 && c < 20) v = 700;
            h[std::size_t(r) * kW + c] = static_cast<float>(std::round(v * 8) / 8);
        }
    for (int r = 20; r < 23; ++r)
        for (int c = 40; c < 43; ++c) h[std::size_t(r) * kW + c] = NAN;
    return h;
}

HillshadeParams params(ShadingAlgorithm alg, ShadingMode mode) {
    HillshadeParams p;
    p.alg = alg, p.mode = mode;
    p.ewres = 20, p.nsres = -20, p.z_factor = 1.5;
    p.compute_edges = true;
    return p;
}

std::vector<HillshadeParams> every_mode() {
    std::vector<HillshadeParams> out;
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne})
        for (auto mode : {ShadingMode::Plain, ShadingMode::Combined, ShadingMode::Multidirectional, ShadingMode::Igor})
            out.push_back(params(alg, mode));
    return out;
}

/// One mask per light of p, every pixel set to value.
std::vector<std::vector<std::uint8_t>> uniform_masks(const HillshadeParams& p, std::uint8_t value) {
    return std::vector<std::vector<std::uint8_t>>(shading_lights(p).size(),
                                                  std::vector<std::uint8_t>(std::size_t(kW) * kH, value));
}

std::vector<const std::uint8_t*> pointers(const std::vector<std::vector<std::uint8_t>>& masks) {
    std::vector<const std::uint8_t*> out;
    for (const auto& m : masks) out.push_back(m.data());
    return out;
}

bool bitwise_equal(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

/// A pattern of shadowed blocks, different for each light.
std::vector<std::vector<std::uint8_t>> block_masks(const HillshadeParams& p) {
    auto masks = uniform_masks(p, kMaskLit);
    for (std::size_t k = 0; k < masks.size(); ++k)
        for (int r = 0; r < kH; ++r)
            for (int c = 0; c < kW; ++c)
                if (((r / 6) + (c / 8) + int(k)) % 3 == 0) masks[k][std::size_t(r) * kW + c] = kMaskShadow;
    return masks;
}

/// Every interior pixel away from the hole must match the reference within tol.
void expect_reference(const std::vector<float>& heights, const HillshadeParams& p,
                      const std::vector<std::vector<std::uint8_t>>& masks, double strength,
                      const std::vector<float>& got, double tol) {
    int checked = 0;
    for (int r = 1; r < kH - 1; ++r)
        for (int c = 1; c < kW - 1; ++c) {
            const std::size_t i = std::size_t(r) * kW + c;
            if (r >= 19 && r <= 23 && c >= 39 && c <= 43) continue;  // the hole and its ring
            double f[4] = {1, 1, 1, 1};
            for (std::size_t k = 0; k < masks.size(); ++k) f[k] = masks[k][i] == kMaskShadow ? 1 - strength : 1;
            const double want = ref_shading(ref_gradient(heights, kW, r, c, p), p, f);
            ASSERT_NEAR(got[i], want, tol) << "row " << r << " col " << c;
            ++checked;
        }
    EXPECT_GT(checked, 2500);
}

TEST(HillshadeShadows, StrengthZeroAndLitMasksChangeNothing) {
    const auto h = test_dem();
    for (const HillshadeParams& p : every_mode()) {
        const auto plain_b = hillshade_byte(h, kW, kH, p);
        const auto plain_f = hillshade_float(h, kW, kH, p);
        const auto shadowed = uniform_masks(p, kMaskShadow);
        EXPECT_EQ(hillshade_byte(h, kW, kH, p, pointers(shadowed), 0.0), plain_b);
        EXPECT_TRUE(bitwise_equal(hillshade_float(h, kW, kH, p, pointers(shadowed), 0.0), plain_f));
        for (std::uint8_t lit : {kMaskLit, kMaskNodata}) {
            const auto masks = uniform_masks(p, lit);
            EXPECT_EQ(hillshade_byte(h, kW, kH, p, pointers(masks), 1.0), plain_b);
            EXPECT_TRUE(bitwise_equal(hillshade_float(h, kW, kH, p, pointers(masks), 1.0), plain_f));
        }
    }
}

TEST(HillshadeShadows, NodataStaysNodata) {
    const auto h = test_dem();
    for (const HillshadeParams& p : every_mode()) {
        const auto masks = uniform_masks(p, kMaskShadow);
        const auto b = hillshade_byte(h, kW, kH, p, pointers(masks), 1.0);
        const auto f = hillshade_float(h, kW, kH, p, pointers(masks), 1.0);
        for (std::size_t i = 0; i < h.size(); ++i) {
            EXPECT_EQ(std::isnan(h[i]), b[i] == 0) << i;
            EXPECT_EQ(std::isnan(h[i]), std::isnan(f[i])) << i;
        }
    }
}

// Strength 1 gives every valid pixel the value gdaldem gives where cos(incidence) <= 0: 1.
TEST(HillshadeShadows, PlainFullStrengthIsTheUnlitValue) {
    const auto h = test_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne}) {
        const HillshadeParams p = params(alg, ShadingMode::Plain);
        const auto masks = uniform_masks(p, kMaskShadow);
        const auto b = hillshade_byte(h, kW, kH, p, pointers(masks), 1.0);
        const auto f = hillshade_float(h, kW, kH, p, pointers(masks), 1.0);
        for (std::size_t i = 0; i < h.size(); ++i) {
            if (std::isnan(h[i])) continue;
            EXPECT_EQ(b[i], 1) << i;
            EXPECT_EQ(f[i], 0.0f) << i;
        }
    }
}

TEST(HillshadeShadows, PlainPartialStrengthScalesTheIncidence) {
    const auto h = test_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne}) {
        const HillshadeParams p = params(alg, ShadingMode::Plain);
        const auto masks = block_masks(p);
        const auto lit = hillshade_float(h, kW, kH, p);
        const auto got = hillshade_float(h, kW, kH, p, pointers(masks), 0.3);
        for (std::size_t i = 0; i < h.size(); ++i) {
            if (std::isnan(h[i])) continue;
            const float want = masks[0][i] == kMaskShadow ? 0.7f * lit[i] : lit[i];
            EXPECT_NEAR(got[i], want, 2e-6) << i;
        }
        expect_reference(h, p, masks, 0.3, got, 1e-5);
    }
}

TEST(HillshadeShadows, MultidirectionalOneOfFourLightsShadowed) {
    const auto h = test_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne}) {
        const HillshadeParams p = params(alg, ShadingMode::Multidirectional);
        const auto full = hillshade_float(h, kW, kH, p);
        std::vector<float> removed(h.size(), 0.0f);  // sum over lights of what shadowing it removes
        for (int k = 0; k < 4; ++k) {
            auto masks = uniform_masks(p, kMaskLit);
            std::fill(masks[k].begin(), masks[k].end(), kMaskShadow);
            const auto got = hillshade_float(h, kW, kH, p, pointers(masks), 1.0);
            expect_reference(h, p, masks, 1.0, got, 1e-5);
            for (std::size_t i = 0; i < h.size(); ++i) {
                if (std::isnan(h[i])) continue;
                EXPECT_LE(got[i], full[i] + 1e-6f) << "light " << k << " pixel " << i;
                removed[i] += full[i] - got[i];
            }
            // Flat plateau: the four lights weigh equally.
            EXPECT_NEAR(got[34 * kW + 14], 0.75 * std::sin(M_PI / 4), 1e-6) << "light " << k;
        }
        for (std::size_t i = 0; i < h.size(); ++i) {
            if (std::isnan(h[i])) continue;
            EXPECT_NEAR(removed[i], full[i], 1e-5) << i;
        }
        const auto all = uniform_masks(p, kMaskShadow);
        const auto dark = hillshade_byte(h, kW, kH, p, pointers(all), 1.0);
        for (std::size_t i = 0; i < h.size(); ++i) {
            if (std::isnan(h[i])) continue;
            EXPECT_EQ(dark[i], 1) << i;
        }
    }
}

TEST(HillshadeShadows, MultidirectionalMasksPerLight) {
    const auto h = test_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne}) {
        const HillshadeParams p = params(alg, ShadingMode::Multidirectional);
        const auto masks = block_masks(p);
        expect_reference(h, p, masks, 0.6, hillshade_float(h, kW, kH, p, pointers(masks), 0.6), 1e-5);
    }
}

TEST(HillshadeShadows, CombinedDimsDirectLightOnly) {
    const auto h = test_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne}) {
        HillshadeParams p = params(alg, ShadingMode::Combined);
        p.altitude_deg = 25;  // low sun: some slopes face away (cos(incidence) <= 0)
        const auto masks = block_masks(p);
        for (double strength : {0.5, 1.0})
            expect_reference(h, p, masks, strength, hillshade_float(h, kW, kH, p, pointers(masks), strength), 1e-5);
    }
}

TEST(HillshadeShadows, IgorShadowsSlopesNotFlats) {
    const auto h = test_dem();
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne}) {
        const HillshadeParams p = params(alg, ShadingMode::Igor);
        const auto masks = block_masks(p);
        for (double strength : {0.5, 1.0}) {
            const auto got = hillshade_float(h, kW, kH, p, pointers(masks), strength);
            expect_reference(h, p, masks, strength, got, 1e-5);
            EXPECT_EQ(got[34 * kW + 14], 1.0f);  // the plateau stays white
        }
    }
}

}  // namespace
}  // namespace hillshadow::test
