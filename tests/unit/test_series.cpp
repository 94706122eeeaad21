// run_series against composing single shadow masks by hand; the quadrature weights.
#include <gtest/gtest.h>

#include <cmath>

#include "hillshadow/error.hpp"
#include "hillshadow/series.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

TEST(Series, SampleTimesUseTheMidpointRule) {
    const auto t = sample_times(0.0, 3600.0, 600.0);  // 7 samples, 10 minutes apart
    ASSERT_EQ(t.size(), 7u);
    EXPECT_DOUBLE_EQ(t.front().weight_hours, 300.0 / 3600);
    EXPECT_DOUBLE_EQ(t[3].weight_hours, 600.0 / 3600);
    double total = 0;
    for (const auto& s : t) total += s.weight_hours;
    EXPECT_DOUBLE_EQ(total, 1.0);
    const auto odd = sample_times(0.0, 1000.0, 600.0);  // the window is not a multiple of the step
    ASSERT_EQ(odd.size(), 2u);
    EXPECT_DOUBLE_EQ(odd[1].weight_hours, 700.0 / 3600);
    EXPECT_THROW(sample_times(0.0, 10.0, 0.0), UsageError);
    EXPECT_THROW(sample_times(10.0, 0.0, 1.0), UsageError);
}

TEST(Series, ProductsEqualComposedMasks) {
    Terrain t = with_voids(fbm(90, 70, 4, 60.0), 2);
    std::vector<SeriesSample> samples;
    for (int k = 0; k < 9; ++k) {
        const double az = 60.0 + 30.0 * k, alt = k == 0 || k == 8 ? -1.0 : 3.0 + 4.0 * k;
        samples.push_back({1e9 + 900.0 * k, 0.25, 6.0 + 0.25 * k, canonical_light({az, alt, 1.0, 1.0, 1.0, 1.0})});
    }
    ShadowOptions o;
    int streamed = 0;
    const SeriesResult r = run_series(t.h, t.width, t.height, {0, 0, t.width, t.height}, samples, {}, o,
                                      [&](int, const std::vector<std::uint8_t>&) { ++streamed; }, {});
    EXPECT_EQ(streamed, 9);
    std::vector<float> hours(t.h.size(), 0.0f), first(t.h.size(), NAN), last(t.h.size(), NAN);
    for (const SeriesSample& s : samples) {
        const auto m = shadow_mask(t.h, t.width, t.height, s.light, o);
        for (std::size_t i = 0; i < m.size(); ++i)
            if (m[i] == kMaskLit) {
                hours[i] += float(s.weight_hours);
                if (std::isnan(first[i])) first[i] = float(s.local_clock_hours);
                last[i] = float(s.local_clock_hours);
            }
    }
    std::size_t lit_somewhere = 0;
    for (std::size_t i = 0; i < t.h.size(); ++i) {
        if (std::isnan(t.h[i])) {
            EXPECT_TRUE(std::isnan(r.sunhours[i]) && std::isnan(r.firstlight[i]) && std::isnan(r.lastlight[i]));
            continue;
        }
        EXPECT_FLOAT_EQ(r.sunhours[i], hours[i]) << i;
        EXPECT_EQ(std::isnan(r.firstlight[i]), std::isnan(first[i])) << i;
        if (!std::isnan(first[i])) {
            ++lit_somewhere;
            EXPECT_FLOAT_EQ(r.firstlight[i], first[i]);
            EXPECT_FLOAT_EQ(r.lastlight[i], last[i]);
        }
    }
    EXPECT_GT(lit_somewhere, t.h.size() / 2);
}

}  // namespace
}  // namespace hillshadow::test
