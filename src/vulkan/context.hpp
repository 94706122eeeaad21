// The Vulkan device layer: the instance, the choice of a physical device that can run the
// exact shaders, the logical device with its compute queue, and synchronous submission.
// Every call is checked (vk_check.hpp); failures throw hillshadow::Error with one line.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hillshadow::vulkan {

/// True when HILLSHADOW_NO_VULKAN is set to anything but "" or "0": the off switch.
bool disabled_by_environment();

/// A physical device and whether it can run the exact shaders.
struct PhysicalDevice {
    VkPhysicalDevice handle = VK_NULL_HANDLE;
    int index = -1;             ///< position in vkEnumeratePhysicalDevices
    std::string name;
    std::string type;           ///< "discrete", "integrated", "virtual", "cpu", "other"
    int rank = 0;               ///< preference: discrete > integrated > other > cpu
    std::uint32_t queue_family = 0;
    std::string missing;        ///< why it cannot be used; empty when usable
};

/// A VkInstance for Vulkan 1.2. HILLSHADOW_VULKAN_VALIDATION=1 adds the Khronos validation
/// layer when it is installed (a development aid).
class Instance {
public:
    /// @exception Error no Vulkan driver, or the loader is older than Vulkan 1.2.
    Instance();
    ~Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    VkInstance handle() const { return instance_; }
    std::vector<PhysicalDevice> devices() const;

private:
    VkInstance instance_ = VK_NULL_HANDLE;
};

/// Inserts one global memory barrier.
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);

/// The logical device (shaderFloat64 and bufferDeviceAddress enabled), its compute queue and
/// one reusable command buffer.
class Context {
public:
    /// device_index: a vkEnumeratePhysicalDevices position, or -1 for the best usable device.
    /// @exception Error Vulkan disabled, no (usable) device, or initialisation failure.
    explicit Context(int device_index);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkDevice device() const { return device_; }
    const PhysicalDevice& physical() const { return physical_; }
    const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
    const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
    VkDeviceSize max_allocation() const { return max_allocation_; }

    /// Records commands with record(cmd), submits them and waits for completion. Each batch
    /// starts with a barrier making every earlier transfer and shader write visible to this
    /// batch's transfers and shaders, so passes in separate batches are ordered too.
    void run(const std::function<void(VkCommandBuffer)>& record);

private:
    Instance instance_;
    PhysicalDevice physical_;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    VkDeviceSize max_allocation_ = 0;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace hillshadow::vulkan
