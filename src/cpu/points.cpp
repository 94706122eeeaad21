// Shadows at arbitrary points (points.hpp): the reference ray cast per point, or the SMap of
// each light queried at the points.
#include "hillshadow/points.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "core/canonical.hpp"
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
    float running = kNone;
    for (int v = 0; v < g.N; ++v) {
        const float* row = g.row(v);
        float* out = b.blocks.data() + std::size_t(v / RayBounds::kLines) * std::size_t(b.columns);
        for (int u = 0; u < g.W; ++u) {
            raise(running, row[u]);
            raise(out[u / RayBounds::kColumns], row[u]);
            if (u % RayBounds::kColumns == 0 && u > 0) raise(out[u / RayBounds::kColumns - 1], row[u]);
        }
        b.up_to[std::size_t(v)] = running;
    }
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
    const core::CanonicalSize size = core::canonical_size(st.width, st.height, light.octant);
#pragma omp parallel for num_threads(cpu::resolve_threads(st.options.threads)) schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (st.status[std::size_t(i)] != PointStatus::Ok) continue;
        const GroundPoint& p = st.points[std::size_t(i)];
        // original -> canonical, as core::original_to_canonical (exact for integers)
        const double uu = o.transpose ? p.row : p.col, vv = o.transpose ? p.col : p.row;
        const core::QueryPoint P{o.flip_u ? double(size.W - 1) - uu : uu, o.flip_v ? double(size.N - 1) - vv : vv,
                                 st.w[std::size_t(i)]};
        const bool shadow = smap ? core::smap_is_shadowed(st.smap, grid, P, /*grid_point=*/false)
                                 : ray_is_shadowed(grid, ray, P, *st.bounds);
        states[std::size_t(i)] = shadow ? kMaskShadow : kMaskLit;
    }
}

namespace {

/// A point's place in the real Earth's frames: the frame whose block holds its nearest pixel.
const EarthFrame* frame_of_point(const SeriesSample& s, const GroundPoint& p) {
    return cpu::frame_holding(s.frames, int(std::round(p.col)) + s.grid_x0, int(std::round(p.row)) + s.grid_y0);
}

/// The sky's sums of the points, as cpu::SkySums adds them for the rasters (cpu/sky_sums.hpp):
/// per point the sums of its block's terms at the whole metres below and above its height (one
/// node where they do not vary with it), and its circumsolar sum.
class PointSky {
public:
    PointSky(const SeriesProducts& p, std::size_t points) : p_(p), below_(points), above_(points), circumsolar_(points) {}
    /// Adds a sample's terms for point i (of a frame's block, or the flat frame's: f null), at
    /// height z (metres); returns its circumsolar energy per unit of lit max(0, cos theta).
    double add(std::size_t i, const SeriesSample& s, double altitude_deg, const EarthFrame* f, double z) {
        const bool by_height = f && p_.sky_varies_with_height;
        const double node = by_height ? std::floor(z) : 0.0;
        const cpu::SkyTerms a = by_height ? terms(s, altitude_deg, f, node) : terms(s, altitude_deg, f, std::nan(""), -1e300);
        add_to(below_[i], a);
        if (!by_height) return a.circumsolar;
        const cpu::SkyTerms b = terms(s, altitude_deg, f, node + 1.0);
        add_to(above_[i], b);
        return a.circumsolar + (z - node) * (b.circumsolar - a.circumsolar);
    }
    void add_circumsolar(std::size_t i, double v) { circumsolar_[i] += v; }
    /// The point's diffuse and reflected sums (f: its block's frame, null for a flat frame).
    double diffuse(std::size_t i, const EarthFrame* f, double z) const {
        return circumsolar_[i] + (double(p_.sky->sky_view[i]) * at(i, &cpu::SkyTerms::isotropic, f, z) +
                                  double(p_.sky->horizon_band[i]) * at(i, &cpu::SkyTerms::horizon, f, z));
    }
    double reflected(std::size_t i, const EarthFrame* f, double z) const {
        const std::vector<float>& a = p_.sky->albedo;
        return double(a.size() == 1 ? a[0] : a[i]) * (1.0 - double(p_.sky->sky_view[i])) * at(i, &cpu::SkyTerms::ghi, f, z);
    }
    /// A new sample: its terms are evaluated once per block and node.
    void next_sample() { cache_.clear(); }

private:
    /// key: the node's, or a height no node has for the one value of a flat frame (NaN, which
    /// the table's order cannot hold).
    cpu::SkyTerms terms(const SeriesSample& s, double altitude_deg, const EarthFrame* f, double node) {
        return terms(s, altitude_deg, f, node, node);
    }
    cpu::SkyTerms terms(const SeriesSample& s, double altitude_deg, const EarthFrame* f, double node, double key_node) {
        const auto key = std::make_tuple(f ? f->block.x0 : 0, f ? f->block.y0 : 0, key_node);
        if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
        return cache_[key] = cpu::sky_terms(p_, s, altitude_deg, node);
    }
    static void add_to(cpu::SkyTerms& sum, const cpu::SkyTerms& t) {
        sum.isotropic += t.isotropic, sum.horizon += t.horizon, sum.ghi += t.ghi;
    }
    double at(std::size_t i, double cpu::SkyTerms::*term, const EarthFrame* f, double z) const {
        if (!(f && p_.sky_varies_with_height)) return below_[i].*term;
        const double node = std::floor(z);
        return below_[i].*term + (z - node) * (above_[i].*term - below_[i].*term);
    }
    const SeriesProducts& p_;
    std::vector<cpu::SkyTerms> below_, above_;
    std::vector<double> circumsolar_;
    std::map<std::tuple<int, int, double>, cpu::SkyTerms> cache_;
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
    std::optional<PointSky> sky_sums;
    if (sky) sky_sums.emplace(*products, n);
    // A point's height in metres (the real Earth's sky terms vary with it).
    const auto metres = [&](std::size_t i) { return e.ground_height()[i] * (products ? products->metres_per_height_unit : 1.0); };
    for (std::size_t i = 0; i < n; ++i) {
        if (e.status()[i] != PointStatus::Ok) continue;
        const int row = int(std::round(points[i].row)), col = int(std::round(points[i].col));
        const EarthFrame* f = frames ? frame_of_point(samples.front(), points[i]) : nullptr;
        if (f) cpu::block_normal(heights, width, height, *f, ground, col, row, normals.data() + 3 * i);
        else normal.at(row, col, normals.data() + 3 * i);
    }
    PointSeriesResult out;
    std::vector<std::uint8_t> states;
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
        double sun[3];
        sun_vector(s.grid_azimuth_deg, s.altitude_deg, sun);
        const float w = float(s.weight_hours), clock = float(s.local_clock_hours);
        const double energy = s.dni_wm2 * s.weight_hours;
        if (sky) sky_sums->next_sample();
        for (std::size_t i = 0; i < n; ++i) {
            const EarthFrame* f = frames && e.status()[i] == PointStatus::Ok ? frame_of_point(s, points[i]) : nullptr;
            // The sky's sums get every sample with the sun up, lit or not (as SkySums::add).
            const bool sun_up = frames ? f && !f->canonical.below_horizon && f->light.altitude_deg > 0 : true;
            const double circumsolar = sky && e.status()[i] == PointStatus::Ok && sun_up
                                           ? sky_sums->add(i, s, frames ? f->light.altitude_deg : s.altitude_deg, f, metres(i))
                                           : 0.0;
            if (states[i] != kMaskLit) continue;
            hours[i] += w;
            if (std::isnan(first[i])) first[i] = clock;
            last[i] = clock;
            const double* nv = normals.data() + 3 * i;
            if (frames) {
                // As cpu::EarthBeam does for the raster's pixel.
                if (!f) continue;
                const double z = e.ground_height()[i] * products->metres_per_height_unit;
                const double fe = cpu::beam_energy(s, *f, *products, z);
                double fs[3];
                sun_vector(f->light.azimuth_deg, f->light.altitude_deg, fs);
                const double c = nv[0] * fs[0] + nv[1] * fs[1] + nv[2] * fs[2];
                if (fe > 0) beam[i] += fe * (c > 0 ? c : 0.0);
                if (circumsolar > 0 && c > 0) sky_sums->add_circumsolar(i, circumsolar * c);
                continue;
            }
            const double c = nv[0] * sun[0] + nv[1] * sun[1] + nv[2] * sun[2];
            if (s.dni_wm2 > 0 && c > 0) beam[i] += energy * c;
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
        const EarthFrame* f = frames && ok ? frame_of_point(samples.front(), points[i]) : nullptr;
        const double d = ok ? sky_sums->diffuse(i, f, metres(i)) : kNaN, r = ok ? sky_sums->reflected(i, f, metres(i)) : kNaN;
        out.diffuse.push_back(ok ? double(float(d)) : kNaN);
        out.reflected.push_back(ok ? double(float(r)) : kNaN);
        out.global.push_back(ok ? double(float(beam[i] + d + r)) : kNaN);
    }
    return out;
}

}  // namespace hillshadow
