// How far toward the light the terrain that can shadow a target lies, and the windows that
// hold it. Pure geometry, no I/O.
//
// Derivation. In the canonical frame (light.hpp) the ray from grid point (u, v) at height w
// samples line v - k at u' = u - Lu k, height w' = w + s k (core/ray.hpp computes exactly
// these with relative offsets only). A sample can occlude only while w' < H, the highest
// terrain anywhere; w' >= lowest + s k because floating-point addition and multiplication
// are monotone, so once lowest + s k >= H (evaluated as the ray cast does) no later sample
// can occlude, and the ray cast returns the same whether the grid goes on or ends there.
// The samples of steps 0 .. K-1 read cells u - ceil(Lu k) .. u on lines v .. v - (K-1):
// at most K - 1 lines and ceil(Lu (K-1)) <= K - 1 cells toward the light.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hillshadow/error.hpp"
#include "hillshadow/tiles.hpp"

namespace hillshadow {

int shadow_reach_steps(const CanonicalLight& light, double lowest, double highest, int max_steps) {
    if (light.below_horizon || !(highest > lowest) || max_steps <= 0) return 0;
    const auto clear = [&](double k) { return lowest + light.s * k >= highest; };  // core::ray_height
    if (!(light.s > 0)) return max_steps;
    const double guess = std::ceil((highest - lowest) / light.s);
    if (!(guess < double(max_steps))) return max_steps;
    int k = std::max(0, int(guess));
    while (k < max_steps && !clear(double(k))) ++k;
    while (k > 0 && clear(double(k - 1))) --k;
    return k;
}

int steps_for_distance(const LightParams& p, const CanonicalLight& light, double distance) {
    // One v-step covers hypot(major pixel size, Lu * minor pixel size) of ground (canonical.cpp).
    const double major = light.octant.transpose ? p.pixel_size_x : p.pixel_size_y;
    const double minor = light.octant.transpose ? p.pixel_size_y : p.pixel_size_x;
    const double step = std::hypot(major, light.Lu * minor);
    const double k = std::ceil(distance / step);
    return k >= double(std::numeric_limits<int>::max() / 4) ? std::numeric_limits<int>::max() / 4 : std::max(1, int(k));
}

PixelWindow shadow_context_window(const PixelWindow& t, const CanonicalLight& light, int steps) {
    if (steps <= 1 || t.empty()) return t;
    const int along = steps - 1;                                         // lines toward the light
    const int across = int(std::ceil(light.Lu * double(steps - 1)));     // cells toward the light
    // Canonical -v and -u in the original grid: v is y (x when transposed), flipped when the
    // light lies toward increasing original coordinates.
    const Octant& o = light.octant;
    int grow_x = o.transpose ? along : across;
    int grow_y = o.transpose ? across : along;
    const bool toward_larger_x = o.transpose ? o.flip_v : o.flip_u;
    const bool toward_larger_y = o.transpose ? o.flip_u : o.flip_v;
    PixelWindow w = t;
    if (toward_larger_x) w.width += grow_x; else { w.x0 -= grow_x; w.width += grow_x; }
    if (toward_larger_y) w.height += grow_y; else { w.y0 -= grow_y; w.height += grow_y; }
    return w;
}

PixelWindow window_union(const PixelWindow& a, const PixelWindow& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    const int x0 = std::min(a.x0, b.x0), y0 = std::min(a.y0, b.y0);
    const int x1 = std::max(a.x0 + a.width, b.x0 + b.width), y1 = std::max(a.y0 + a.height, b.y0 + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

PixelWindow window_intersection(const PixelWindow& a, const PixelWindow& b) {
    const int x0 = std::max(a.x0, b.x0), y0 = std::max(a.y0, b.y0);
    const int x1 = std::min(a.x0 + a.width, b.x0 + b.width), y1 = std::min(a.y0 + a.height, b.y0 + b.height);
    if (x1 <= x0 || y1 <= y0) return {x0, y0, 0, 0};
    return {x0, y0, x1 - x0, y1 - y0};
}

PixelWindow window_grown(const PixelWindow& w, int m) { return {w.x0 - m, w.y0 - m, w.width + 2 * m, w.height + 2 * m}; }

}  // namespace hillshadow
