// Pass1 of the SMap (Sakalauskas, "Hybrid Terrain Shadow Ray Casting", section 6 "Finding
// black V" and section 9 "Choosing better NextV values"); see core/smap.hpp.
#include <algorithm>
#include <limits>
#include <vector>

#include "core/smap.hpp"

namespace hillshadow::core {

namespace {

/// A Black line of one beam and the highest q a sample on it can have.
struct BlackLine {
    int v;
    double q_hi;
};

/// Black lines below the current one, farthest first, with strictly decreasing q_hi: a line
/// with a nearer line at least as high above it can never be a link target (section 9:
/// "NextV value is overwritten when another silhouette that completely shadows [it] is found").
class BlackLineStack {
public:
    void push(const BlackLine& line) {
        while (!lines_.empty() && lines_.back().q_hi <= line.q_hi) lines_.pop_back();
        lines_.push_back(line);
    }
    /// The nearest line with q_hi > threshold, or kNoLine.
    int nearest_above(double threshold) const {
        if (lines_.empty()) return kNoLine;
        if (lines_.back().q_hi > threshold) return lines_.back().v;  // the common case
        const auto end = std::partition_point(lines_.begin(), lines_.end(),
                                              [&](const BlackLine& l) { return l.q_hi > threshold; });
        return end == lines_.begin() ? kNoLine : std::prev(end)->v;
    }

private:
    std::vector<BlackLine> lines_;
};

}  // namespace

void build_links_for_beams(const CanonicalGrid& g, SMap& smap, int beam_begin, int beam_end, int line_end,
                           int line_begin) {
    const SMapGeometry& geo = smap.geo;
    const double slack = 2.0 * geo.delta;
    const bool improved = smap.kind == LinkKind::Improved;
    constexpr double kNoBound = -std::numeric_limits<double>::infinity();  // plain links
    std::vector<BlackLineStack> stacks(std::size_t(beam_end - beam_begin));
    // The highest q_hi of each stack (its bottom's: q_hi decreases up the stack), -inf when
    // empty. nearest_above finds no line exactly when this is <= the threshold, which is
    // what ~90% of the elements of a fBm DEM get (the stacks hold ~1 line): that answer comes
    // from this flat array, without reading the stack.
    std::vector<double> highest(stacks.size(), -std::numeric_limits<double>::infinity());
    std::vector<ElementInfo> infos(stacks.size());  // one line of the beams, kMaxBlock at a time
    // Lines in increasing v: every line's links point to lines already swept.
    const int lines = line_end < 0 ? geo.N : std::min(line_end, geo.N);
    for (int v = std::max(line_begin, 0); v < lines; ++v) {
        // The beams of this block stored on line v form one run.
        const int first = std::max(beam_begin, -geo.floor_luv[v] - kColumnOffset);
        const int last = std::min(beam_end, geo.stride - geo.floor_luv[v] - kColumnOffset);
        for (int begin = first; begin < last; begin += kMaxBlock)
            classify_block(g, geo, v, begin, std::min(last, begin + kMaxBlock), infos.data() + (begin - first));
        if (first >= last) continue;
        // This line's links of the block are contiguous: written through one pointer (which
        // also tells the compiler that the stores cannot change geo's tables).
        Link* const out = smap.next.data() + geo.index(first, v);
        BlackLineStack* const line_stacks = stacks.data() + (first - beam_begin);
        double* const line_highest = highest.data() + (first - beam_begin);
        for (int i = 0; i < last - first; ++i) {
            const ElementInfo& info = infos[i];
            const double threshold = improved ? info.q_lo - slack : kNoBound;
            out[i] = line_highest[i] > threshold ? link_to(v, line_stacks[i].nearest_above(threshold)) : kNoLink;
            if (info.black) {
                line_stacks[i].push({v, info.q_hi});
                line_highest[i] = std::max(line_highest[i], info.q_hi);
            }
        }
    }
}

void doubling_step_line(const SMapGeometry& geo, const std::uint8_t* colour, int dist, int v, Link* next) {
    if ((v / dist) % 2 != 1) return;
    const int lookup_v = v - (v % dist) - 1;
    const std::size_t row = std::size_t(v) * geo.stride;
    const std::size_t lookup_row = std::size_t(lookup_v) * geo.stride;
    for (int t = 0; t < geo.stride; ++t) {
        if (next[row + t] != kNoLink) continue;
        // Same beam on the lookup line, by integer arithmetic (defect (f)).
        const int lt = t - geo.floor_luv[v] + geo.floor_luv[lookup_v];
        if (lt < 0 || lt >= geo.stride) continue;
        // The lookup line's own link may be a relay; naming that relay is as exact (smap.hpp).
        next[row + t] = link_to(v, colour[lookup_row + lt] ? lookup_v : linked_line(lookup_v, next[lookup_row + lt]));
    }
}

}  // namespace hillshadow::core
