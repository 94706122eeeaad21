// hillshadow::shadow_mask and ShadowEngine on the CPU: canonical copy, SMap (or brute force),
// query, copy back to the original layout.
#include <cmath>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow {

namespace {

bool same_octant(const Octant& a, const Octant& b) {
    return a.transpose == b.transpose && a.flip_u == b.flip_u && a.flip_v == b.flip_v;
}

}  // namespace

struct ShadowEngine::State {
    const std::vector<float>& heights;
    int width, height;
    ShadowOptions options;
    bool have_grid = false;
    Octant octant;
    core::CanonicalGrid grid;  ///< canonical copy for `octant`
    core::SMap smap;           ///< buffers reused from light to light
};

ShadowEngine::ShadowEngine(const std::vector<float>& heights, int width, int height, const ShadowOptions& options)
    : state_(new State{heights, width, height, options, false, {}, {}, {}}) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("shadow_mask: the height grid does not match its size");
}

ShadowEngine::~ShadowEngine() { delete state_; }

void ShadowEngine::compute(const CanonicalLight& light, std::vector<std::uint8_t>& mask) {
    State& st = *state_;
    const ShadowOptions& o = st.options;
    if (light.below_horizon) {
        mask.resize(st.heights.size());
        for (std::size_t i = 0; i < st.heights.size(); ++i)
            mask[i] = std::isnan(st.heights[i]) ? kMaskNodata : kMaskShadow;
        if (o.progress) o.progress(1.0);
        return;
    }
    if (!st.have_grid || !same_octant(st.octant, light.octant)) {
        st.grid = cpu::make_canonical_grid(st.heights, st.width, st.height, light.octant);
        st.octant = light.octant;
        st.have_grid = true;
    }
    const core::RayLight ray{light.Lu, light.s};
    std::vector<std::uint8_t> canonical_mask;
    if (o.backend == Backend::Brute) {
        canonical_mask = cpu::query_grid_brute(st.grid, ray, o.threads, o.progress);
    } else {
        const core::LinkKind kind = o.backend == Backend::SMap ? core::LinkKind::Improved : core::LinkKind::Plain;
        cpu::rebuild_smap(st.smap, st.grid, ray, kind, cpu::Pass1::Sweep, o.threads);
        canonical_mask = cpu::query_grid_smap(st.smap, st.grid, o.threads, o.progress);
    }
    mask = core::from_canonical(canonical_mask, st.width, st.height, light.octant);
}

std::vector<std::uint8_t> shadow_mask(const std::vector<float>& heights, int width, int height,
                                      const CanonicalLight& light, const ShadowOptions& options) {
    ShadowEngine engine(heights, width, height, options);
    std::vector<std::uint8_t> mask;
    engine.compute(light, mask);
    return mask;
}

}  // namespace hillshadow
