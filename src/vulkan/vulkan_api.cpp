// The public Vulkan API (hillshadow/vulkan.hpp) over vulkan::Engine.
#include "hillshadow/vulkan.hpp"

#include "hillshadow/error.hpp"
#include "vulkan/context.hpp"
#include "vulkan/engine.hpp"

namespace hillshadow {

std::vector<VulkanDeviceInfo> vulkan_devices() {
    std::vector<VulkanDeviceInfo> out;
    if (vulkan::disabled_by_environment()) return out;
    try {
        const vulkan::Instance instance;
        for (const vulkan::PhysicalDevice& d : instance.devices())
            if (d.missing.empty()) out.push_back({d.index, d.name, d.type});
    } catch (const Error&) {
        out.clear();  // no loader, no driver: no devices
    }
    return out;
}

bool vulkan_available() { return !vulkan_devices().empty(); }

bool vulkan_gpu_available() {
    for (const VulkanDeviceInfo& d : vulkan_devices())
        if (d.type == "discrete" || d.type == "integrated") return true;
    return false;
}

VulkanShadowEngine::VulkanShadowEngine(int device_index, int threads_hint)
    : engine_(std::make_unique<vulkan::Engine>(device_index, threads_hint)) {}

VulkanShadowEngine::~VulkanShadowEngine() = default;
VulkanShadowEngine::VulkanShadowEngine(VulkanShadowEngine&&) noexcept = default;
VulkanShadowEngine& VulkanShadowEngine::operator=(VulkanShadowEngine&&) noexcept = default;

void VulkanShadowEngine::compute(const std::vector<float>& heights, int width, int height,
                                 const CanonicalLight& light, std::vector<std::uint8_t>& mask, double above_ground) {
    engine_->compute(heights, width, height, light, mask, above_ground);
}

std::string VulkanShadowEngine::device_name() const { return engine_->device_name(); }

const VulkanTimings& VulkanShadowEngine::last_timings() const { return engine_->timings(); }

}  // namespace hillshadow
