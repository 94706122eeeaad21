// hillshadow::shadow_mask and ShadowEngine on the CPU: canonical copy, SMap (or brute force),
// query, copy back to the original layout.
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/canonical.hpp"
#include "cpu/cpu_backend.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"
#include "hillshadow/vulkan.hpp"

namespace hillshadow {

namespace cpu {

void require_vulkan_device() {
    if (!vulkan_available()) throw Error("--backend vulkan: no Vulkan device is available (see hillshadow devices)");
}

}  // namespace cpu

namespace {

std::unique_ptr<VulkanShadowEngine> make_gpu_engine(const ShadowOptions& o) {
    if (o.backend == Backend::Vulkan) {
        cpu::require_vulkan_device();
        return std::make_unique<VulkanShadowEngine>(o.device, o.threads);
    }
    if (o.backend == Backend::Auto && vulkan_gpu_available()) return std::make_unique<VulkanShadowEngine>(o.device, o.threads);
    return nullptr;  // the CPU
}

}  // namespace

struct ShadowEngine::State {
    const std::vector<float>& heights;
    int width, height;
    ShadowOptions options;
    cpu::CanonicalCache canonical;  ///< canonical copy for the last light's octant
    core::SMap smap;           ///< buffers reused from light to light
    cpu::FocusLines focus;     ///< the first line that can shadow a target window
    std::unique_ptr<VulkanShadowEngine> gpu;  ///< set when the work goes to a Vulkan device
    std::vector<std::uint8_t> scratch;        ///< the device's whole-grid mask for a target window
};

ShadowEngine::ShadowEngine(const std::vector<float>& heights, int width, int height, const ShadowOptions& options)
    : state_(new State{heights, width, height, options, {}, {}, {}, nullptr, {}}) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height)) {
        delete state_;
        throw Error("shadow_mask: the height grid does not match its size");
    }
    try {
        cpu::check_above_ground(options);
    } catch (...) {
        delete state_;
        throw;
    }
    try {
        state_->gpu = make_gpu_engine(options);
    } catch (...) {
        delete state_;
        throw;
    }
}

ShadowEngine::~ShadowEngine() { delete state_; }

void ShadowEngine::set_progress(std::function<void(double)> progress) { state_->options.progress = std::move(progress); }

void ShadowEngine::compute(const CanonicalLight& light, std::vector<std::uint8_t>& mask) {
    compute(light, PixelWindow{0, 0, state_->width, state_->height}, mask);
}

namespace {

/// The target's pixels of a whole-grid mask.
void crop(const std::vector<std::uint8_t>& whole, int width, const PixelWindow& t, std::vector<std::uint8_t>& out) {
    out.resize(t.pixel_count());
    for (int r = 0; r < t.height; ++r) {
        const std::uint8_t* from = whole.data() + std::size_t(t.y0 + r) * width + t.x0;
        std::copy(from, from + t.width, out.data() + std::size_t(r) * t.width);
    }
}

}  // namespace

void ShadowEngine::compute(const CanonicalLight& light, const PixelWindow& target, std::vector<std::uint8_t>& mask) {
    State& st = *state_;
    const ShadowOptions& o = st.options;
    if (target.empty() || !PixelWindow{0, 0, st.width, st.height}.contains(target))
        throw Error("shadow_mask: the target window is not inside the height grid");
    const bool whole = target.width == st.width && target.height == st.height;
    if (light.below_horizon) {
        cpu::below_horizon_mask(st.heights, st.width, target, mask);
        if (o.progress) o.progress(1.0);
        return;
    }
    if (st.gpu) {
        // The device computes the whole grid; the target is cut out of it.
        std::vector<std::uint8_t>& out = whole ? mask : st.scratch;
        st.gpu->compute(st.heights, st.width, st.height, light, out, o.above_ground);
        if (!whole) crop(out, st.width, target, mask);
        if (o.progress) o.progress(1.0);
        return;
    }
    const core::CanonicalGrid& grid = st.canonical.for_octant(st.heights, st.width, st.height, light.octant);
    const cpu::CanonicalRect rect =
        cpu::canonical_rect(target.x0, target.y0, target.width, target.height, st.width, st.height, light.octant);
    // The query writes the target's mask in its own layout: canonical rows are its rows or
    // (transposed octants) its columns (see cpu::original_rows).
    cpu::mask_rect(grid, light, rect, o, st.smap, st.focus, cpu::original_rows(rect, light.octant, mask));
}

std::vector<std::uint8_t> shadow_mask(const std::vector<float>& heights, int width, int height,
                                      const CanonicalLight& light, const ShadowOptions& options) {
    ShadowEngine engine(heights, width, height, options);
    std::vector<std::uint8_t> mask;
    engine.compute(light, mask);
    return mask;
}

}  // namespace hillshadow
