// The SMap's two-byte links (core/smap.hpp): a link names a line at most kMaxLinkDistance back,
// and a farther target is reached through a relay. On a strip longer than that the relays must
// exist and the masks must still be the brute force's, for the improved links (sweep) and the
// paper's plain links (sweep and doubling), at grid points and off them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "core/smap.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::test {
namespace {

constexpr int kStripWidth = 8;
constexpr int kStripLines = core::kMaxLinkDistance + 4500;
constexpr float kWall = 1000.0f;

/// A canonical strip, flat at 0 but for a wall of height kWall on its first three lines (the
/// light side): the wall's top line is Black and every flat line in between is White, so the
/// links of the far lines name the wall from more than kMaxLinkDistance lines away.
core::CanonicalGrid walled_strip() {
    core::CanonicalGrid g;
    g.W = kStripWidth;
    g.N = kStripLines;
    g.h.assign(std::size_t(g.W) * std::size_t(g.N), 0.0f);
    std::fill_n(g.h.begin(), 3 * g.W, kWall);
    g.min_height = 0.0f;
    g.max_height = kWall;
    g.may_have_nodata = false;
    return g;
}

std::size_t relays(const core::SMap& smap) {
    return std::size_t(std::count(smap.next.begin(), smap.next.end(), core::Link(core::kMaxLinkDistance)));
}

/// Rows where the mask is checked against the brute force (whose rays here are ~68 000
/// samples long, too many for all 560 000 pixels): the first rows past the link range, the
/// shadow's end and the last rows.
const std::vector<int>& checked_rows() {
    static const std::vector<int> rows = {3, 4, 1000, core::kMaxLinkDistance, core::kMaxLinkDistance + 1,
                                          core::kMaxLinkDistance + 3, 66000, 67999, 68000, 68001, 68002, 68003,
                                          68004, 69000, kStripLines - 2, kStripLines - 1};
    return rows;
}

/// Pixels of the checked rows where the mask's query (core::smap_query_row) differs from the
/// brute force. (Only these rows: at the strip's edge columns every line is Black, so their
/// queries are as long as the brute force's.)
std::size_t mismatches(const core::SMap& smap, const core::CanonicalGrid& g, const core::RayLight& light) {
    std::size_t n = 0;
    std::vector<std::uint8_t> row(std::size_t(g.W));
    for (int v : checked_rows()) {
        core::smap_query_row(smap, g, v, 0, g.W, 0.0, row.data());
        for (int u = 0; u < g.W; ++u) {
            const core::QueryPoint P{double(u), double(v), double(g.row(v)[u])};
            n += row[std::size_t(u)] != (core::brute_is_shadowed(g, light, P, /*early_exit=*/true) ? kMaskShadow : kMaskLit);
        }
    }
    return n;
}

TEST(SMapLinks, LinkToAndLinkedLineRoundTrip) {
    EXPECT_EQ(core::link_to(10, core::kNoLine), core::kNoLink);
    EXPECT_EQ(core::linked_line(10, core::kNoLink), core::kNoLine);
    EXPECT_EQ(core::linked_line(10, core::link_to(10, 3)), 3);
    EXPECT_EQ(core::linked_line(70000, core::link_to(70000, 70000 - core::kMaxLinkDistance)),
              70000 - core::kMaxLinkDistance);
    // One line farther: a relay, the farthest line a link can name.
    EXPECT_EQ(core::linked_line(70000, core::link_to(70000, 70000 - core::kMaxLinkDistance - 1)),
              70000 - core::kMaxLinkDistance);
}

TEST(SMapLinks, TargetsBeyondTheLinkRangeAreReachedThroughRelays) {
    const core::CanonicalGrid g = walled_strip();
    // The shadow of the wall ends near line 68000, past the link range: lines beyond it are
    // lit, lines before it in shadow. Lu = 0 (a light along the grid axis) and a slight drift.
    struct Case {
        core::LinkKind kind;
        cpu::Pass1 pass1;
        const char* name;
    };
    const Case cases[] = {{core::LinkKind::Improved, cpu::Pass1::Sweep, "improved"},
                          {core::LinkKind::Plain, cpu::Pass1::Sweep, "plain sweep"},
                          {core::LinkKind::Plain, cpu::Pass1::Doubling, "plain doubling"}};
    for (double Lu : {0.0, 1e-5}) {
        const core::RayLight light{Lu, double(kWall) / 68000.0};
        // The shadow reaches past the link range, and ends.
        ASSERT_TRUE(core::brute_is_shadowed(g, light, {3.0, 67000.0, 0.0}, true));
        ASSERT_FALSE(core::brute_is_shadowed(g, light, {3.0, 69000.0, 0.0}, true));
        for (const Case& c : cases) {
            const std::string label = std::string(c.name) + " Lu=" + std::to_string(Lu);
            const core::SMap smap = cpu::build_smap(g, light, c.kind, c.pass1, 0);
            EXPECT_GT(relays(smap), 0u) << label;
            EXPECT_EQ(mismatches(smap, g, light), 0u) << label;
            // Points between the grid lines, on the wall's shadow edge and around it.
            for (double v : {66000.5, 67990.25, 68001.75, 69000.5})
                for (double u : {1.5, 3.25, 5.75}) {
                    const core::QueryPoint P{u, v, 0.0};
                    EXPECT_EQ(core::smap_is_shadowed(smap, g, P, /*grid_point=*/false),
                              core::brute_is_shadowed(g, light, P, /*early_exit=*/true))
                        << label << " at (" << u << ", " << v << ")";
                }
        }
    }
}

}  // namespace
}  // namespace hillshadow::test
