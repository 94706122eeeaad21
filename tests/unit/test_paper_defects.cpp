// The paper's SMap algorithm as written (Sakalauskas, "Hybrid Terrain Shadow Ray Casting",
// sections 3-8) is not exact; ours is. For each defect (a)-(f) listed in core/smap.hpp:
//   * the literal algorithm of paper_literal.hpp with every defect fixed except that one
//     disagrees with the reference ray cast (core::brute_is_shadowed, no early exit) on some
//     small terrain, light and query point, found by a bounded deterministic search;
//   * the same literal algorithm with every defect fixed agrees with the reference on that
//     case (so the disagreement is that defect's alone);
//   * our engine (cpu::build_smap, improved and plain links, both Pass1 variants, then
//     core::smap_is_shadowed) agrees with the reference on every query of that case.
// Then: the literal algorithm with every defect fixed is exact on many random dyadic maps
// (where all its arithmetic is exact), and our engine is exact on thousands of tiny random maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/ray.hpp"
#include "core/smap.hpp"
#include "cpu/cpu_backend.hpp"
#include "paper_literal.hpp"

namespace hillshadow::test {
namespace {

using core::CanonicalGrid;
using core::QueryPoint;
using core::RayLight;
using paper::Defect;

constexpr float kNoData = std::numeric_limits<float>::quiet_NaN();

/// A small deterministic generator (splitmix64), so that every search is reproducible on any
/// standard library (the <random> distributions are implementation-defined).
struct Rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    int below(int n) { return int(next() % std::uint64_t(n)); }
    int between(int lo, int hi) { return lo + below(hi - lo + 1); }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    template <typename T>
    const T& pick(const std::vector<T>& v) { return v[std::size_t(below(int(v.size())))]; }
};

CanonicalGrid make_grid(int W, int N, std::vector<float> h) {
    CanonicalGrid g;
    g.W = W;
    g.N = N;
    g.h.assign(h.begin(), h.end());
    for (float x : g.h)
        if (x > g.max_height) g.max_height = x;  // NaN compares false
    return g;
}

struct Query {
    QueryPoint P;
    bool grid_point = false;  ///< P is a grid point at or above its cell (smap_is_shadowed's flag)
};

struct Case {
    CanonicalGrid g;
    RayLight L;
    std::vector<Query> queries;
};

std::string describe(const CanonicalGrid& g, const RayLight& L) {
    std::ostringstream os;
    os.precision(17);
    os << "W=" << g.W << " N=" << g.N << " Lu=" << L.Lu << " s=" << L.s << " rows v=0..N-1: {";
    for (int v = 0; v < g.N; ++v) {
        os << (v ? ", " : "") << "{";
        for (int u = 0; u < g.W; ++u) os << (u ? "," : "") << g.row(v)[u];
        os << "}";
    }
    os << "}";
    return os.str();
}

std::string describe(const QueryPoint& P) {
    std::ostringstream os;
    os.precision(17);
    os << "P=(u=" << P.u << ", v=" << P.v << ", w=" << P.w << ")";
    return os.str();
}

bool brute(const Case& c, const Query& q) { return core::brute_is_shadowed(c.g, c.L, q.P, /*early_exit=*/false); }

/// Every valid grid point at its own height.
std::vector<Query> grid_queries(const CanonicalGrid& g) {
    std::vector<Query> q;
    for (int v = 0; v < g.N; ++v)
        for (int u = 0; u < g.W; ++u)
            if (!std::isnan(g.row(v)[u])) q.push_back({{double(u), double(v), double(g.row(v)[u])}, true});
    return q;
}

/// Index of the first query where the literal algorithm with `defects` disagrees with the
/// reference, or -1.
int first_literal_mismatch(const Case& c, const paper::Defects& defects) {
    const paper::LiteralSMap smap(c.g, c.L, defects);
    for (std::size_t i = 0; i < c.queries.size(); ++i)
        if (smap.IsShadowed(c.queries[i].P) != brute(c, c.queries[i])) return int(i);
    return -1;
}

/// Random small maps without nodata, integer heights, lights from the given lists.
struct SearchSpace {
    int min_size = 3, max_size = 8;
    int max_height = 5;
    std::vector<double> Lu;
    std::vector<double> s;
    int non_grid_queries = 0;  ///< random points off the grid (dyadic coordinates) per map
    bool above_surface = false;  ///< those points at or above the four grid points around them
    /// Only count a query whose ray has its highest sample (the nearest to P, among equals)
    /// strictly inside the ray: not T0 and with an in-map sample after it, so that the
    /// silhouette test there involves three in-map samples and no map edge.
    bool interior_maximum = false;
};

Case random_case(const SearchSpace& space, std::uint64_t seed) {
    Rng rng{seed};
    Case c;
    // Small maps first: the size bound grows with the seed.
    const int cap = std::min(space.max_size, space.min_size + int(seed / 200));
    const int W = rng.between(space.min_size, cap), N = rng.between(space.min_size, cap);
    std::vector<float> h(std::size_t(W) * N);
    for (float& x : h) x = float(rng.between(0, space.max_height));
    c.g = make_grid(W, N, std::move(h));
    c.L.Lu = rng.pick(space.Lu);
    c.L.s = rng.pick(space.s);
    c.queries = grid_queries(c.g);
    for (int k = 0; k < space.non_grid_queries; ++k) {
        // Multiples of 1/8 (exact arithmetic with dyadic lights), off the grid in u or v.
        const double u = rng.between(0, 8 * (W - 1)) / 8.0, v = rng.between(0, 8 * (N - 1)) / 8.0;
        double w = rng.between(-8, 8 * (space.max_height + 1)) / 8.0;
        if (u == std::floor(u) && v == std::floor(v)) continue;
        if (space.above_surface) {
            const int iu = int(u), iv = int(v);
            double top = -INFINITY;
            for (int dv : {0, 1})
                for (int du : {0, 1}) top = std::max(top, double(c.g.row(std::min(iv + dv, N - 1))[std::min(iu + du, W - 1)]));
            w = top + rng.between(0, 16) / 8.0;
        }
        c.queries.push_back({{u, v, w}, false});
    }
    return c;
}

/// See SearchSpace::interior_maximum.
bool maximum_inside_ray(const Case& c, const QueryPoint& P) {
    std::vector<double> excess;  // h' - w' of the samples from T0 on (-inf: nodata)
    for (int vs = int(std::floor(P.v)); vs >= 0 && vs <= c.g.N - 1; --vs) {
        const core::SamplePos u = core::sample_position(P, c.L, vs);
        if (!core::inside_row(u, c.g.W)) break;
        const double e = core::sample_height(c.g.row(vs), u) - core::ray_height(P, c.L, vs);
        excess.push_back(std::isnan(e) ? -INFINITY : e);
    }
    if (excess.empty()) return false;
    std::size_t best = 0;
    for (std::size_t i = 1; i < excess.size(); ++i)
        if (excess[i] > excess[best]) best = i;
    return best > 0 && best + 1 < excess.size() && excess[best + 1] > -INFINITY;
}

struct Found {
    Case c;
    int query = -1;
    std::uint64_t seed = 0;
};

/// The first seed whose case the literal algorithm gets wrong with only `defect`, but right
/// with every defect fixed.
std::optional<Found> find_counterexample(Defect defect, const SearchSpace& space, int max_seeds) {
    for (int seed = 0; seed < max_seeds; ++seed) {
        Case c = random_case(space, std::uint64_t(seed));
        const paper::LiteralSMap smap(c.g, c.L, paper::only(defect));
        int q = -1;
        for (std::size_t i = 0; i < c.queries.size() && q < 0; ++i) {
            const QueryPoint& P = c.queries[i].P;
            if (smap.IsShadowed(P) != brute(c, c.queries[i]) &&
                (!space.interior_maximum || maximum_inside_ray(c, P)))
                q = int(i);
        }
        if (q < 0 || first_literal_mismatch(c, paper::all_fixed()) >= 0) continue;
        return Found{std::move(c), q, std::uint64_t(seed)};
    }
    return std::nullopt;
}

struct EngineVariant {
    core::LinkKind kind;
    cpu::Pass1 pass1;
    const char* name;
};
const EngineVariant kEngineVariants[] = {
    {core::LinkKind::Improved, cpu::Pass1::Sweep, "improved/sweep"},
    {core::LinkKind::Plain, cpu::Pass1::Sweep, "plain/sweep"},
    {core::LinkKind::Plain, cpu::Pass1::Doubling, "plain/doubling"},
};

/// Our engine against the reference on every query of the case; returns the mismatches.
int engine_mismatches(const Case& c, std::string* first = nullptr) {
    int n = 0;
    for (const EngineVariant& e : kEngineVariants) {
        const core::SMap m = cpu::build_smap(c.g, c.L, e.kind, e.pass1, /*threads=*/1);
        for (const Query& q : c.queries) {
            const bool expected = brute(c, q);
            if (core::smap_is_shadowed(m, c.g, q.P, q.grid_point) == expected) continue;
            if (n++ == 0 && first)
                *first = std::string(e.name) + " grid_point=" + (q.grid_point ? "1 " : "0 ") + describe(c.g, c.L) +
                         " " + describe(q.P) + " brute=" + (expected ? "shadow" : "lit");
        }
    }
    return n;
}

/// The reference's first hit on P's ray, for the report: "v'=.. u'=.. h'=.. w'=..".
std::string first_hit(const Case& c, const QueryPoint& P) {
    std::ostringstream os;
    os.precision(17);
    for (int vs = int(std::floor(P.v)); vs >= 0 && vs <= c.g.N - 1; --vs) {
        const core::SamplePos u = core::sample_position(P, c.L, vs);
        if (!core::inside_row(u, c.g.W)) break;
        const double h = core::sample_height(c.g.row(vs), u), w = core::ray_height(P, c.L, vs);
        if (h > w) {
            os << "first hit v'=" << vs << " u'=" << u.value() << " h'=" << h << " w'=" << w;
            return os.str();
        }
    }
    return "no hit";
}

/// The common body of the defect tests: a counterexample was found; report it and check that
/// the literal algorithm with every defect fixed and our engine both get it right.
void check_defect(Defect defect, const std::optional<Found>& found) {
    ASSERT_TRUE(found.has_value()) << "no counterexample for " << paper::name(defect) << " in the search bound";
    const Case& c = found->c;
    const Query& q = c.queries[std::size_t(found->query)];
    const bool expected = brute(c, q);
    std::cout << "[counterexample " << paper::name(defect) << "] seed=" << found->seed << " " << describe(c.g, c.L)
              << " " << describe(q.P) << ": reference " << (expected ? "shadow" : "lit") << " (" << first_hit(c, q.P)
              << "), paper with this defect " << (expected ? "lit" : "shadow") << "\n";
    // The defect alone makes the literal algorithm wrong on this point ...
    EXPECT_NE(paper::LiteralSMap(c.g, c.L, paper::only(defect)).IsShadowed(q.P), expected);
    // ... and with it fixed too the literal algorithm is right on every query of the case ...
    EXPECT_EQ(first_literal_mismatch(c, paper::all_fixed()), -1);
    // ... as is our engine.
    std::string where;
    EXPECT_EQ(engine_mismatches(c, &where), 0) << where;
}

// Lights where every operation of the literal algorithm is exact (dyadic Lu and s, integer
// heights), so that a disagreement is the algorithm's, not rounding's. s = 0 (the sun on the
// horizon, which the light conversion treats as below it) is left out.
const std::vector<double> kDyadicLu = {0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0};
const std::vector<double> kDyadicS = {0.25, 0.5, 1.0, 2.0};

SearchSpace dyadic_space() {
    SearchSpace sp;
    sp.Lu = kDyadicLu;
    sp.s = kDyadicS;
    return sp;
}

constexpr int kMaxSeeds = 20000;

// (a) HasSilhouette reads height[] off the map as if clamped. The last in-map sample of a ray
// (next line v - 1 < 0, or u - Lu < 0) can be its highest; with the clamped neighbour it need
// not pass IsSilhouette, the element is White and the query misses it. Queries: grid points.
TEST(PaperDefects, A_ClampedEdgeHeights) {
    check_defect(Defect::ClampEdges, find_counterexample(Defect::ClampEdges, dyadic_space(), kMaxSeeds));
}

// (b) The 5 positions a, b, C1u, C0u + Lu, C2u - Lu are the kinks and ends of the segment;
// the light-side and P-side conditions are each linear in between, but both can hold only
// strictly inside a piece (one rising, one falling through zero). Queries: grid points.
TEST(PaperDefects, B_FivePositionsAreNotEnough) {
    SearchSpace sp = dyadic_space();
    sp.interior_maximum = true;  // away from the map edges, where defect (a) lives
    check_defect(Defect::FivePoints, find_counterexample(Defect::FivePoints, sp, kMaxSeeds));
}

// (c) IsSilhouette is strict on both sides. Where q = h' + s v' has a plateau at its maximum
// (h' - w' constant along the ray: a ramp rising toward the light with slope exactly s), no
// sample of the plateau is a strict local maximum. Queries: grid points.
TEST(PaperDefects, C_StrictLightSide) {
    SearchSpace sp = dyadic_space();
    sp.interior_maximum = true;
    check_defect(Defect::StrictLightSide, find_counterexample(Defect::StrictLightSide, sp, kMaxSeeds));
}

// The ramp case of (c) by hand: one column (Lu = 0, every column alike), s = 1, heights along
// v: 0 | 5 4 3 | 0 0. The ray from the grid point v = 5 slides along the ramp v = 1..3 (q = 6
// on all three, above P's q = 5), so the reference says shadow; lines 1..3 are no strict local
// maxima of q, line 0 (q = 0) and line 4 (q = 4) are lower than a neighbour: all White.
TEST(PaperDefects, C_StrictLightSideRamp) {
    const int W = 3, N = 6;
    const float column[N] = {0, 5, 4, 3, 0, 0};
    std::vector<float> h;
    for (int v = 0; v < N; ++v)
        for (int u = 0; u < W; ++u) h.push_back(column[v]);
    Case c;
    c.g = make_grid(W, N, h);
    c.L = {0.0, 1.0};
    c.queries = grid_queries(c.g);
    const QueryPoint P{1.0, 5.0, 0.0};
    ASSERT_TRUE(core::brute_is_shadowed(c.g, c.L, P, false));
    EXPECT_FALSE(paper::LiteralSMap(c.g, c.L, paper::only(Defect::StrictLightSide)).IsShadowed(P));
    EXPECT_TRUE(paper::LiteralSMap(c.g, c.L, paper::all_fixed()).IsShadowed(P));
    EXPECT_EQ(first_literal_mismatch(c, paper::all_fixed()), -1);
    std::string where;
    EXPECT_EQ(engine_mismatches(c, &where), 0) << where;
}

// (d) IsShadowed skips T0 when its element is White. An element is Black when some ray of
// its beam has a local maximum of q there, judged against the neighbours on lines v - 1 and
// v + 1; but for P off the grid lines, the sample on line v + 1 is not on P's ray (P is
// between the lines), so T0 can be the only hit of P's ray while its element is White.
// Never so for grid points (T0 is P itself). Queries: points off the grid lines, at or above
// the four grid points around them (not buried under the terrain).
TEST(PaperDefects, D_SkippedWhiteT0) {
    SearchSpace sp = dyadic_space();
    sp.non_grid_queries = 400;
    sp.above_surface = true;
    check_defect(Defect::SkipWhiteT0, find_counterexample(Defect::SkipWhiteT0, sp, kMaxSeeds));
}

// The (d) case by hand: Lu = 0.5, s = 1, P = (2, 1.5, 7) on the flat surface of the cells
// (2..3, 1..2), all at height 7. T0 is on line 1 at u = 1.75, between the cells 10 and 7:
// h' = 7.75 > w' = 7.5, so P is in shadow, and its other sample (line 0, u = 1.25: h' = 8.25,
// w' = 8.5) is not higher. T0's element (segment [1.5, 2.5] of line 1) is White: where its
// P-side condition holds (u < 5/3, h1 > h2 + s, line 2 is flat at 7), the light side fails
// (line 0 falls steeply from 11 to 0 between u = 1 and 2, so h1 < h0 - s), and on the rest of
// the segment h1 <= h2 + s. Skipping it, the paper finds nothing.
TEST(PaperDefects, D_SkippedWhiteT0ByHand) {
    Case c;
    c.g = make_grid(4, 3, {11, 11, 0, 0,  //
                           10, 10, 7, 7,  //
                           7, 7, 7, 7});
    c.L = {0.5, 1.0};
    const QueryPoint P{2.0, 1.5, 7.0};
    c.queries = grid_queries(c.g);
    c.queries.push_back({P, false});
    ASSERT_TRUE(core::brute_is_shadowed(c.g, c.L, P, false));
    const paper::LiteralSMap skipping(c.g, c.L, paper::only(Defect::SkipWhiteT0));
    EXPECT_FALSE(skipping.black(/*u=*/1, /*v=*/1));  // T0's texel: beam floor(2 - 0.75) = 1
    EXPECT_FALSE(skipping.IsShadowed(P));
    EXPECT_TRUE(paper::LiteralSMap(c.g, c.L, paper::all_fixed()).IsShadowed(P));
    EXPECT_EQ(first_literal_mismatch(c, paper::all_fixed()), -1);
    std::string where;
    EXPECT_EQ(engine_mismatches(c, &where), 0) << where;
}

// (e) GetPoint's second branch mix(C, B, u - Bu) extrapolates backward (at u = Cu it returns
// 2C - B instead of C; at u = Bu, C instead of B), so HasSilhouette tests wrong heights, here
// fed to the otherwise exact test of every piece. Queries: grid points.
TEST(PaperDefects, E_GetPointMixesFromB) {
    SearchSpace sp = dyadic_space();
    sp.interior_maximum = true;
    check_defect(Defect::GetPointBug, find_counterexample(Defect::GetPointBug, sp, kMaxSeeds));
}

// (f) In Pass1, lookupA = a + (lookupV - v) * Lu and GetU(lookupA, lookupV) = lookupA -
// fract(Lu * lookupV) is an integer in exact arithmetic; in floating point it rounds to just
// below it on many lookups for Lu that are not dyadic, floor() then picks the neighbouring
// beam's texel, and NextV follows the wrong beam past a Black line. Dyadic Lu are exact, so
// this needs Lu like 0.1 or 0.3. Queries: grid points.
TEST(PaperDefects, F_FloatTexelMapping) {
    SearchSpace sp = dyadic_space();
    sp.Lu = {0.1, 0.2, 0.3, 0.6, 0.7, 0.9};
    sp.interior_maximum = true;
    check_defect(Defect::FloatTexelMapping, find_counterexample(Defect::FloatTexelMapping, sp, kMaxSeeds));
}

// Control for the tests above: with every defect fixed, the literal algorithm is exact where
// its arithmetic is exact (dyadic lights, integer heights), nodata and points off the grid
// included; and the paper as written is wrong on many of the same maps.
TEST(PaperDefects, LiteralWithEveryDefectFixedIsExact) {
    int wrong_fixed = 0, wrong_as_written = 0;
    std::string first;
    const int maps = 6000;
    for (int seed = 0; seed < maps; ++seed) {
        Rng rng{std::uint64_t(seed) * 7919 + 3};
        const int W = rng.between(2, 10), N = rng.between(2, 10);
        std::vector<float> h(std::size_t(W) * N);
        for (float& x : h) x = rng.below(12) == 0 ? kNoData : float(rng.between(0, 5));
        Case c;
        c.g = make_grid(W, N, std::move(h));
        c.L.Lu = rng.pick(kDyadicLu);
        c.L.s = rng.below(5) == 0 ? 0.0 : rng.pick(kDyadicS);
        c.queries = grid_queries(c.g);
        for (int k = 0; k < 30; ++k) {
            const double u = rng.between(-4, 8 * (W - 1) + 4) / 8.0, v = rng.between(-4, 8 * (N - 1) + 4) / 8.0;
            c.queries.push_back({{u, v, rng.between(-8, 56) / 8.0}, false});
        }
        const int q = first_literal_mismatch(c, paper::all_fixed());
        if (q >= 0 && wrong_fixed++ == 0) first = describe(c.g, c.L) + " " + describe(c.queries[std::size_t(q)].P);
        if (first_literal_mismatch(c, paper::as_written()) >= 0) ++wrong_as_written;
    }
    EXPECT_EQ(wrong_fixed, 0) << first;
    EXPECT_GT(wrong_as_written, 0);
    std::cout << "[literal] paper as written wrong on " << wrong_as_written << " of " << maps << " maps\n";
}

// Our engine against the reference on tiny random maps: ties everywhere (integer heights
// 0..5), nodata, Lu in [0, 1] with 0, 0.5 and 1 exactly, s with 0, 1 and tiny values; every
// grid point at its height and 1e-3 above, and random points off the grid.
TEST(PaperDefects, EngineExactOnTinyRandomMaps) {
    const int maps = 5000;
    std::size_t queries = 0;
    int bad_maps = 0;
    std::string first;
    for (int seed = 0; seed < maps; ++seed) {
        Rng rng{0x5eed0000ull + std::uint64_t(seed)};
        const int W = rng.between(2, 12), N = rng.between(2, 12);
        const int nodata_per_64 = rng.pick(std::vector<int>{0, 0, 2, 6, 16});
        std::vector<float> h(std::size_t(W) * N);
        for (float& x : h) x = rng.below(64) < nodata_per_64 ? kNoData : float(rng.between(0, 5));
        Case c;
        c.g = make_grid(W, N, std::move(h));
        switch (rng.below(10)) {
            case 0: c.L.Lu = 0.0; break;
            case 1: c.L.Lu = 0.5; break;
            case 2: c.L.Lu = 1.0; break;
            case 3: c.L.Lu = rng.between(1, 7) / 8.0; break;
            case 4: c.L.Lu = rng.pick(std::vector<double>{0.1, 0.2, 0.3, 0.7, 0.9, 1.0 / 3.0, 2.0 / 3.0}); break;
            case 5: c.L.Lu = rng.pick(std::vector<double>{1e-12, 1e-6, 1.0 - 1e-12, 1.0 - 1e-6, 0.5 + 1e-12}); break;
            default: c.L.Lu = rng.uniform(); break;
        }
        switch (rng.below(8)) {
            case 0: c.L.s = 0.0; break;
            case 1: c.L.s = 1.0; break;
            case 2: c.L.s = rng.pick(std::vector<double>{1e-300, 1e-15, 1e-12, 1e-9, 1e-6}); break;
            case 3: c.L.s = rng.between(1, 12) / 4.0; break;
            case 4: c.L.s = 5.0 * rng.uniform(); break;
            default: c.L.s = rng.uniform(); break;
        }
        for (int v = 0; v < N; ++v)
            for (int u = 0; u < W; ++u) {
                const double z = c.g.row(v)[u];
                if (std::isnan(z)) continue;
                c.queries.push_back({{double(u), double(v), z}, true});
                c.queries.push_back({{double(u), double(v), z + 1e-3}, true});
                c.queries.push_back({{double(u), double(v), z + 1e-3}, false});
            }
        for (int k = 0; k < 40; ++k) {
            QueryPoint P{-0.5 + (W + 0.0) * rng.uniform(), -0.5 + (N + 0.0) * rng.uniform(), -1.0 + 8.0 * rng.uniform()};
            if (k % 4 == 1) P.u = std::floor(P.u);          // on a column
            if (k % 4 == 2) P.w = std::round(P.w);          // at an integer height (ties)
            if (k % 8 == 3) P.v = std::floor(P.v) + 0.5;    // half-way between lines
            c.queries.push_back({P, false});
        }
        queries += c.queries.size();
        std::string where;
        if (engine_mismatches(c, &where) > 0 && bad_maps++ == 0) first = where;
    }
    EXPECT_EQ(bad_maps, 0) << "first mismatch: " << first;
    std::cout << "[engine] " << maps << " maps, " << queries << " queries x " << std::size(kEngineVariants)
              << " engine variants\n";
}

}  // namespace
}  // namespace hillshadow::test
