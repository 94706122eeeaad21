// Benchmark of the Vulkan backend against the CPU path on one DEM: per light, the CPU's SMap
// build and query (all cores) and the Vulkan engine's build, query and mask download, plus the
// number of pixels where the two masks differ (must be 0). Not a test: run by
// scripts/gpu-bench.sh.
//
// usage: hillshadow_bench_vulkan (DEM_FILE | fbm:SIZE) [--alt A,...] [--az A,...]
//        [--threads N] [--device INDEX] [--repeat R]
// Vulkan times are the best of R computes (default 3) after a first one, which alone uploads
// the DEM and builds the canonical grid (reported as first_ms / prepare_ms).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/vulkan.hpp"
#include "bench_input.hpp"
#include "terrains.hpp"

using namespace hillshadow;
using namespace hillshadow::bench;

namespace {


struct Options {
    std::vector<double> alts = {5, 15, 45}, azs = {315};
    int threads = 0, device = -1, repeat = 3;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 2; i < argc; ++i) {
        const bool more = i + 1 < argc;
        if (!std::strcmp(argv[i], "--alt") && more) o.alts = parse_list(argv[++i]);
        else if (!std::strcmp(argv[i], "--az") && more) o.azs = parse_list(argv[++i]);
        else if (!std::strcmp(argv[i], "--threads") && more) o.threads = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--device") && more) o.device = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--repeat") && more) o.repeat = std::max(1, std::atoi(argv[++i]));
        else throw UsageError(std::string("unknown argument ") + argv[i]);
    }
    return o;
}

struct CpuResult {
    double build_ms, query_ms;
    std::vector<std::uint8_t> mask;  // original layout
};

CpuResult run_cpu(const Input& in, const CanonicalLight& light, int threads) {
    const core::CanonicalGrid g = cpu::make_canonical_grid(in.h, in.width, in.height, light.octant);
    const core::RayLight ray{light.Lu, light.s};
    Clock::time_point t0 = Clock::now();
    const core::SMap smap = cpu::build_smap(g, ray, core::LinkKind::Improved, cpu::Pass1::Sweep, threads);
    const double build_ms = ms_since(t0);
    t0 = Clock::now();
    const std::vector<std::uint8_t> canonical = cpu::query_grid_smap(smap, g, threads);
    const double query_ms = ms_since(t0);
    return {build_ms, query_ms, core::from_canonical(canonical, in.width, in.height, light.octant)};
}

/// Best-of-repeat Vulkan timings (after a first compute).
VulkanTimings best_vulkan(VulkanShadowEngine& vk, const Input& in, const CanonicalLight& light, int repeat,
                          std::vector<std::uint8_t>& mask) {
    VulkanTimings best;
    best.total_ms = 1e300;
    for (int r = 0; r < repeat; ++r) {
        vk.compute(in.h, in.width, in.height, light, mask);
        if (vk.last_timings().total_ms < best.total_ms) best = vk.last_timings();
    }
    return best;
}

std::size_t differences(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

}  // namespace

int main(int argc, char** argv) try {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: %s (DEM | fbm:SIZE) [--alt A,..] [--az A,..] [--threads N] [--device I] [--repeat R]\n",
                     argv[0]);
        return 2;
    }
    const Options o = parse(argc, argv);
    const Input in = load(argv[1]);
    VulkanShadowEngine vk(o.device, o.threads);
    std::printf("# %s: %d x %d; CPU threads %d; Vulkan device: %s\n", in.name.c_str(), in.width, in.height,
                cpu::resolve_threads(o.threads), vk.device_name().c_str());
    std::printf("%6s %5s | %9s %9s | %9s %10s %9s %9s %9s %9s | %8s %8s | %10s\n", "az", "alt", "cpu_build", "cpu_query",
                "vk_first", "vk_prepare", "vk_build", "vk_query", "vk_down", "vk_total", "build_x", "query_x",
                "mismatches");
    for (double az : o.azs)
        for (double alt : o.alts) {
            const CanonicalLight light = canonical_light({az, alt, in.px, in.py, 1.0, 1.0});
            const CpuResult c = run_cpu(in, light, o.threads);
            std::vector<std::uint8_t> mask;
            const Clock::time_point t0 = Clock::now();
            vk.compute(in.h, in.width, in.height, light, mask);  // uploads on the first light only
            const double first_ms = ms_since(t0);
            const double prepare_ms = vk.last_timings().prepare_ms;
            const VulkanTimings t = best_vulkan(vk, in, light, o.repeat, mask);
            std::printf("%6.1f %5.1f | %9.1f %9.1f | %9.1f %10.1f %9.1f %9.1f %9.1f %9.1f | %8.2f %8.2f | %10zu\n", az,
                        alt, c.build_ms, c.query_ms, first_ms, prepare_ms, t.build_ms, t.query_ms, t.download_ms,
                        t.total_ms, c.build_ms / t.build_ms, c.query_ms / t.query_ms, differences(mask, c.mask));
            std::fflush(stdout);
        }
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "hillshadow_bench_vulkan: %s\n", e.what());
    return 1;
}
