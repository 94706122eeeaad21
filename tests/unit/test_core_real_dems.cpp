// SMap (improved links; plain links on a subset) against the reference ray cast on every
// shared real DEM, 24 azimuths x altitudes {2, 5, 15, 30, 60} degrees: 0 mismatching pixels.
// The SMap is built on the whole DEM; the comparison runs on every canonical row of small
// DEMs and on an evenly spread subset of rows of large ones (the brute force is the slow part).
#include <gtest/gtest.h>

#include <cmath>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "exactness.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/raster.hpp"
#include "shared_data.hpp"

namespace hillshadow::test {
namespace {

constexpr std::size_t kBrutePixelsPerLight = 60000;

std::size_t mismatches_on_rows(const core::SMap& smap, const core::CanonicalGrid& g, const core::RayLight& ray,
                               int row_step, std::string& first) {
    std::size_t n = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : n)
    for (int v = 0; v < g.N; v += row_step)
        for (int u = 0; u < g.W; ++u) {
            const float h = g.row(v)[u];
            if (std::isnan(h)) continue;
            for (double dw : {0.0, 1e-3}) {
                const core::QueryPoint P{double(u), double(v), double(h) + dw};
                if (core::smap_is_shadowed(smap, g, P, true) != core::brute_is_shadowed(g, ray, P, true)) {
                    ++n;
#pragma omp critical
                    if (first.empty()) first = "u=" + std::to_string(u) + " v=" + std::to_string(v) + " dw=" + std::to_string(dw);
                }
            }
        }
    return n;
}

class RealDem : public ::testing::TestWithParam<std::string> {};

TEST_P(RealDem, SMapMatchesBruteForce) {
    if (shared_dems().empty()) GTEST_SKIP() << "shared DEM folder absent: " << shared_dem_dir();
    const Dem dem = read_dem((shared_dem_dir() / GetParam()).string());
    double px = 1, py = 1;
    if (dem.georef.geotransform) {
        const GroundPixelSize g = ground_pixel_size(dem);
        px = g.x;
        py = g.y;
    }
    const int row_step = int(std::max<std::size_t>(1, dem.pixel_count() / kBrutePixelsPerLight));
    for (double alt : test_altitudes())
        for (double az : test_azimuths()) {
            const CanonicalLight light = canonical_light({az, alt, px, py, 1.0, 1.0});
            const core::CanonicalGrid g = cpu::make_canonical_grid(dem.heights, dem.width, dem.height, light.octant);
            const core::RayLight ray{light.Lu, light.s};
            const bool plain_too = int(az) % 90 == 45 && alt <= 5;
            for (core::LinkKind kind : {core::LinkKind::Improved, core::LinkKind::Plain}) {
                if (kind == core::LinkKind::Plain && !plain_too) continue;
                const core::SMap smap = cpu::build_smap(g, ray, kind, cpu::Pass1::Sweep, 0);
                std::string first;
                EXPECT_EQ(mismatches_on_rows(smap, g, ray, row_step, first), 0u)
                    << GetParam() << " az=" << az << " alt=" << alt
                    << (kind == core::LinkKind::Plain ? " plain" : " improved") << " first at " << first;
            }
        }
}

std::vector<std::string> dems_or_placeholder() {
    std::vector<std::string> d = shared_dems();
    if (d.empty()) d.push_back("(no shared DEM folder)");
    return d;
}

INSTANTIATE_TEST_SUITE_P(SharedDems, RealDem, ::testing::ValuesIn(dems_or_placeholder()),
                         [](const auto& info) { return test_name_of(info.param); });

}  // namespace
}  // namespace hillshadow::test
