// The public Vulkan API in a build without Vulkan (HILLSHADOW_VULKAN=OFF): no devices, and an
// engine that cannot be created, so callers need no #ifdef.
#include "hillshadow/error.hpp"
#include "hillshadow/vulkan.hpp"
#include "vulkan/horizon_device.hpp"

namespace hillshadow {

namespace vulkan {
class Engine {};

struct HorizonDevice::Impl {};
HorizonDevice::HorizonDevice(int) { throw Error("this hillshadow was built without Vulkan"); }
HorizonDevice::~HorizonDevice() = default;
std::string HorizonDevice::device_name() const { return {}; }
void HorizonDevice::load(const core::CanonicalGrid&, const core::LineSteps&, const core::ShearedPyramid&) {
    throw Error("this hillshadow was built without Vulkan");
}
void HorizonDevice::rays(const PointRect&, double, std::vector<DeviceRay>&) {
    throw Error("this hillshadow was built without Vulkan");
}
}  // namespace vulkan

std::vector<VulkanDeviceInfo> vulkan_devices() { return {}; }

bool vulkan_available() { return false; }

bool vulkan_gpu_available() { return false; }

VulkanShadowEngine::VulkanShadowEngine(int, int) { throw Error("this hillshadow was built without Vulkan"); }

VulkanShadowEngine::~VulkanShadowEngine() = default;
VulkanShadowEngine::VulkanShadowEngine(VulkanShadowEngine&&) noexcept = default;
VulkanShadowEngine& VulkanShadowEngine::operator=(VulkanShadowEngine&&) noexcept = default;

void VulkanShadowEngine::compute(const std::vector<float>&, int, int, const CanonicalLight&, std::vector<std::uint8_t>&, double) {
    throw Error("this hillshadow was built without Vulkan");
}

std::string VulkanShadowEngine::device_name() const { return {}; }

const VulkanTimings& VulkanShadowEngine::last_timings() const {
    static const VulkanTimings none;
    return none;
}

}  // namespace hillshadow
