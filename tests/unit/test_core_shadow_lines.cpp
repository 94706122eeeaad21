// The first line that can shadow a rectangle (core/shadow_lines.hpp): no sample of any of the
// rectangle's rays that is above its ray lies on a line before it, on rough terrain, on
// terraces whose samples tie with the rays and above the ground; it is tight where the
// derivation says (a spike exactly at the ray's height does not count, one a float above
// does); and the SMap of a window built from it equals the brute force of the whole grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/ray.hpp"
#include "core/shadow_lines.hpp"
#include "exactness.hpp"
#include "hillshadow/tiles.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

core::CanonicalGrid view_of(const Terrain& t) {
    core::CanonicalGrid g;
    g.W = t.width;
    g.N = t.height;
    g.view = t.h.data();
    g.view_step = t.width;
    return g;
}

struct Rect {
    int u0, v0, W, N;
};

/// The lowest line on which some ray of the rectangle's grid points (at their cell's height
/// plus above_ground) has a sample above the ray: the ray cast's own arithmetic, every sample.
int lowest_hit_line(const core::CanonicalGrid& g, const core::RayLight& L, const Rect& r, double above_ground) {
    int lowest = r.v0;
    for (int v = r.v0; v < r.v0 + r.N; ++v)
        for (int u = r.u0; u < r.u0 + r.W; ++u) {
            const float h = g.row(v)[u];
            if (std::isnan(h)) continue;
            const core::QueryPoint P{double(u), double(v), double(h) + above_ground};
            for (int line = std::min(v, lowest) - 1; line >= 0; --line) {
                const core::SamplePos pos = core::sample_position(P, L, line);
                if (!core::inside_row(pos, g.W)) break;
                if (core::sample_height(g.row(line), pos) > core::ray_height(P, L, line)) lowest = line;
            }
        }
    return lowest;
}

TEST(ShadowLines, NoHitLiesBeforeTheFirstLine) {
    const Terrain rough = with_voids(fbm(160, 150, 7, 120.0), 5), steps = terraces(120, 140, 3);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> pick(0, 1 << 30);
    int tightened = 0, cases = 0;
    for (const Terrain* t : {&rough, &steps}) {
        const core::CanonicalGrid g = view_of(*t);
        const core::LineChunkMaxima m = core::line_chunk_maxima(g);
        for (double Lu : {0.0, 0.3, 0.5, 1.0, 0.71})
            for (double s : {0.5, 1.0, 2.0, 10.0, 40.0})
                for (double above : {0.0, 3.0})
                    for (int k = 0; k < 3; ++k) {
                        const int W = 1 + pick(rng) % 40, N = 1 + pick(rng) % 30;
                        const Rect r{pick(rng) % (g.W - W + 1), pick(rng) % (g.N - N + 1), W, N};
                        const core::RayLight L{Lu, s};
                        const int first = core::first_shadowing_line(
                            m, g.W, L, r.u0, r.v0, r.W, r.N, core::lowest_in_rect(g, r.u0, r.v0, r.W, r.N));
                        EXPECT_LE(first, lowest_hit_line(g, L, r, above))
                            << t->name << " Lu " << Lu << " s " << s << " rect " << r.u0 << "," << r.v0;
                        tightened += first > 0;
                        ++cases;
                    }
    }
    EXPECT_GT(tightened, cases / 2);  // the bound skips lines in most of these cases
}

TEST(ShadowLines, ASpikeCountsOnlyAboveTheRay) {
    // A flat plain at 0 and one spike 20 lines toward the light of the rectangle's first line:
    // the lowest ray passes it at exactly s * 20.
    Terrain t = blank("spike", 256, 64);
    const core::RayLight L{0.25, 0.5};
    const Rect r{30, 40, 8, 8};
    const int spike_line = r.v0 - 20;
    t.at(30 - 5, spike_line) = float(L.s * 20);  // on the band: u0 - Lu * 20 = 25
    const core::CanonicalGrid g = view_of(t);
    const auto first = [&] {
        return core::first_shadowing_line(core::line_chunk_maxima(g), g.W, L, r.u0, r.v0, r.W, r.N,
                                          core::lowest_in_rect(g, r.u0, r.v0, r.W, r.N));
    };
    EXPECT_EQ(first(), r.v0);  // a sample at the ray's height does not shadow
    t.at(30 - 5, spike_line) = std::nextafter(float(L.s * 20), 1e9f);
    EXPECT_EQ(first(), spike_line);
    EXPECT_EQ(lowest_hit_line(g, L, r, 0.0), spike_line);
    t.at(30 - 5, spike_line) = 0.0f;
    t.at(200, spike_line) = 1e6f;  // off the band of the rectangle's rays (another run of cells)
    EXPECT_EQ(first(), r.v0);
}

TEST(ShadowLines, TheBandReachesTheFarthestRays) {
    // Only the rectangle's last row reads cell 63 of line 20 (its ray, 27 lines back, samples
    // u = 70 - 6.75), and that cell lies in another run of cells than the first row's samples.
    Terrain t = blank("far rays", 256, 64);
    const core::RayLight L{0.25, 0.5};
    const Rect r{70, 40, 1, 8};
    t.at(63, 20) = 100.0f;
    const core::CanonicalGrid g = view_of(t);
    ASSERT_EQ(lowest_hit_line(g, L, r, 0.0), 20);
    EXPECT_EQ(core::first_shadowing_line(core::line_chunk_maxima(g), g.W, L, r.u0, r.v0, r.W, r.N,
                                         core::lowest_in_rect(g, r.u0, r.v0, r.W, r.N)),
              20);
}

/// Windows of a grid: the SMap of each (its sweep from the first line that can shadow it)
/// equals the brute force of the whole grid, on terraces whose samples tie with the rays.
TEST(ShadowLines, WindowsEqualTheWholeBruteForceOnTies) {
    const Terrain t = terraces(150, 130, 29);
    const PixelWindow windows[] = {{0, 0, 40, 30}, {100, 90, 50, 40}, {60, 50, 17, 23}, {0, 120, 150, 10}, {75, 0, 1, 130}};
    // One engine per height above ground for every light and window: what it keeps (the line
    // maxima per octant, the lowest cell per window) must follow them.
    ShadowOptions smap;
    smap.backend = Backend::SMap;
    ShadowEngine on_ground(t.h, t.width, t.height, smap);
    smap.above_ground = 5.0;
    ShadowEngine raised(t.h, t.width, t.height, smap);
    for (int o = 0; o < 8; ++o)
        for (double Lu : {0.1, 0.7})
            for (double s : {0.5, 2.0, 10.0})
                for (double above : {0.0, 5.0}) {
                    CanonicalLight light;
                    light.octant = {(o & 1) != 0, (o & 2) != 0, (o & 4) != 0};
                    light.Lu = Lu;
                    light.s = s;
                    ShadowOptions brute;
                    brute.backend = Backend::Brute;
                    brute.above_ground = above;
                    std::vector<std::uint8_t> whole, part;
                    ShadowEngine(t.h, t.width, t.height, brute).compute(light, whole);
                    ShadowEngine& engine = above > 0 ? raised : on_ground;
                    for (const PixelWindow& w : windows) {
                        engine.compute(light, w, part);
                        std::string where;
                        EXPECT_EQ(count_mismatches(part, crop_grid(whole, t.width, w), w.width, &where), 0u)
                            << "octant " << o << " Lu " << Lu << " s " << s << " window " << w.x0 << "," << w.y0 << where;
                    }
                }
}

}  // namespace
}  // namespace hillshadow::test
