// hillshadow::shadow_mask on the CPU: canonical copy, SMap (or brute force), query, copy back.
#include <cmath>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow {

std::vector<std::uint8_t> shadow_mask(const std::vector<float>& heights, int width, int height,
                                      const CanonicalLight& light, const ShadowOptions& options) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("shadow_mask: the height grid does not match its size");
    if (light.below_horizon) {
        std::vector<std::uint8_t> mask(heights.size());
        for (std::size_t i = 0; i < heights.size(); ++i)
            mask[i] = std::isnan(heights[i]) ? kMaskNodata : kMaskShadow;
        if (options.progress) options.progress(1.0);
        return mask;
    }
    const core::CanonicalGrid grid = cpu::make_canonical_grid(heights, width, height, light.octant);
    const core::RayLight ray{light.Lu, light.s};
    std::vector<std::uint8_t> canonical_mask;
    if (options.backend == Backend::Brute) {
        canonical_mask = cpu::query_grid_brute(grid, ray, options.threads, options.progress);
    } else {
        const core::LinkKind kind =
            options.backend == Backend::SMap ? core::LinkKind::Improved : core::LinkKind::Plain;
        const core::SMap smap = cpu::build_smap(grid, ray, kind, cpu::Pass1::Sweep, options.threads);
        canonical_mask = cpu::query_grid_smap(smap, grid, options.threads, options.progress);
    }
    return core::from_canonical(canonical_mask, width, height, light.octant);
}

}  // namespace hillshadow
