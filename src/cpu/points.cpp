// Shadows at arbitrary points (points.hpp): the reference ray cast per point, or the SMap of
// each light queried at the points.
#include "hillshadow/points.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

#include "core/canonical.hpp"
#include "core/extremes.hpp"
#include "core/ray.hpp"
#include "core/smap.hpp"
#include "cpu/cpu_backend.hpp"
#include "cpu/earth_beam.hpp"
#include "cpu/sky_sums.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/irradiance.hpp"
#include "sun/surface_normal.hpp"

namespace hillshadow {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What ray_is_shadowed's exits read, from one pass over a canonical grid: per line v the
/// highest valid cell of lines 0 .. v (every line a ray cast from line v or above still has to
/// cross once it has reached line v), and per block of kLines lines x kColumns columns the
/// highest valid cell of the block and of the column after it (which an interpolation from the
/// block's last column reads); -inf where there is none.
struct RayBounds {
    static constexpr int kLines = 32, kColumns = 32;
    Octant octant;                ///< of the grid they were made from
    std::vector<float> up_to;     ///< per line
    int columns = 0;              ///< blocks per block line
    std::vector<float> blocks;
    float block(int block_line, int block_column) const {
        return blocks[std::size_t(block_line) * std::size_t(columns) + std::size_t(block_column)];
    }
};

RayBounds ray_bounds(const core::CanonicalGrid& g, const Octant& octant) {
    constexpr float kNone = -std::numeric_limits<float>::infinity();
    const auto raise = [](float& m, float h) { m = h > m ? h : m; };  // NaN compares false
    RayBounds b;
    b.octant = octant;
    b.up_to.resize(std::size_t(g.N));
    b.columns = (g.W + RayBounds::kColumns - 1) / RayBounds::kColumns;
    const int lines = (g.N + RayBounds::kLines - 1) / RayBounds::kLines;
    b.blocks.assign(std::size_t(lines) * std::size_t(b.columns), kNone);
    // Each block line's blocks and each line's own highest cell in parallel (a block line is
    // one thread's), then the running maximum (a maximum is exact in any order).
#pragma omp parallel for schedule(static)
    for (int bv = 0; bv < lines; ++bv) {
        float* out = b.blocks.data() + std::size_t(bv) * std::size_t(b.columns);
        for (int v = bv * RayBounds::kLines; v < std::min(g.N, (bv + 1) * RayBounds::kLines); ++v) {
            const float* row = g.row(v);
            float highest = kNone;
            for (int c = 0; c < b.columns; ++c) {  // a block's columns at once, on vectors
                const int first = c * RayBounds::kColumns;
                const float m = core::highest_valid(row + first, std::size_t(std::min(RayBounds::kColumns, g.W - first)));
                raise(highest, m);
                raise(out[c], m);
                if (c > 0) raise(out[c - 1], row[first]);  // the column after the last block's
            }
            b.up_to[std::size_t(v)] = highest;
        }
    }
    float running = kNone;
    for (float& m : b.up_to) raise(running, m), m = running;
    return b;
}

/// core::brute_is_shadowed(early_exit = true) with tighter exits, the same answer from the
/// same samples up to where it stops. An interpolated height never exceeds the larger of its
/// two cells (core/ray.hpp), and the ray only rises toward the light, so:
///  * once the ray is at or above the highest cell of every line left toward the light, no
///    later sample can be higher: lit;
///  * while it is at or above the highest cell of the blocks that its samples on the lines
///    left in the current block of lines read (their cells only decrease toward the light, from
///    this line's to the block's last line's), none of those samples can be higher: they are
///    skipped. Leaving the map inside the skipped lines ends the cast at the next line, as it
///    would have at the first sample outside.
bool ray_is_shadowed(const core::CanonicalGrid& g, const core::RayLight& L, const core::QueryPoint& P,
                     const RayBounds& bounds) {
    const double v0 = std::floor(P.v);
    if (!(v0 <= double(g.N - 1))) return false;  // the first sample is already off the map
    const std::int64_t last_cell = std::int64_t(g.W) - 1;
    for (int vs = int(v0); vs >= 0; --vs) {
        const core::SamplePos u = core::sample_position(P, L, vs);
        if (!core::inside_row(u, g.W)) return false;
        const double w = core::ray_height(P, L, vs);
        if (w >= double(bounds.up_to[std::size_t(vs)])) return false;
        const int block_first = vs - vs % RayBounds::kLines;
        if (vs > block_first) {
            const core::SamplePos end = core::sample_position(P, L, block_first);
            const std::int64_t lo = std::clamp<std::int64_t>(end.cell, 0, last_cell);
            const std::int64_t hi = std::clamp<std::int64_t>(u.cell + 1, 0, last_cell);
            float top = -std::numeric_limits<float>::infinity();
            for (std::int64_t c = lo / RayBounds::kColumns; c <= hi / RayBounds::kColumns; ++c)
                top = std::max(top, bounds.block(vs / RayBounds::kLines, int(c)));
            if (w >= double(top)) {
                vs = block_first;  // lines vs .. block_first cannot shadow; the loop goes on below
                continue;
            }
        }
        if (core::sample_height(g.row(vs), u) > w) return true;
    }
    return false;
}

}  // namespace

PointEngine choose_point_engine(std::size_t points, int width, int height, PointEngine requested) {
    if (requested != PointEngine::Auto) return requested;
    const double rays = double(points) * double(std::max(width, height));
    return rays <= kRayCastFactor * double(width) * double(height) ? PointEngine::RayCast : PointEngine::SMap;
}

struct PointShadowEngine::State {
    const std::vector<float>& heights;
    int width, height;
    ShadowOptions options;
    PointEngine engine;
    std::vector<GroundPoint> points;  ///< clamped into the centres' hull
    std::vector<PointStatus> status;
    std::vector<double> ground, w;  ///< terrain under each point, and the query height
    cpu::CanonicalCache canonical;  ///< canonical copy for the last light's octant
    core::SMap smap;
    std::optional<RayBounds> bounds;  ///< of that copy (ray cast engine)
};

PointShadowEngine::PointShadowEngine(const std::vector<float>& heights, int width, int height,
                                     const std::vector<GroundPoint>& points, const ShadowOptions& options,
                                     PointEngine engine)
    : state_(nullptr) {
    PlacedPoints placed = place_points(heights, width, height, points);
    state_ = new State{heights, width, height, options, choose_point_engine(points.size(), width, height, engine),
                       std::move(placed.points), std::move(placed.status), std::move(placed.ground), std::move(placed.w),
                       {}, {}, std::nullopt};
}

PlacedPoints place_points(const std::vector<float>& heights, int width, int height,
                          const std::vector<GroundPoint>& points) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("points: the height grid does not match its size");
    PlacedPoints st{points, {}, {}, {}};
    const auto cell = [&](int c, int r) { return heights[std::size_t(r) * width + c]; };
    for (GroundPoint& p : st.points) {
        if (!(p.above_ground >= 0 && std::isfinite(p.above_ground)))
            throw Error("points: a height above ground must be finite and >= 0");
        const double nc = std::round(p.col), nr = std::round(p.row);
        if (!(nc >= 0 && nc < width && nr >= 0 && nr < height)) {
            st.status.push_back(PointStatus::Outside);
            st.ground.push_back(kNaN);
            st.w.push_back(kNaN);
            continue;
        }
        const float nearest = cell(int(nc), int(nr));
        if (std::isnan(nearest)) {
            st.status.push_back(PointStatus::Nodata);
            st.ground.push_back(kNaN);
            st.w.push_back(kNaN);
            continue;
        }
        p.col = std::clamp(p.col, 0.0, double(width - 1));
        p.row = std::clamp(p.row, 0.0, double(height - 1));
        const int c0 = int(std::floor(p.col)), r0 = int(std::floor(p.row));
        const double fx = p.col - c0, fy = p.row - r0;
        double h;
        if (fx == 0 && fy == 0) {
            h = double(cell(c0, r0));
        } else {
            const int c1 = std::min(c0 + 1, width - 1), r1 = std::min(r0 + 1, height - 1);
            const double top = fx == 0 ? double(cell(c0, r0)) : (1 - fx) * double(cell(c0, r0)) + fx * double(cell(c1, r0));
            const double bottom =
                fx == 0 ? double(cell(c0, r1)) : (1 - fx) * double(cell(c0, r1)) + fx * double(cell(c1, r1));
            h = fy == 0 ? top : (1 - fy) * top + fy * bottom;
            if (std::isnan(h)) h = double(nearest);
        }
        st.status.push_back(PointStatus::Ok);
        st.ground.push_back(h);
        st.w.push_back(h + p.above_ground);
    }
    return st;
}

PointShadowEngine::~PointShadowEngine() { delete state_; }

PointEngine PointShadowEngine::engine() const { return state_->engine; }
const std::vector<PointStatus>& PointShadowEngine::status() const { return state_->status; }
const std::vector<double>& PointShadowEngine::ground_height() const { return state_->ground; }

void PointShadowEngine::compute(const CanonicalLight& light, std::vector<std::uint8_t>& states) {
    State& st = *state_;
    const std::ptrdiff_t n = std::ptrdiff_t(st.points.size());
    states.assign(std::size_t(n), kMaskNodata);
    if (light.below_horizon) {
        for (std::ptrdiff_t i = 0; i < n; ++i)
            if (st.status[std::size_t(i)] == PointStatus::Ok) states[std::size_t(i)] = kMaskShadow;
        return;
    }
    const core::CanonicalGrid& grid = st.canonical.for_octant(st.heights, st.width, st.height, light.octant);
    const core::RayLight ray{light.Lu, light.s};
    const bool smap = st.engine == PointEngine::SMap;
    const Octant& o = light.octant;
    if (!smap && !(st.bounds && st.bounds->octant == o)) st.bounds = ray_bounds(grid, o);
    if (smap) {
        const core::LinkKind kind =
            st.options.backend == Backend::SMapPaper ? core::LinkKind::Plain : core::LinkKind::Improved;
        cpu::rebuild_smap(st.smap, grid, ray, kind, cpu::Pass1::Sweep, st.options.threads);
    }
#pragma omp parallel for num_threads(cpu::resolve_threads(st.options.threads)) schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (st.status[std::size_t(i)] != PointStatus::Ok) continue;
        const GroundPoint& p = st.points[std::size_t(i)];
        const core::QueryPoint P = cpu::canonical_point(p.col, p.row, st.w[std::size_t(i)], st.width, st.height, o);
        const bool shadow = smap ? core::smap_is_shadowed(st.smap, grid, P, /*grid_point=*/false)
                                 : ray_is_shadowed(grid, ray, P, *st.bounds);
        states[std::size_t(i)] = shadow ? kMaskShadow : kMaskLit;
    }
}

namespace {

/// Each point's frame: the index, in every sample's frames, of the frame whose block holds its
/// nearest pixel (-1: none, or no frames: a flat series). Every sample has the same blocks in
/// the same order (the lattice's blocks of the target), which is checked sample by sample.
std::vector<int> frames_of_points(const std::vector<SeriesSample>& samples, const std::vector<GroundPoint>& points,
                                  const std::vector<PointStatus>& status) {
    std::vector<int> out(points.size(), -1);
    if (samples.empty() || samples.front().frames.empty()) return out;
    const SeriesSample& s = samples.front();
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (status[i] != PointStatus::Ok) continue;
        const int col = int(std::round(points[i].col)) + s.grid_x0, row = int(std::round(points[i].row)) + s.grid_y0;
        for (std::size_t k = 0; k < s.frames.size(); ++k)
            if (s.frames[k].block.contains({col, row, 1, 1})) {
                out[i] = int(k);
                break;
            }
    }
    return out;
}

void check_same_blocks(const SeriesSample& s, const SeriesSample& first) {
    bool same = s.frames.size() == first.frames.size();
    for (std::size_t k = 0; same && k < s.frames.size(); ++k) same = s.frames[k].block == first.frames[k].block;
    if (!same) throw Error("run_point_series: the samples' frames are not the same blocks");
}

/// The nodes a sample's height-dependent terms are evaluated at for every point at once: per
/// frame the whole metres below and above each of its points' heights (or one node per frame
/// where the terms do not vary with height), as the rasters' tables hold them
/// (cpu::BeamEnergy, cpu::SkySums), so that a pixel centre's point gets the raster's bits.
class PointNodes {
public:
    /// metres: the points' heights, or null for one node per frame.
    PointNodes(const std::vector<int>& frame, const std::vector<double>* metres) : below_(frame.size(), 0) {
        for (std::size_t i = 0; i < frame.size(); ++i)
            if (frame[i] >= 0) {
                const double node = metres ? std::floor((*metres)[i]) : 0.0;
                keys_.push_back({frame[i], node});
                if (metres) keys_.push_back({frame[i], node + 1.0});
            }
        std::sort(keys_.begin(), keys_.end());
        keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
        for (std::size_t i = 0; i < frame.size(); ++i)
            if (frame[i] >= 0) {
                const Key k{frame[i], metres ? std::floor((*metres)[i]) : 0.0};
                below_[i] = std::uint32_t(std::lower_bound(keys_.begin(), keys_.end(), k) - keys_.begin());
            }
        by_height_ = metres != nullptr;
    }
    std::size_t size() const { return keys_.size(); }
    int frame(std::size_t key) const { return keys_[key].frame; }
    double node(std::size_t key) const { return keys_[key].node; }
    /// Point i's node below its height (its key) and above (the next key: the same frame's
    /// next whole metre, which is always a key), or the frame's one node.
    std::size_t below(std::size_t i) const { return below_[i]; }
    std::size_t above(std::size_t i) const { return by_height_ ? below_[i] + 1 : below_[i]; }

private:
    struct Key {
        int frame;
        double node;
        auto operator<=>(const Key&) const = default;
    };
    std::vector<Key> keys_;
    std::vector<std::uint32_t> below_;
    bool by_height_ = false;
};

/// A value at height z between its nodes' values a (at floor(z)) and b: the tables' arithmetic.
inline double between(double a, double b, double z) { return a + (z - std::floor(z)) * (b - a); }

/// The sky's sums of the points, as cpu::SkySums adds them for the rasters (cpu/sky_sums.hpp):
/// per point the sums of its frame's terms at the whole metres below and above its height (one
/// node where they do not vary with it), and its circumsolar sum.
class PointSky {
public:
    /// by_height: the terms vary with the height (nodes' metres), else one node per frame.
    PointSky(const SeriesProducts& p, const PointNodes& nodes, std::size_t points, bool by_height)
        : p_(p), nodes_(nodes), below_(points), above_(points), circumsolar_(points), table_(nodes.size()),
          by_height_(by_height) {}
    /// A sample's terms at every node whose frame has the sun up (altitude_deg per frame).
    void next_sample(const SeriesSample& s, const std::vector<double>& altitude_deg, const std::vector<char>& sun_up) {
        for (std::size_t k = 0; k < nodes_.size(); ++k) {
            const std::size_t f = std::size_t(nodes_.frame(k));
            if (sun_up[f])
                table_[k] = cpu::sky_terms(p_, s, altitude_deg[f], by_height_ ? nodes_.node(k) : kNaN);
        }
    }
    /// Adds the sample's terms for point i at height z (metres); returns its circumsolar energy
    /// per unit of lit max(0, cos theta).
    double add(std::size_t i, double z) {
        const cpu::SkyTerms& a = table_[nodes_.below(i)];
        add_to(below_[i], a);
        if (!by_height_) return a.circumsolar;
        const cpu::SkyTerms& b = table_[nodes_.above(i)];
        add_to(above_[i], b);
        return between(a.circumsolar, b.circumsolar, z);
    }
    void add_circumsolar(std::size_t i, double v) { circumsolar_[i] += v; }
    double diffuse(std::size_t i, double z) const {
        return circumsolar_[i] + (double(p_.sky->sky_view[i]) * at(i, &cpu::SkyTerms::isotropic, z) +
                                  double(p_.sky->horizon_band[i]) * at(i, &cpu::SkyTerms::horizon, z));
    }
    double reflected(std::size_t i, double z) const {
        const std::vector<float>& a = p_.sky->albedo;
        return double(a.size() == 1 ? a[0] : a[i]) * (1.0 - double(p_.sky->sky_view[i])) * at(i, &cpu::SkyTerms::ghi, z);
    }

private:
    static void add_to(cpu::SkyTerms& sum, const cpu::SkyTerms& t) {
        sum.isotropic += t.isotropic, sum.horizon += t.horizon, sum.ghi += t.ghi;
    }
    double at(std::size_t i, double cpu::SkyTerms::*term, double z) const {
        if (!by_height_) return below_[i].*term;
        return between(below_[i].*term, above_[i].*term, z);
    }
    const SeriesProducts& p_;
    const PointNodes& nodes_;
    std::vector<cpu::SkyTerms> below_, above_;
    std::vector<double> circumsolar_;
    std::vector<cpu::SkyTerms> table_;
    bool by_height_ = false;
};

}  // namespace

PointSeriesResult run_point_series(const std::vector<float>& heights, int width, int height,
                                   const std::vector<GroundPoint>& points, const std::vector<SeriesSample>& samples,
                                   const LightParams& ground, const ShadowOptions& options, PointEngine engine,
                                   bool timeline, const SeriesProducts* products) {
    PointShadowEngine e(heights, width, height, points, options, engine);
    const std::size_t n = points.size();
    std::vector<float> hours(n, 0.0f), first(n, float(kNaN)), last(n, float(kNaN));
    std::vector<double> beam(n, 0.0);
    // The normal of each point's nearest pixel, from its 3x3 window in the whole grid: the
    // series' formula (sun/surface_normal.hpp), so that a pixel centre gets the raster's beam.
    const sun::SurfaceNormal normal(heights, width, height, ground);
    std::vector<double> normals(3 * n, kNaN);
    // The real Earth: each point in its block's frame (the blocks are every sample's).
    const bool frames = products && !samples.empty() && !samples.front().frames.empty();
    const bool sky = products && products->any_sky();
    if (sky && (!products->sky || products->sky->sky_view.size() != n || products->sky->horizon_band.size() != n))
        throw Error("run_point_series: the sky view does not match the points");
    // Each point's frame (a flat series: the one frame 0 of every point with a height).
    std::vector<int> frame = frames_of_points(samples, points, e.status());
    if (!frames)
        for (std::size_t i = 0; i < n; ++i) frame[i] = e.status()[i] == PointStatus::Ok ? 0 : -1;
    // A point's height in metres (the real Earth's terms vary with it).
    std::vector<double> metres(n, kNaN);
    for (std::size_t i = 0; i < n; ++i)
        if (frame[i] >= 0) metres[i] = e.ground_height()[i] * (products ? products->metres_per_height_unit : 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (e.status()[i] != PointStatus::Ok) continue;
        const int row = int(std::round(points[i].row)), col = int(std::round(points[i].col));
        if (!frames) normal.at(row, col, normals.data() + 3 * i);
        else if (frame[i] >= 0)
            cpu::block_normal(heights, width, height, samples.front().frames[std::size_t(frame[i])], ground, col, row,
                              normals.data() + 3 * i);
    }
    const bool sky_by_height = frames && products && products->sky_varies_with_height;
    const PointNodes beam_nodes(frame, frames ? &metres : nullptr), sky_nodes(frame, sky_by_height ? &metres : nullptr);
    std::optional<PointSky> sky_sums;
    if (sky) sky_sums.emplace(*products, sky_nodes, n, sky_by_height);
    PointSeriesResult out;
    std::vector<std::uint8_t> states;
    std::vector<double> energy(beam_nodes.size()), altitude;
    std::vector<char> sun_up;
    std::vector<std::array<double, 3>> sun;  // per frame
    std::unique_ptr<EarthPointEngine> earth_states;  // the real Earth's blocks, kept over the samples
    for (const SeriesSample& s : samples) {
        if (!s.frames.empty()) {
            if (!earth_states)
                earth_states = std::make_unique<EarthPointEngine>(heights, width, height, s.grid_x0, s.grid_y0, points,
                                                                  e.status(), options, e.engine());
            earth_states->compute(s.frames, states);
        } else {
            e.compute(s.light, states);
        }
        if (timeline) out.timeline.insert(out.timeline.end(), states.begin(), states.end());
        // Per frame: its sun, whether it is up, and (as every point of the frame needs them)
        // the sample's terms at the frame's nodes.
        const std::size_t nf = frames ? s.frames.size() : 1;
        if (frames) check_same_blocks(s, samples.front());
        altitude.assign(nf, s.altitude_deg);
        sun_up.assign(nf, 1);
        sun.assign(nf, {});
        for (std::size_t k = 0; k < nf; ++k) {
            const EarthFrame* f = frames ? &s.frames[k] : nullptr;
            if (f) {
                altitude[k] = f->light.altitude_deg;
                sun_up[k] = !f->canonical.below_horizon && f->light.altitude_deg > 0;
            }
            sun_vector(f ? f->light.azimuth_deg : s.grid_azimuth_deg, altitude[k], sun[k].data());
        }
        if (frames)
            for (std::size_t k = 0; k < beam_nodes.size(); ++k)
                energy[k] = cpu::node_energy(s, s.frames[std::size_t(beam_nodes.frame(k))], *products, beam_nodes.node(k));
        if (sky) sky_sums->next_sample(s, altitude, sun_up);
        const float w = float(s.weight_hours), clock = float(s.local_clock_hours);
        const double flat_energy = s.dni_wm2 * s.weight_hours;
#pragma omp parallel for num_threads(cpu::resolve_threads(options.threads)) schedule(static)
        for (std::ptrdiff_t ii = 0; ii < std::ptrdiff_t(n); ++ii) {
            const std::size_t i = std::size_t(ii);
            const int fi = frame[i];
            // The sky's sums get every sample with the sun up, lit or not (as SkySums::add).
            const double circumsolar = sky && fi >= 0 && sun_up[std::size_t(fi)] ? sky_sums->add(i, metres[i]) : 0.0;
            if (states[i] != kMaskLit) continue;
            hours[i] += w;
            if (std::isnan(first[i])) first[i] = clock;
            last[i] = clock;
            if (fi < 0) continue;
            const double* nv = normals.data() + 3 * i;
            const double* fs = sun[std::size_t(fi)].data();
            const double c = nv[0] * fs[0] + nv[1] * fs[1] + nv[2] * fs[2];
            if (frames) {
                // As cpu::EarthBeam does for the raster's pixel.
                const double fe = between(energy[beam_nodes.below(i)], energy[beam_nodes.above(i)], metres[i]);
                if (fe > 0) beam[i] += fe * (c > 0 ? c : 0.0);
                if (circumsolar > 0 && c > 0) sky_sums->add_circumsolar(i, circumsolar * c);
                continue;
            }
            if (s.dni_wm2 > 0 && c > 0) beam[i] += flat_energy * c;
            if (circumsolar > 0) sky_sums->add_circumsolar(i, circumsolar * (c > 0 ? c : 0.0));
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const bool ok = e.status()[i] == PointStatus::Ok;
        out.sunhours.push_back(ok ? double(hours[i]) : kNaN);
        out.firstlight.push_back(ok ? double(first[i]) : kNaN);
        out.lastlight.push_back(ok ? double(last[i]) : kNaN);
        out.beam.push_back(ok ? double(float(beam[i])) : kNaN);
        if (!sky) continue;
        const bool summed = ok && frame[i] >= 0;
        const double d = summed ? sky_sums->diffuse(i, metres[i]) : ok ? 0.0 : kNaN;
        const double r = summed ? sky_sums->reflected(i, metres[i]) : ok ? 0.0 : kNaN;
        out.diffuse.push_back(ok ? double(float(d)) : kNaN);
        out.reflected.push_back(ok ? double(float(r)) : kNaN);
        out.global.push_back(ok ? double(float(beam[i] + d + r)) : kNaN);
    }
    return out;
}

}  // namespace hillshadow
