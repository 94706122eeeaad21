// A test-only, literal transcription of the SMap algorithm of Sakalauskas, "Hybrid Terrain
// Shadow Ray Casting" (WSCG), sections 3-8, with one switch per defect so that each defect can
// be turned on or off independently (see core/smap.hpp for the list and our exact engine).
//
// Frame. Everything is in our canonical frame (core/ray.hpp): the ray from P toward the light
// visits the lines v' = floor(P.v), floor(P.v) - 1, ... at u' = P.u - Lu * (P.v - v') and
// w' = P.w + s * (P.v - v'). The paper's brute force walks T = T - L with L = (Lu, 1, Lw), so
// our ray is the paper's with L = (Lu, 1, -s): the paper's Lw is our -s (the light travels
// downward toward +v; the trace point rises s per step toward the light).
//
// Silhouette test. HasSilhouette reads p0 on line v - 1 (the light side, u - Lu), p1 on line v
// and p2 on line v + 1 (the P side, u + Lu) and calls IsSilhouette(p0, p1, p2):
//     h1 > h0 + Lw  and  h1 > h2 - Lw,   i.e.   h1 > h0 - s  and  h1 > h2 + s.
// With q(v') = h' + s * v' this is q(v) > q(v-1) and q(v) > q(v+1): a strict local maximum of
// q along the ray, which is what the paper means (the light grazes T and passes above both
// neighbours). That is the paper's test, not a strawman; only its strictness toward the light
// (defect c) is wrong. (Eq. 1 names the neighbours T^(i-1) and T^(i+1) without saying which
// lies toward the light; the section 5 pseudo-code does. Relaxing either side would cure the
// plateaus; like our engine, the fix here relaxes the light side.)
//
// Modelling choices (none of them is one of the defects):
//  * The trace points of IsShadowed are computed in closed form with core::sample_position()
//    and core::ray_height(), and their heights with core::sample_height(): the paper's
//    incremental T = T - L * (NextV - Tv) is the same point in exact arithmetic, and using the
//    reference's expressions makes every sample bit-identical to the brute force's.
//  * NextV is built by the paper's logarithmic Pass1 (section 6, "Step-n", DIST = 1, 2, 4, ...)
//    with the section 8 texel lookup (lookupA = a + (lookupV - v) * Lu, GetU, then floor).
//    Pass0 sets every NextV to "unknown" (section 6: "Step-n is generic ... if we set
//    SMap[v].NextV to unknown in color detection phase"), Black texels included; an
//    "unknown" NextV ends the scan (no Black line below): lit.
//  * A texel index is the floor of the float GetU() returns (a texture fetch at that u).
//  * The paper has no nodata. With the edge fix on, nodata (NaN) is handled as our engine
//    handles it: a position touching a nodata cell is no sample (-inf). The defect tests use
//    maps without nodata.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/ray.hpp"

namespace hillshadow::test::paper {

/// One switch per defect of the paper as written; true = the defect is present.
struct Defects {
    /// (a) HasSilhouette reads height[] outside the map as if clamped to the edge (fix: a
    ///     neighbour position outside the map, or a line v - 1 < 0 / v + 1 > N - 1, is -inf, so
    ///     the last in-map sample of every ray can be a silhouette; own positions outside the
    ///     map are not samples).
    bool clamp_edges = true;
    /// (b) Only the 5 positions a, b, C1u, C0u + Lu, C2u - Lu are tested (fix: the two linear
    ///     conditions are solved exactly on every linear piece of the segment).
    bool five_points = true;
    /// (c) IsSilhouette is strict toward the light, h1 > h0 + Lw (fix: h1 >= h0 + Lw).
    bool strict_light_side = true;
    /// (d) IsShadowed skips T0 when its element is White (fix: always test T0).
    bool skip_white_t0 = true;
    /// (e) GetPoint returns mix(C, B, u - Bu) for u >= Cu (fix: mix(C, B, u - Cu)).
    bool getpoint_bug = true;
    /// (f) A NextV lookup (Pass1 and IsShadowed) finds its texel as floor(GetU(a, v)) =
    ///     floor(a - fract(Lu * v)) of a float (fix: integer beam index b + floor(Lu * v)).
    bool float_texel_mapping = true;
};

enum class Defect { ClampEdges, FivePoints, StrictLightSide, SkipWhiteT0, GetPointBug, FloatTexelMapping };

inline Defects as_written() { return Defects{}; }
inline Defects all_fixed() { return Defects{false, false, false, false, false, false}; }

/// Every defect fixed except `d`.
inline Defects only(Defect d) {
    Defects x = all_fixed();
    switch (d) {
        case Defect::ClampEdges: x.clamp_edges = true; break;
        case Defect::FivePoints: x.five_points = true; break;
        case Defect::StrictLightSide: x.strict_light_side = true; break;
        case Defect::SkipWhiteT0: x.skip_white_t0 = true; break;
        case Defect::GetPointBug: x.getpoint_bug = true; break;
        case Defect::FloatTexelMapping: x.float_texel_mapping = true; break;
    }
    return x;
}

inline const char* name(Defect d) {
    switch (d) {
        case Defect::ClampEdges: return "clamp_edges";
        case Defect::FivePoints: return "five_points";
        case Defect::StrictLightSide: return "strict_light_side";
        case Defect::SkipWhiteT0: return "skip_white_t0";
        case Defect::GetPointBug: return "getpoint_bug";
        case Defect::FloatTexelMapping: return "float_texel_mapping";
    }
    return "?";
}

/// The paper's SMap texture: (W + 3) x N texels, texel column u in [-2, W] of line v holding
/// the cross-section ab = [u + fract(Lu*v), u + 1 + fract(Lu*v)] (eq. 2).
class LiteralSMap {
public:
    static constexpr int kUnknown = -1;

    LiteralSMap(const core::CanonicalGrid& g, const core::RayLight& light, const Defects& defects)
        : g_(g), W_(g.W), N_(g.N), Lu_(light.Lu), Lw_(-light.s), light_(light), d_(defects) {
        cols_ = W_ + 3;
        colour_.assign(std::size_t(cols_) * N_, 0);
        next_.assign(std::size_t(cols_) * N_, kUnknown);
        for (int v = 0; v < N_; ++v)
            for (int u = kMinU; u < kMinU + cols_; ++u) Pass0(u, v);
        for (int dist = 1; dist < N_; dist *= 2)
            for (int v = 0; v < N_; ++v)
                for (int u = kMinU; u < kMinU + cols_; ++u) Pass1stepN(u, v, dist);
    }

    bool black(int u, int v) const { return stored(u, v) && colour_[index(u, v)] != 0; }
    int next_v(int u, int v) const { return stored(u, v) ? next_[index(u, v)] : kUnknown; }

    /// Section 8, IsShadowed(P), for any point P.
    bool IsShadowed(const core::QueryPoint& P) const {
        const double v0 = std::floor(P.v);  // d0 = fract(P.v); T = P - L * d0
        // A first trace point off the map ends the ray (the reference's definition of lit).
        if (!(v0 >= 0.0 && v0 <= double(N_ - 1))) return false;
        int Tv = int(v0);
        core::SamplePos Tu = core::sample_position(P, light_, Tv);
        if (!core::inside_row(Tu, W_)) return false;
        // The integer beam of P's ray (the fix of defect f).
        const int beam = int(std::floor(P.u - Lu_ * P.v));
        auto lookup_u = [&](const core::SamplePos& tu, int tv) {
            return d_.float_texel_mapping ? int(std::floor(GetU(tu.value(), tv))) : beam + floor_luv(tv);
        };
        int lookupU = lookup_u(Tu, Tv);
        if (!black(lookupU, Tv) && d_.skip_white_t0) {
            Tv = next_v(lookupU, Tv);  // advance to next black V without testing T0
        } else {
            if (sample_above(P, Tv, Tu)) return true;
            Tv = next_v(lookupU, Tv);
        }
        while (Tv != kUnknown) {
            Tu = core::sample_position(P, light_, Tv);
            if (!core::inside_row(Tu, W_)) return false;
            if (sample_above(P, Tv, Tu)) return true;
            lookupU = lookup_u(Tu, Tv);
            Tv = next_v(lookupU, Tv);
        }
        return false;
    }

private:
    static constexpr int kMinU = -2;
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    static double fract(double x) { return x - std::floor(x); }
    int floor_luv(int v) const { return int(std::floor(Lu_ * double(v))); }

    bool stored(int u, int v) const { return v >= 0 && v < N_ && u >= kMinU && u < kMinU + cols_; }
    std::size_t index(int u, int v) const { return std::size_t(v) * cols_ + std::size_t(u - kMinU); }

    // Section 8 helpers.
    double GetA(int u, int v) const { return double(u) + fract(Lu_ * double(v)); }
    double GetU(double a, int v) const { return a - fract(Lu_ * double(v)); }

    bool sample_above(const core::QueryPoint& P, int Tv, const core::SamplePos& Tu) const {
        const double h = core::sample_height(g_.row(Tv), Tu);  // NaN > w is false
        return h > core::ray_height(P, light_, Tv);
    }

    /// height[i, v] with the index clamped to the map (how the paper reads off-map cells).
    double cell(int v, double i) const {
        const int vv = std::clamp(v, 0, N_ - 1);
        const double ii = std::clamp(i, 0.0, double(W_ - 1));
        return g_.row(vv)[std::size_t(ii)];
    }

    static double mix(double x, double y, double t) { return t == 0.0 ? x : x + t * (y - x); }

    /// Section 5, GetPoint(A, B, C, u) for the three points read from line v at floor(a_line).
    double GetPoint(int v, double a_line, double u) const {
        const double Au = std::floor(a_line), Cu = Au + 1.0, Bu = Au + 2.0;
        const double A = cell(v, Au), C = cell(v, Cu), B = cell(v, Bu);
        if (u < Cu) return mix(A, C, u - Au);
        return mix(C, B, d_.getpoint_bug ? u - Bu : u - Cu);
    }

    /// The height HasSilhouette uses at position u of line v (segment starting at a_line).
    double height_at(int v, double a_line, double u) const {
        if (!d_.clamp_edges && (v < 0 || v > N_ - 1 || !(u >= 0.0 && u <= double(W_ - 1)))) return -kInf;
        const double h = GetPoint(v, a_line, u);
        if (!d_.clamp_edges && std::isnan(h)) return -kInf;
        return h;
    }

    /// Section 3, IsSilhouette(h0, h1, h2) with p0 on the light side.
    bool IsSilhouette(double h0, double h1, double h2) const {
        const bool light_side = d_.strict_light_side ? h1 > h0 + Lw_ : h1 >= h0 + Lw_;
        return light_side && h1 > h2 - Lw_;
    }

    bool silhouette_at(int v, double a, double U) const {
        const double p0 = height_at(v - 1, a - Lu_, U - Lu_);
        const double p1 = height_at(v, a, U);
        const double p2 = height_at(v + 1, a + Lu_, U + Lu_);
        return IsSilhouette(p0, p1, p2);
    }

    /// Section 5, HasSilhouette(u, v) for the cross-section starting at a = u on line v.
    bool HasSilhouette(double a, int v) const {
        if (d_.five_points) {
            const double a1 = a, b1 = a1 + 1.0, C1u = std::floor(a1) + 1.0;
            const double a0 = a - Lu_, C0u = std::floor(a0) + 1.0;
            const double a2 = a + Lu_, C2u = std::floor(a2) + 1.0;
            for (double U : {a1, b1, C1u, C0u + Lu_, C2u - Lu_})
                if (silhouette_at(v, a, U)) return true;
            return false;
        }
        return exact_silhouette(a, v);
    }

    /// The fix of defect (b): with A = h1 - (h0 + Lw) and B = h1 - (h2 - Lw), is there a u in
    /// the segment with A > 0 (>= 0 with the fix of defect c) and B > 0? A and B are linear
    /// between the kinks of the three lines (where u, u - Lu or u + Lu is an integer), so test
    /// every kink and segment end, then solve the two linear conditions inside every piece.
    bool exact_silhouette(double a, int v) const {
        double lo = a, hi = a + 1.0;
        if (!d_.clamp_edges) {  // positions outside the map are no samples
            lo = std::max(lo, 0.0);
            hi = std::min(hi, double(W_ - 1));
            if (lo > hi) return false;
        }
        std::vector<double> cuts = {lo, hi};
        for (double k = std::floor(lo) - 2.0; k <= std::ceil(hi) + 2.0; k += 1.0)
            for (double c : {k, k + Lu_, k - Lu_})
                if (c > lo && c < hi) cuts.push_back(c);
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        for (double c : cuts)
            if (silhouette_at(v, a, c)) return true;
        const bool strictA = d_.strict_light_side;
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            const double x = cuts[k], y = cuts[k + 1], m = 0.5 * (x + y);
            auto h = [&](int line, double u) { return height_at(v + line, a + line * Lu_, u + line * Lu_); };
            auto off = [](double value) { return std::isnan(value) || value == -kInf; };
            if (off(h(0, m))) continue;  // no sample inside this piece
            const bool light_off = off(h(-1, m)), p_off = off(h(1, m));
            const double A0 = light_off ? kInf : h(0, x) - (h(-1, x) + Lw_);
            const double A1 = light_off ? kInf : h(0, y) - (h(-1, y) + Lw_);
            const double B0 = p_off ? kInf : h(0, x) - (h(1, x) - Lw_);
            const double B1 = p_off ? kInf : h(0, y) - (h(1, y) - Lw_);
            if (piece_feasible(A0, A1, strictA, B0, B1)) return true;
        }
        return false;
    }

    /// Is there a t in [0, 1] with A(t) > 0 (>= 0 when !strictA) and B(t) > 0, for A, B
    /// linear with the given end values (+inf: the condition holds everywhere)? Exact for
    /// values whose products are exact (small dyadic numbers).
    static bool piece_feasible(double A0, double A1, bool strictA, double B0, double B1) {
        auto okA = [&](double x) { return strictA ? x > 0.0 : x >= 0.0; };
        if (A0 == kInf && B0 == kInf) return true;
        if (A0 == kInf) return B0 > 0.0 || B1 > 0.0;
        if (B0 == kInf) return okA(A0) || okA(A1);
        if ((okA(A0) && B0 > 0.0) || (okA(A1) && B1 > 0.0)) return true;
        // A holds near one end only and B near the other: the two feasible intervals overlap
        // iff the roots are in the right order, i.e. the sign of A0 * B1 - A1 * B0.
        if (!okA(A0) && okA(A1) && B0 > 0.0 && !(B1 > 0.0)) return A0 * B1 < A1 * B0;
        if (okA(A0) && !okA(A1) && !(B0 > 0.0) && B1 > 0.0) return A0 * B1 > A1 * B0;
        return false;
    }

    /// Section 8, Pass0(u, v).
    void Pass0(int u, int v) {
        const double a = GetA(u, v);
        colour_[index(u, v)] = HasSilhouette(a, v) ? 1 : 0;
        next_[index(u, v)] = kUnknown;
    }

    /// Section 8, Pass1stepN(u, v, DIST) in the binary form of section 6 (Step-n).
    void Pass1stepN(int u, int v, int dist) {
        if ((v / dist) % 2 != 1) return;
        if (next_[index(u, v)] != kUnknown) return;
        const int lookupV = v - (v % dist) - 1;
        int lookupU;
        if (d_.float_texel_mapping) {
            const double a = GetA(u, v);
            const double lookupA = a + double(lookupV - v) * Lu_;
            lookupU = int(std::floor(GetU(lookupA, lookupV)));
        } else {
            lookupU = u - floor_luv(v) + floor_luv(lookupV);  // same beam, integers only
        }
        next_[index(u, v)] = black(lookupU, lookupV) ? lookupV : next_v(lookupU, lookupV);
    }

    const core::CanonicalGrid& g_;
    int W_, N_;
    double Lu_, Lw_;  ///< Lw = -s: see the top of this file
    core::RayLight light_;
    Defects d_;
    int cols_ = 0;
    std::vector<std::uint8_t> colour_;
    std::vector<int> next_;
};

}  // namespace hillshadow::test::paper
