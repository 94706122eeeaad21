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

}  // namespace

void smap_query_row(const SMap& m, const CanonicalGrid& g, int v, int u_begin, int u_end, double above_ground,
                    std::uint8_t* out, std::size_t* samples) {
    const SMapGeometry& geo = m.geo;
    // Everything the loop reads, in locals: the mask's byte stores may alias any memory, so
    // through geo the compiler would reload every table pointer after each store.
    const Link* const next = m.next.data();
    const int* const floor_luv = geo.floor_luv.data();
    const std::int64_t* const shift = geo.grid_shift.data();
    const double* const frac = geo.grid_frac.data();
    const float* const row0 = g.row0();
    const std::ptrdiff_t row_step = g.row_step();
    const std::size_t stride = std::size_t(geo.stride), W = std::size_t(g.W);
    const float* const row = g.row(v);
    const double luv = geo.light.Lu * double(v), s = geo.light.s;
    const std::int64_t last_cell = std::int64_t(W) - 1;
    // geo.index(beam, v) = own_links + beam, and the same for any line.
    const auto links_of = [&](int line) { return std::ptrdiff_t(line) * std::ptrdiff_t(stride) + floor_luv[line] + kColumnOffset; };
    const std::ptrdiff_t own_links = links_of(v);
    std::size_t tested = 0;
    for (int u = u_begin; u < u_end; ++u) {
        const float h = row[u];
        if (std::isnan(h)) {
            out[u - u_begin] = kMaskNodata;
            continue;
        }
        const double w = double(h) + above_ground;
        const int beam = int(floor_of(double(u) - luv));
        std::uint8_t state = kMaskLit;
        int line = v;  // each link steps back from the line it belongs to
        for (Link back = next[own_links + beam]; back != kNoLink; back = next[links_of(line) + beam]) {
            line -= back;
            const int k = v - line;
            const SamplePos pos{std::int64_t(u) - shift[k], frac[k]};
            // inside_row, spelled out: 0 <= u' <= W - 1.
            if (pos.cell < 0 || pos.cell > last_cell || (pos.cell == last_cell && pos.frac != 0.0)) break;
            ++tested;
            if (sample_height(row0 + std::ptrdiff_t(line) * row_step, pos) > w + s * double(k)) {
                state = kMaskShadow;
                break;
            }
        }
        out[u - u_begin] = state;
    }
    if (samples) *samples += tested;
}

}  // namespace hillshadow::core
