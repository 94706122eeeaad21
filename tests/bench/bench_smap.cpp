// Benchmark of the shadow engines on one DEM: SMap with improved links vs the paper's plain
// links (Pass1 by sweep and by doubling) vs the early-exit brute force. Prints one table row
// per light and engine: build ms, query ns per pixel, samples per query, and checks that every
// engine's mask equals the brute force's. Not a test: run by scripts/bench.sh.
//
// usage: hillshadow_bench_smap (DEM_FILE | fbm:SIZE) [--alt A,...] [--az A,...] [--threads N]
//        [--no-brute] [--engine smap-improved|smap-paper-sweep|smap-paper-double]
//        hillshadow_bench_smap --write-fbm FILE SIZE   (a Float32 GeoTIFF, UTM 16N, 10 m pixels)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "bench_input.hpp"
#include "terrains.hpp"

using namespace hillshadow;
using namespace hillshadow::bench;

namespace {


struct Row {
    const char* engine;
    double build_ms, query_ms;
    std::size_t samples;
    std::size_t mismatches;
};

void print_row(const Input& in, double az, double alt, const Row& r) {
    const double pixels = double(in.width) * in.height;
    std::printf("%-34s %6.1f %5.1f  %-16s %9.1f %9.1f %10.1f %9.2f %10zu\n", in.name.c_str(), az, alt, r.engine,
                r.build_ms, r.query_ms, r.query_ms * 1e6 / pixels, double(r.samples) / pixels, r.mismatches);
}

std::size_t differences(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

/// The synthetic benchmark DEM as a GeoTIFF that gdaldem can read too.
void write_fbm(const std::string& path, int n) {
    const Input in = load("fbm:" + std::to_string(n));
    OutputRaster r;
    r.width = r.height = n;
    r.type = SampleType::Float32;
    r.bands_f32.push_back(in.h);
    Georef g;
    // GTModelType = projected, GTRasterType = PixelIsArea, ProjectedCSType = EPSG:32616.
    g.tags.key_directory = {1, 1, 0, 3, 1024, 0, 1, 1, 1025, 0, 1, 1, 3072, 0, 1, 32616};
    g.tags.pixel_scale = {in.px, in.py, 0.0};
    g.tags.tiepoints = {0, 0, 0, 500000.0, 4000000.0, 0};
    write_raster(path, r, g, WriteOptions{});
}

}  // namespace

int main(int argc, char** argv) try {
    if (argc == 4 && !std::strcmp(argv[1], "--write-fbm")) {
        write_fbm(argv[2], std::atoi(argv[3]));
        return 0;
    }
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s (DEM | fbm:SIZE) [--alt A,..] [--az A,..] [--threads N] [--no-brute]\n", argv[0]);
        return 2;
    }
    std::vector<double> alts = {5, 15, 45}, azs = {315};
    int threads = 0;
    bool brute = true;
    std::string only;  // --engine NAME: run just that SMap engine
    for (int i = 2; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--alt") && i + 1 < argc) alts = parse_list(argv[++i]);
        else if (!std::strcmp(argv[i], "--az") && i + 1 < argc) azs = parse_list(argv[++i]);
        else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--no-brute")) brute = false;
        else if (!std::strcmp(argv[i], "--engine") && i + 1 < argc) only = argv[++i];
    }
    const Input in = load(argv[1]);
    for (double az : azs)
        for (double alt : alts) {
            LightParams lp;
            lp.azimuth_deg = az;
            lp.altitude_deg = alt;
            lp.pixel_size_x = in.px;
            lp.pixel_size_y = in.py;
            const CanonicalLight light = canonical_light(lp);
            const core::CanonicalGrid g = cpu::make_canonical_grid(in.h, in.width, in.height, light.octant);
            const core::RayLight ray{light.Lu, light.s};

            std::vector<std::uint8_t> reference;
            std::size_t brute_samples = 0;
            double brute_ms = 0;
            if (brute) {
                auto t0 = Clock::now();
                reference = cpu::query_grid_brute(g, ray, threads);
                brute_ms = ms_since(t0);
                cpu::query_grid_brute(g, ray, threads, {}, &brute_samples);
            }
            struct Engine {
                const char* name;
                core::LinkKind kind;
                cpu::Pass1 pass1;
            };
            for (const Engine& e : {Engine{"smap-improved", core::LinkKind::Improved, cpu::Pass1::Sweep},
                                    Engine{"smap-paper-sweep", core::LinkKind::Plain, cpu::Pass1::Sweep},
                                    Engine{"smap-paper-double", core::LinkKind::Plain, cpu::Pass1::Doubling}}) {
                if (!only.empty() && only != e.name) continue;
                auto t0 = Clock::now();
                const core::SMap smap = cpu::build_smap(g, ray, e.kind, e.pass1, threads);
                const double build_ms = ms_since(t0);
                t0 = Clock::now();
                const auto mask = cpu::query_grid_smap(smap, g, threads);
                const double query_ms = ms_since(t0);
                std::size_t samples = 0;
                cpu::query_grid_smap(smap, g, threads, {}, &samples);
                print_row(in, az, alt, {e.name, build_ms, query_ms, samples, brute ? differences(mask, reference) : 0});
            }
            if (brute) print_row(in, az, alt, {"brute-early-exit", 0.0, brute_ms, brute_samples, 0});
        }
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "hillshadow_bench_smap: %s\n", e.what());
    return 1;
}
