// The SMap query (Sakalauskas, "Hybrid Terrain Shadow Ray Casting", section 8, IsShadowed)
// of a whole row of grid points: the mask's hot loop.
//
// Derivation: why the tables give smap_is_shadowed's answers bit for bit. For a grid point
// P = (u, v, w), u and v integers, sample_position(P, L, line) computes
//   iu = floor(u) = u,  k = steps_to_line(P, line) = (v - line) + (v - v) = v - line  (exact),
//   e = Lu * k - (u - u) = Lu * k,  c = ceil(e),  cell = u - c,  frac = c - e,
// and ray_height is w + s * k. So the sample's cell offset c and weight frac depend on k alone:
// make_geometry evaluates exactly these expressions once per k (grid_shift, grid_frac), and
// the loop below reads them instead of rounding per sample. The heights are then interpolated
// by the same sample_height() as the brute force. The beam is floor(u - Lu * v) as in
// smap_is_shadowed; floor_of() is that floor without a libm call (an exact floor for
// |x| < 2^62). T0, the sample on P's own line, is k = 0: cell u, weight 0, the cell's own
// height, which is never above w (grid_point), so it is skipped as smap_is_shadowed skips it.
// inside_row(pos) is pos.cell >= 0 for these samples: Lu >= 0 in the canonical frame, so
// c = ceil(Lu * k) >= 0 and cell = u - c <= u <= W - 1; and cell = W - 1 needs c = 0, i.e.
// Lu * k = 0, whose frac is 0 - 0 = 0. So neither of inside_row's upper tests can fail.
#include <cmath>

#include "core/smap.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::core {

namespace {

/// std::floor for |x| < 2^62, by truncation and one correction.
inline std::int64_t floor_of(double x) {
    const std::int64_t t = std::int64_t(x);
    return double(t) > x ? t - 1 : t;
}

/// Everything a row's queries read, in locals: the mask's byte stores may alias any memory, so
/// through geo the compiler would reload every table pointer after each store.
struct RowQuery {
    const Link* next;
    const int* floor_luv;
    const std::int64_t* shift;
    const double* frac;
    const float* row0;
    std::ptrdiff_t row_step;
    std::ptrdiff_t stride;
    const float* row;  ///< the query's own line v
    int v;
    double luv, s, above_ground;
    std::ptrdiff_t own_links;  ///< geo.index(beam, v) = own_links + beam

    /// geo.index(beam, line) - beam.
    std::ptrdiff_t links_of(int line) const { return std::ptrdiff_t(line) * stride + floor_luv[line] + kColumnOffset; }
};

/// The ray of pixel u (ray height w on its own line, beam `beam`) from line `line` on, whose
/// link is `back`: kMaskShadow at the first sample above the ray, else kMaskLit.
inline std::uint8_t follow_links(const RowQuery& q, int u, double w, int beam, int line, Link back,
                                 std::size_t& tested) {
    for (; back != kNoLink; back = q.next[q.links_of(line) + beam]) {
        line -= back;
        const int k = q.v - line;
        const SamplePos pos{std::int64_t(u) - q.shift[k], q.frac[k]};
        if (pos.cell < 0) return kMaskLit;  // inside_row: see the derivation at the top
        ++tested;
        if (sample_height(q.row0 + std::ptrdiff_t(line) * q.row_step, pos) > w + q.s * double(k)) return kMaskShadow;
    }
    return kMaskLit;
}

inline std::uint8_t query_pixel(const RowQuery& q, int u, std::size_t& tested) {
    const float h = q.row[u];
    if (std::isnan(h)) return kMaskNodata;
    const int beam = int(floor_of(double(u) - q.luv));
    return follow_links(q, u, double(h) + q.above_ground, beam, q.v, q.next[q.own_links + beam], tested);
}

}  // namespace

void smap_query_row(const SMap& m, const CanonicalGrid& g, int v, int u_begin, int u_end, double above_ground,
                    std::uint8_t* out, std::size_t* samples) {
    const SMapGeometry& geo = m.geo;
    RowQuery q{m.next.data(), geo.floor_luv.data(), geo.grid_shift.data(), geo.grid_frac.data(), g.row0(), g.row_step(),
               std::ptrdiff_t(geo.stride), g.row(v), v, geo.light.Lu * double(v), geo.light.s, above_ground, 0};
    q.own_links = q.links_of(v);
    std::size_t tested = 0;
    for (int u = u_begin; u < u_end; ++u) out[u - u_begin] = query_pixel(q, u, tested);
    if (samples) *samples += tested;
}

}  // namespace hillshadow::core
