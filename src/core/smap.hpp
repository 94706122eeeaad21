// The SMap of Sakalauskas, "Hybrid Terrain Shadow Ray Casting" (WSCG), sections 4-9, made exact.
//
// Beams. In the canonical frame a ray from P keeps c = u' - Lu * v' constant along its path.
// Beam b holds the rays with floor(c) = b; its cross-section on line v is the unit segment
// [b + Lu*v, b + 1 + Lu*v) (the paper's segment ab, eq. 2). SMap element (b, v) is stored at
// row v, column b + floor(Lu*v) + kColumnOffset: an *integer* beam index is carried along the
// ray and mapped to a texel with integers only (the paper's floor(a - fract(Lu*v)) of a float
// picked the wrong texel on 8-15 % of lookups: defect (f)).
//
// Colour (Pass0, section 5). Write q(v') = h' + s*v' for the samples of one ray; P is in shadow
// iff max q > P.w + s*P.v. Take the maximum nearest to P: it is the last sample of the ray
// (its light-side neighbour is off the map, so counts as -inf: defect (a)), or T0, or a sample
// with q(v') >= q(v'-1) (non-strict toward the light: defect (c), plateaus of h - w) and
// q(v') > q(v'+1). Element (b, v) is Black when some ray of the beam can have such a local
// maximum on line v. The paper tests 5 positions of the segment; a silhouette can lie strictly
// inside a linear piece (defect (b)), so we split the segment at every kink of the three
// interpolated lines v-1, v, v+1 and solve the two linear conditions on each piece exactly.
// Conservatism ("Black when in doubt"): the segment is widened by kEpsilonU on both sides,
// the conditions are relaxed by delta (see below), and elements at the map edge or touching
// nodata are Black. Black is always safe; White must be certain.
//
// Why a tolerance is needed and is enough: the brute force's arithmetic rounds. If it finds a
// hit at a sample that is not a local maximum in exact arithmetic, climbing from that sample
// to larger q by steps of more than delta ends at a delta-local maximum whose q exceeds the
// hit's by more than delta, hence is also a brute-force hit (rounding errors are < delta/2).
// So some delta-local maximum is always among the brute force's hits, and it is Black.
//
// NextV (Pass1, section 6, with the "better NextV values" of section 9). element.next names
// the line the query visits after line v, or none. Plain links (the paper's): the nearest Black line
// v'' < v of the beam. Improved links: the nearest Black line whose highest possible sample,
// q_hi(v'') = max height on its segment + s*v'', exceeds q_lo(v) - 2 delta, where
// q_lo(v) = min height on element (b, v) + s*v. A ray that has passed line v without a hit
// (or starts on it at the terrain) has P.w + s*P.v >= q_lo(v), so a line with a lower q_hi
// cannot shadow it. Elements touching nodata get q_lo = -inf (nothing is known of a ray that
// passed a nodata sample), so their links are plain.
//
// Links of two bytes (the paper's NextV texture holds a line index). A link stores the
// distance v - v'' back to the line it names, 0 meaning none: the 2048^2 SMap is 8 MB instead
// of 16, which the query's chase and the first touch of fresh pages pay for (mask at 8192^2,
// sun off the grid diagonal: 2.12 -> 1.57 s on a 2-core Xeon). A target farther than
// kMaxLinkDistance lines is reached through a relay: the link names the line v - 65535, whose
// own link goes on. Visiting a line that is not the target is always exact: the query tests
// that line's sample, which is a real sample of the ray (a hit there is a brute-force hit),
// and a ray that passes it without a hit satisfies the premise of that element's own
// improved link (above); between the relay and v there is no line the original link would
// have visited, and the relay's element is stored, since its beam's segment lies between
// those of the target and of v, which are both stored.
//
// Speed without a changed bit. Pass0's cut loop runs four beams at a time in vectors (and in
// an AVX2 build where the CPU has it): per lane the same IEEE operations, no fused
// multiply-add (-ffp-contract=off), so the colours and bounds are those of the scalar formula.
// It detects nodata by a sum that a NaN turns into NaN; on a grid whose maker counted no NaN
// (CanonicalGrid::may_have_nodata false) that sum could only be a number, so it is skipped.
// The query of grid points (smap_query_row) reads the sample offsets ceil(Lu*k) and weights
// from per-light tables evaluated by sample_position's own expressions (smap_query.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/ray.hpp"

namespace hillshadow::core {

/// Segment widening in u (pixels): far above the rounding of u' (~1e-12 on 1e5-pixel maps).
inline constexpr double kEpsilonU = 1e-7;
/// Stored columns per line: b + floor(Lu*v) ranges over [-2, W-1]; one spare column each side.
inline constexpr int kColumnOffset = 3;
inline constexpr int kExtraColumns = 5;
/// A link of the SMap: how many lines back the query visits next (see above).
using Link = std::uint16_t;
/// "no further line can shadow": the query ends lit.
inline constexpr Link kNoLink = 0;
/// The farthest line a link can name; a target beyond it is reached through a relay.
inline constexpr int kMaxLinkDistance = 65535;
/// A line index that names no line (what Pass1's bookkeeping answers for kNoLink).
inline constexpr int kNoLine = -1;

/// The link of line v to line `target` (< v), or kNoLink for kNoLine: a relay (the line
/// kMaxLinkDistance back) when the target is farther than that.
inline Link link_to(int v, int target) {
    return target == kNoLine ? kNoLink : Link(v - target < kMaxLinkDistance ? v - target : kMaxLinkDistance);
}
/// The line that link `link` of line v names, or kNoLine.
inline int linked_line(int v, Link link) { return link == kNoLink ? kNoLine : v - int(link); }

/// Where the segments of one line's elements start and bend, the same for every beam: element
/// (b, v) covers u = b + Lu*v' + t on line v' in {v-1, v, v+1}, t in [-eps, 1+eps], and
/// b + Lu*v' = ib' + frac(Lu*v') with ib' = b + floor(Lu*v') an integer. So the kinks of the
/// three interpolated lines (where u crosses an integer) sit at the same t for every beam;
/// cut j gives, per line k, the cell (relative to ib') and the weight of the height there.
struct LinePlan {
    static constexpr int kMaxCuts = 8;
    int cuts = 0;
    std::array<double, kMaxCuts> t{};
    std::array<std::array<int, 3>, kMaxCuts> cell{};
    std::array<std::array<double, 3>, kMaxCuts> weight{};
    std::array<int, 3> first_cell{}, last_cell{};  ///< cells read, relative to ib' (incl. +1)
};

/// Per-light geometry shared by the passes and the queries.
struct SMapGeometry {
    int W = 0, N = 0;
    RayLight light;
    int stride = 0;              ///< elements per stored line
    std::vector<double> luv;     ///< Lu * v, as used for every segment of line v
    std::vector<int> floor_luv;  ///< floor(Lu * v)
    double delta = 0;            ///< value tolerance of the classification (vertical units)
    std::vector<LinePlan> plans;  ///< per line v (lines 1 .. N-2)
    /// The sample of a ray from a *grid point* k lines back, for k = 0 .. N-1: cell u - shift[k]
    /// with weight frac[k] (see smap_query_row).
    std::vector<std::int64_t> grid_shift;
    std::vector<double> grid_frac;

    std::size_t index(int beam, int v) const {
        return std::size_t(v) * std::size_t(stride) + std::size_t(beam + floor_luv[v] + kColumnOffset);
    }
    bool stored(int beam, int v) const {
        const int t = beam + floor_luv[v] + kColumnOffset;
        return t >= 0 && t < stride;
    }
    int min_beam() const { return -floor_luv[N - 1] - kColumnOffset; }
    int max_beam() const { return stride - 1 - kColumnOffset; }
};

/// reuse: a geometry whose vectors the new one takes over (their memory kept: a day's frames
/// make one per frame and sample, 0.8 MB of line plans each on 2048 lines).
SMapGeometry make_geometry(const CanonicalGrid& g, const RayLight& light, SMapGeometry&& reuse = {});

/// What Pass0 knows of one element.
struct ElementInfo {
    bool black = false;
    double q_hi = -std::numeric_limits<double>::infinity();  ///< upper bound of q on the segment
    double q_lo = -std::numeric_limits<double>::infinity();  ///< lower bound (-inf: nodata)
};

/// Pass0 for element (beam, v): exact, conservative colour and the q bounds.
ElementInfo classify_element(const CanonicalGrid& g, const SMapGeometry& geo, int beam, int v);

/// Pass0 for the elements of beams [beam_begin, beam_end) on line v at once (at most
/// kMaxBlock beams), into info[0 .. beam_end - beam_begin). Same results as classify_element.
inline constexpr int kMaxBlock = 64;
void classify_block(const CanonicalGrid& g, const SMapGeometry& geo, int v, int beam_begin, int beam_end,
                    ElementInfo* info);

/// classify_block's machine code: the AVX2 build where the CPU has AVX2 (Best, the default),
/// or the portable x86-64 one everywhere (Portable: for the tests that both give the same bits).
enum class Pass0Kernel { Best, Portable };
void set_pass0_kernel(Pass0Kernel kernel);
bool pass0_uses_avx2();

enum class LinkKind { Improved, Plain };

struct SMap {
    SMapGeometry geo;
    LinkKind kind = LinkKind::Improved;
    Buffer<Link> next;  ///< stride * N links, written whole by the pass that builds them
};

/// Pass0 + Pass1 for the beams [beam_begin, beam_end) in one sweep of v upward (toward P),
/// keeping per beam a stack of Black lines with decreasing q_hi (a line dominated by a nearer,
/// higher one is never the answer: the section 9 "overwrite" rule). Writes only those beams'
/// elements of smap.next, so disjoint beam ranges can run in parallel. line_end (default: N)
/// stops the sweep before that line: links point to lower lines only, so the links of lines
/// below it are complete. line_begin (default 0) starts it there: no link names a line before
/// it, which is exact for queries that no line before it can shadow (core/shadow_lines.hpp).
void build_links_for_beams(const CanonicalGrid& g, SMap& smap, int beam_begin, int beam_end, int line_end = -1,
                           int line_begin = 0);

/// The paper's Pass0 alone, for line v: colour of every stored element (1 = Black).
void classify_line(const CanonicalGrid& g, const SMapGeometry& geo, int v, std::uint8_t* colour);

/// One step of the paper's logarithmic Pass1 (section 6, "Step-n", DIST = dist) on line v:
/// plain links from the colours. Lines with (v / dist) odd are updated from the line
/// v - (v mod dist) - 1 of the same beam, whose link they take or which they take when Black.
/// Before the first step every link must be kNoLink ("unknown").
void doubling_step_line(const SMapGeometry& geo, const std::uint8_t* colour, int dist, int v, Link* next);

/// The query (section 8, IsShadowed) of any point P, visiting only the lines the links name.
/// Tests T0 = the sample on line floor(P.v) first (skipping it when it is White is wrong for
/// points off the grid: defect (d)). grid_point: P is a grid point at or above its cell's
/// height, whose T0 sample cannot be higher than P (it is skipped).
inline bool smap_is_shadowed(const SMap& m, const CanonicalGrid& g, const QueryPoint& P,
                             bool grid_point, std::size_t* samples = nullptr) {
    const SMapGeometry& geo = m.geo;
    const double v0 = std::floor(P.v);
    if (!(v0 >= 0.0 && v0 <= double(geo.N - 1))) return false;
    int line = int(v0);
    const SamplePos u0 = sample_position(P, geo.light, line);
    if (!inside_row(u0, geo.W)) return false;
    if (!grid_point) {
        if (samples) ++*samples;
        if (sample_height(g.row(line), u0) > ray_height(P, geo.light, line)) return true;
    }
    const int beam = int(std::floor(P.u - geo.light.Lu * P.v));
    for (;;) {
        line = linked_line(line, m.next[geo.index(beam, line)]);
        if (line == kNoLine) return false;
        const SamplePos u = sample_position(P, geo.light, line);
        if (!inside_row(u, geo.W)) return false;
        if (samples) ++*samples;
        if (sample_height(g.row(line), u) > ray_height(P, geo.light, line)) return true;
    }
}

/// smap_is_shadowed(grid_point = true) of the grid points (u, v) for u in [u_begin, u_end),
/// each at its cell's height + above_ground, into out[0 .. u_end - u_begin): kMaskShadow,
/// kMaskLit or (NaN height) kMaskNodata; samples, when given, counts the samples tested.
/// The same answers bit for bit, without the per-sample floor/ceil (see smap_query.cpp).
void smap_query_row(const SMap& m, const CanonicalGrid& g, int v, int u_begin, int u_end, double above_ground,
                    std::uint8_t* out, std::size_t* samples = nullptr);

}  // namespace hillshadow::core
