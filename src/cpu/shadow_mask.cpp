// hillshadow::shadow_mask and ShadowEngine on the CPU: canonical copy, SMap (or brute force),
// query, copy back to the original layout.
#include <cmath>
#include <memory>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"
#include "hillshadow/vulkan.hpp"

namespace hillshadow {

namespace {

bool same_octant(const Octant& a, const Octant& b) {
    return a.transpose == b.transpose && a.flip_u == b.flip_u && a.flip_v == b.flip_v;
}

/// Backend::Auto's choice: a real GPU (not a CPU implementation such as lavapipe).
bool gpu_present() {
    for (const VulkanDeviceInfo& d : vulkan_devices())
        if (d.type == "discrete" || d.type == "integrated") return true;
    return false;
}

std::unique_ptr<VulkanShadowEngine> make_gpu_engine(const ShadowOptions& o) {
    if (o.backend == Backend::Vulkan) {
        if (!vulkan_available()) throw Error("--backend vulkan: no Vulkan device is available (see hillshadow devices)");
        return std::make_unique<VulkanShadowEngine>(o.device, o.threads);
    }
    if (o.backend == Backend::Auto && gpu_present()) return std::make_unique<VulkanShadowEngine>(o.device, o.threads);
    return nullptr;  // the CPU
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
    std::unique_ptr<VulkanShadowEngine> gpu;  ///< set when the work goes to a Vulkan device
};

ShadowEngine::ShadowEngine(const std::vector<float>& heights, int width, int height, const ShadowOptions& options)
    : state_(new State{heights, width, height, options, false, {}, {}, {}, nullptr}) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height)) {
        delete state_;
        throw Error("shadow_mask: the height grid does not match its size");
    }
    try {
        state_->gpu = make_gpu_engine(options);
    } catch (...) {
        delete state_;
        throw;
    }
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
    if (st.gpu) {
        st.gpu->compute(st.heights, st.width, st.height, light, mask);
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
        const core::LinkKind kind = o.backend == Backend::SMapPaper ? core::LinkKind::Plain : core::LinkKind::Improved;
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
