// The two builds of Pass0 (core::classify_block): the AVX2 one, which runs where the CPU has
// AVX2, and the portable x86-64 one, which runs everywhere else. Both must give the same SMap
// bit for bit, so the portable build is forced here and compared link by link, and its masks
// against the reference ray cast (the exactness suites run whichever build the CPU picks).
#include <gtest/gtest.h>

#include "core/canonical.hpp"
#include "core/smap.hpp"
#include "cpu/cpu_backend.hpp"
#include "exactness.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

/// Restores the CPU's own choice when a test ends, whatever happens in it.
struct PortablePass0 {
    PortablePass0() { core::set_pass0_kernel(core::Pass0Kernel::Portable); }
    ~PortablePass0() { core::set_pass0_kernel(core::Pass0Kernel::Best); }
};

void expect_same_smaps(const Terrain& t) {
    std::size_t black_links = 0;
    for (double alt : {2.0, 15.0, 60.0})
        for (double az : test_azimuths()) {
            LightParams lp;
            lp.azimuth_deg = az;
            lp.altitude_deg = alt;
            const CanonicalLight light = canonical_light(lp);
            const core::CanonicalGrid g = cpu::make_canonical_grid(t.h, t.width, t.height, light.octant);
            const core::RayLight ray{light.Lu, light.s};
            for (core::LinkKind kind : {core::LinkKind::Improved, core::LinkKind::Plain}) {
                const core::SMap best = cpu::build_smap(g, ray, kind, cpu::Pass1::Sweep, 2);
                core::SMap portable;
                {
                    PortablePass0 scope;
                    EXPECT_FALSE(core::pass0_uses_avx2());
                    portable = cpu::build_smap(g, ray, kind, cpu::Pass1::Sweep, 2);
                    EXPECT_EQ(cpu::query_grid_smap(portable, g, 2), cpu::query_grid_brute(g, ray, 2))
                        << t.name << " az " << az << " alt " << alt;
                }
                ASSERT_EQ(best.next, portable.next) << t.name << " az " << az << " alt " << alt;
                for (core::Link link : best.next) black_links += link != core::kNoLink;
            }
        }
    EXPECT_GT(black_links, 0u) << t.name;  // the SMaps compared are not empty
}

TEST(Pass0Kernels, PortableBuildGivesTheSameSMaps) {
    expect_same_smaps(fbm(300, 170, 5));
    expect_same_smaps(with_voids(fbm(150, 160, 9), 2));
    expect_same_smaps(knife_ridges(96));
    expect_same_smaps(steps(90));
    expect_same_smaps(tilted_plane(80, 0.5, -0.25));
}

#if defined(__x86_64__) || defined(__i386__)
TEST(Pass0Kernels, BestIsAvx2WhereTheCpuHasIt) {
    EXPECT_EQ(core::pass0_uses_avx2(), bool(__builtin_cpu_supports("avx2")));
}
#endif

}  // namespace
}  // namespace hillshadow::test
