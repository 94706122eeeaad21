// The octant transform (flip/transpose into the canonical frame) against an independent brute
// force written in the original frame, with its own trigonometry. Rounding may differ between
// the two frames, so a pixel whose ray grazes the terrain within 1e-6 may legitimately
// differ; every other pixel must agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "exactness.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

struct OriginalFrameResult {
    bool shadow;
    double margin;  ///< max over samples of h' - w' (how decisively)
};

/// Walks from pixel (x, y) toward the sun in original pixel coordinates: one pixel per step
/// along the major axis, interpolating along the minor axis.
OriginalFrameResult original_frame_ray(const Terrain& t, int x, int y, double az_deg, double alt_deg,
                                       double px, double py) {
    const double az = az_deg * std::numbers::pi / 180, alt = alt_deg * std::numbers::pi / 180;
    const double dx = std::sin(az) / px, dy = -std::cos(az) / py;
    const double m = std::max(std::abs(dx), std::abs(dy));
    const double sx = dx / m, sy = dy / m;  // per step; one of them is +-1
    const double rise = std::tan(alt) * std::hypot(sx * px, sy * py);
    const bool x_major = std::abs(sx) > std::abs(sy) - 1e-15 && std::abs(sx) >= std::abs(sy);
    const double w0 = t.h[std::size_t(y) * t.width + x];
    OriginalFrameResult r{false, -INFINITY};
    for (int k = 1;; ++k) {
        const double X = x + k * sx, Y = y + k * sy;
        const double minor = x_major ? Y : X;
        const int limit = x_major ? t.height : t.width;
        const double major = x_major ? X : Y;
        if (major < 0 || major > (x_major ? t.width : t.height) - 1 || minor < -1e-9 || minor > limit - 1 + 1e-9)
            break;
        const double mc = std::clamp(minor, 0.0, double(limit - 1));
        const int i0 = int(std::floor(mc)), i1 = std::min(i0 + 1, limit - 1);
        const double f = mc - i0;
        const int M = int(std::lround(major));
        auto H = [&](int i) { return double(x_major ? t.h[std::size_t(i) * t.width + M] : t.h[std::size_t(M) * t.width + i]); };
        const double h = f == 0 ? H(i0) : H(i0) * (1 - f) + H(i1) * f;
        const double w = w0 + rise * k;
        if (std::isnan(h)) continue;
        r.margin = std::max(r.margin, h - w);
        if (h > w) r.shadow = true;
    }
    return r;
}

void compare_frames(const Terrain& t, double px, double py) {
    for (double alt : {3.0, 20.0})
        for (double az : {0.0, 30.0, 45.0, 90.0, 100.0, 135.0, 180.0, 225.0, 250.0, 270.0, 315.0, 345.0}) {
            LightParams lp{az, alt, px, py, 1.0, 1.0};
            ShadowOptions o;
            o.backend = Backend::Brute;
            const auto mask = shadow_mask(t.h, t.width, t.height, canonical_light(lp), o);
            std::size_t decisive_mismatches = 0, near_ties = 0;
            for (int y = 0; y < t.height; ++y)
                for (int x = 0; x < t.width; ++x) {
                    const OriginalFrameResult r = original_frame_ray(t, x, y, az, alt, px, py);
                    const bool canonical = mask[std::size_t(y) * t.width + x] == kMaskShadow;
                    if (std::abs(r.margin) < 1e-6) ++near_ties;
                    else if (canonical != r.shadow) ++decisive_mismatches;
                }
            EXPECT_EQ(decisive_mismatches, 0u) << t.name << " az=" << az << " alt=" << alt;
            EXPECT_LT(near_ties, t.h.size() / 50) << t.name << " az=" << az << " alt=" << alt;
        }
}

TEST(Octant, MatchesOriginalFrameBruteForce) {
    compare_frames(fbm(97, 61, 21, 40.0), 1.0, 1.0);
    compare_frames(fbm(64, 90, 5, 40.0), 2.0, 1.0);  // non-square pixels
    compare_frames(knife_ridges(50), 1.0, 1.0);
}

TEST(Octant, LightVectorIsSnappedOnAxesAndDiagonals) {
    for (double az : {0.0, 90.0, 180.0, 270.0, 360.0, -90.0}) {
        const CanonicalLight l = canonical_light({az, 30.0, 1.0, 1.0, 1.0, 1.0});
        EXPECT_EQ(l.Lu, 0.0) << az;
    }
    for (double az : {45.0, 135.0, 225.0, 315.0}) {
        const CanonicalLight l = canonical_light({az, 30.0, 1.0, 1.0, 1.0, 1.0});
        EXPECT_EQ(l.Lu, 1.0) << az;
        EXPECT_DOUBLE_EQ(l.s, std::tan(30.0 * std::numbers::pi / 180) * std::numbers::sqrt2);
    }
    // Non-square pixels: 45 degrees on the ground is not the pixel diagonal.
    const CanonicalLight l = canonical_light({45.0, 30.0, 2.0, 1.0, 1.0, 1.0});
    EXPECT_FALSE(l.octant.transpose);
    EXPECT_DOUBLE_EQ(l.Lu, 0.5);
}

TEST(Octant, RejectsBadParameters) {
    EXPECT_THROW(canonical_light({0.0, 91.0, 1.0, 1.0, 1.0, 1.0}), UsageError);
    EXPECT_THROW(canonical_light({0.0, 10.0, 0.0, 1.0, 1.0, 1.0}), UsageError);
    EXPECT_THROW(canonical_light({0.0, 10.0, 1.0, 1.0, -1.0, 1.0}), UsageError);
    EXPECT_TRUE(canonical_light({0.0, -5.0, 1.0, 1.0, 1.0, 1.0}).below_horizon);
}

}  // namespace
}  // namespace hillshadow::test

namespace hillshadow::test {
namespace {

// Every octant, sizes on and off the 8 x 8 blocks of the byte path: from_canonical puts each
// canonical cell where canonical_to_original says, and undoes to_canonical.
TEST(Octant, ByteCopiesMatchTheCellMapping) {
    std::uint32_t state = 12345;
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {8, 8}, {9, 8}, {8, 9}, {37, 53}, {64, 64}, {130, 17}, {200, 131}})
        for (int bits = 0; bits < 8; ++bits) {
            const Octant o{bool(bits & 1), bool(bits & 2), bool(bits & 4)};
            std::vector<std::uint8_t> original(std::size_t(w) * h);
            for (auto& b : original) b = std::uint8_t((state = state * 1664525u + 1013904223u) >> 24);
            const std::vector<std::uint8_t> canonical = core::to_canonical(original, w, h, o);
            ASSERT_EQ(core::from_canonical(canonical, w, h, o), original) << w << "x" << h << " octant " << bits;
            const core::CanonicalSize c = core::canonical_size(w, h, o);
            for (int v = 0; v < c.N; ++v)
                for (int u = 0; u < c.W; ++u) {
                    int x, y;
                    core::canonical_to_original(u, v, w, h, o, x, y);
                    ASSERT_EQ(canonical[std::size_t(v) * c.W + u], original[std::size_t(y) * w + x]);
                }
        }
}

// The grid the engine works on, in every octant: each canonical row holds the cells that
// canonical_to_original names, with the range and the nodata flag of the original cells; the
// octants that neither transpose nor flip u view the original rows instead of copying them.
TEST(Octant, CanonicalGridRowsMatchTheCellMapping) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {9, 8}, {37, 53}, {130, 17}})
        for (int bits = 0; bits < 8; ++bits) {
            const Octant o{bool(bits & 1), bool(bits & 2), bool(bits & 4)};
            std::vector<float> original(std::size_t(w) * h);
            for (std::size_t i = 0; i < original.size(); ++i) original[i] = float(i % 97) - 40.0f;
            const bool with_void = bits % 3 == 0 && original.size() > 3;
            if (with_void) original[original.size() / 2] = std::numeric_limits<float>::quiet_NaN();
            const core::CanonicalGrid g = cpu::make_canonical_grid(original, w, h, o);
            const bool viewed = !o.transpose && !o.flip_u;
            EXPECT_EQ(g.view != nullptr, viewed) << "octant " << bits;
            EXPECT_EQ(g.h.empty(), viewed) << "octant " << bits;
            EXPECT_EQ(g.may_have_nodata, with_void);
            EXPECT_EQ(g.min_height, -40.0f);
            EXPECT_EQ(g.max_height, float(std::min<std::size_t>(96, original.size() - 1)) - 40.0f);
            for (int v = 0; v < g.N; ++v)
                for (int u = 0; u < g.W; ++u) {
                    int x, y;
                    core::canonical_to_original(u, v, w, h, o, x, y);
                    const float expected = original[std::size_t(y) * w + x], got = g.row(v)[u];
                    ASSERT_TRUE(got == expected || (std::isnan(got) && std::isnan(expected)))
                        << w << "x" << h << " octant " << bits << " at " << u << "," << v;
                }
        }
}

}  // namespace
}  // namespace hillshadow::test
