// Target windows and translation invariance (include/hillshadow/shadow.hpp, tiles.hpp): a
// window computed with the rest of the grid as context equals the same pixels of the whole
// run; the same terrain placed far away in a larger grid gives bit-identical masks; and a
// context cut to the shadow reach loses nothing. Every backend, 0 mismatching pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "exactness.hpp"
#include "hillshadow/tiles.hpp"
#include "terrains.hpp"
#include "unit/test_vulkan_device.hpp"

namespace hillshadow::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
const Backend kBackends[] = {Backend::SMap, Backend::SMapPaper, Backend::Brute};

const char* name_of(Backend b) {
    return b == Backend::SMap ? "smap" : b == Backend::SMapPaper ? "smap-paper" : b == Backend::Vulkan ? "vulkan" : "brute";
}

std::vector<std::uint8_t> window_mask(const std::vector<float>& h, int width, int height, const PixelWindow& target,
                                      const CanonicalLight& light, Backend backend) {
    ShadowOptions o;
    o.backend = backend;
    std::vector<std::uint8_t> mask;
    ShadowEngine(h, width, height, o).compute(light, target, mask);
    return mask;
}

std::vector<std::uint8_t> whole_mask(const Terrain& t, const CanonicalLight& light, Backend backend) {
    return window_mask(t.h, t.width, t.height, {0, 0, t.width, t.height}, light, backend);
}

/// The canonical lights of the usual test sweep, and lights with exact s = 1, 2, 0.5 and
/// inexact Lu in every octant (the terraces' ties).
std::vector<CanonicalLight> lights_for(const Terrain& t, bool ties, int every = 1) {
    std::vector<CanonicalLight> out;
    if (!ties) {
        const std::vector<double> az_all = test_azimuths();
        for (double alt : {2.0, 5.0, 15.0, 30.0})
            for (std::size_t i = 0; i < az_all.size(); i += 2) {  // 12 azimuths, both axes' octants
                const double az = az_all[i] + (alt == 5.0 ? 7.5 : 0.0);
                LightParams lp;
                lp.azimuth_deg = az;
                lp.altitude_deg = alt;
                out.push_back(canonical_light(lp));
            }
        return out;
    }
    (void)t;
    int n = 0;
    for (int o = 0; o < 8; ++o)
        for (double Lu : {0.1, 0.3, 0.7})
            for (double s : {1.0, 2.0, 0.5}) {
                if (n++ % every != 0) continue;
                CanonicalLight l;
                l.octant = {(o & 1) != 0, (o & 2) != 0, (o & 4) != 0};
                l.Lu = Lu;
                l.s = s;
                out.push_back(l);
            }
    return out;
}

/// t placed at (x0, y0) in a NaN grid of W x H.
std::vector<float> embedded(const Terrain& t, int x0, int y0, int W, int H) {
    std::vector<float> g(std::size_t(W) * H, kNaN);
    paste_grid(t.h, {x0, y0, t.width, t.height}, g, W);
    return g;
}

/// The terrain far from the origin of the canonical u axis, whatever the octant: in the
/// middle of a long strip along x (u = x or W-1-x) or along y (transposed lights).
void expect_translation_invariant(const Terrain& t, bool ties,
                                  const std::vector<Backend>& backends = {std::begin(kBackends), std::end(kBackends)},
                                  int every = 1) {
    constexpr int kFar = 20011;
    const std::vector<float> wide = embedded(t, kFar, 0, 2 * kFar + t.width, t.height);
    const std::vector<float> tall = embedded(t, 0, kFar, t.width, 2 * kFar + t.height);
    for (const CanonicalLight& light : lights_for(t, ties, every))
        for (Backend b : backends) {
            const auto reference = whole_mask(t, light, Backend::Brute);
            const bool transposed = light.octant.transpose;
            const auto far = transposed ? window_mask(tall, t.width, 2 * kFar + t.height, {0, kFar, t.width, t.height}, light, b)
                                        : window_mask(wide, 2 * kFar + t.width, t.height, {kFar, 0, t.width, t.height}, light, b);
            std::string where;
            EXPECT_EQ(count_mismatches(far, reference, t.width, &where), 0u)
                << t.name << " Lu=" << light.Lu << " s=" << light.s << " transpose=" << transposed << " " << name_of(b) << where;
        }
}

TEST(Windows, TranslationInvariantFbm) { expect_translation_invariant(with_voids(fbm(120, 100, 5), 3), false); }
TEST(Windows, TranslationInvariantTies) { expect_translation_invariant(terraces(90, 80, 17), true); }

std::vector<PixelWindow> targets_of(const Terrain& t) {
    return {{0, 0, 40, 30}, {t.width - 50, t.height - 20, 50, 20}, {70, 60, 33, 41}, {0, 80, t.width, 7},
            {101, 0, 1, t.height}, {150, 99, 1, 1}};
}

TEST(Windows, TargetEqualsCropOfWholeRun) {
    const Terrain t = with_voids(fbm(200, 170, 21), 4);
    for (const CanonicalLight& light : lights_for(t, false))
        for (Backend b : kBackends) {
            const auto whole = whole_mask(t, light, b);
            for (const PixelWindow& w : targets_of(t)) {
                std::string where;
                EXPECT_EQ(count_mismatches(window_mask(t.h, t.width, t.height, w, light, b), crop_grid(whole, t.width, w),
                                           w.width, &where),
                          0u)
                    << "window " << w.x0 << "," << w.y0 << " " << name_of(b) << where;
            }
        }
}

/// The context cut to shadow_context_window for the terrain's real maximum: the tightest
/// bound a caller can use.
TEST(Windows, ReachWindowLosesNothing) {
    const Terrain t = with_voids(fbm(200, 170, 33, 60.0), 8);
    const PixelWindow all{0, 0, t.width, t.height};
    const float highest = *std::max_element(t.h.begin(), t.h.end(), [](float a, float b) {
        return std::isnan(a) || (!std::isnan(b) && a < b);
    });
    for (const CanonicalLight& light : lights_for(t, false))
        for (Backend b : {Backend::SMap, Backend::Brute}) {
            const auto whole = whole_mask(t, light, b);
            for (const PixelWindow& w : targets_of(t)) {
                const std::vector<float> target = crop_grid(t.h, t.width, w);
                double lowest = INFINITY;
                for (float h : target)
                    if (h < lowest) lowest = h;
                const int steps = shadow_reach_steps(light, lowest, highest, 1 << 20);
                const PixelWindow ctx = window_intersection(shadow_context_window(w, light, steps), all);
                ASSERT_TRUE(ctx.contains(w));
                const PixelWindow inside{w.x0 - ctx.x0, w.y0 - ctx.y0, w.width, w.height};
                std::string where;
                EXPECT_EQ(count_mismatches(window_mask(crop_grid(t.h, t.width, ctx), ctx.width, ctx.height, inside, light, b),
                                           crop_grid(whole, t.width, w), w.width, &where),
                          0u)
                    << "window " << w.x0 << "," << w.y0 << " steps " << steps << " " << name_of(b) << where;
            }
        }
}

// The Vulkan query evaluates the same translation-invariant samples (query.comp), and a
// target window is cut out of the device's whole-grid mask.
TEST(VulkanWindows, TranslationInvariantTies) {
    HILLSHADOW_NEED_VULKAN();
    expect_translation_invariant(terraces(90, 80, 17), true, {Backend::Vulkan}, /*every=*/5);  // lavapipe is slow
}

TEST(VulkanWindows, TargetEqualsCropOfWholeRun) {
    HILLSHADOW_NEED_VULKAN();
    const Terrain t = with_voids(fbm(200, 170, 21), 4);
    const std::vector<CanonicalLight> lights = lights_for(t, false);
    for (std::size_t k = 0; k < lights.size(); k += 5) {
        const auto whole = whole_mask(t, lights[k], Backend::Brute);
        for (const PixelWindow& w : targets_of(t))
            EXPECT_EQ(count_mismatches(window_mask(t.h, t.width, t.height, w, lights[k], Backend::Vulkan),
                                       crop_grid(whole, t.width, w), w.width),
                      0u)
                << "window " << w.x0 << "," << w.y0 << " light " << k;
    }
}

TEST(ReachSteps, SmallestSafeCount) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
        CanonicalLight light;
        light.s = std::pow(10.0, -3 + 5 * uni(rng));
        const double lowest = -500 + 3000 * uni(rng), highest = lowest + 9000 * uni(rng);
        const int k = shadow_reach_steps(light, lowest, highest, 1 << 30);
        EXPECT_GE(lowest + light.s * double(k), highest);
        if (k > 0) {
            EXPECT_LT(lowest + light.s * double(k - 1), highest);
        }
    }
    CanonicalLight down;
    down.below_horizon = true;
    EXPECT_EQ(shadow_reach_steps(down, 0, 100, 1000), 0);
    CanonicalLight low;
    low.s = 1e-9;
    EXPECT_EQ(shadow_reach_steps(low, 0, 100, 1000), 1000);  // the --max-distance cap
}

}  // namespace
}  // namespace hillshadow::test
