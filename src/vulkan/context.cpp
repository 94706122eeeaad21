#include "vulkan/context.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "hillshadow/error.hpp"
#include "vulkan/vk_check.hpp"

namespace hillshadow::vulkan {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool env_flag(const char* name) {
    const char* value = std::getenv(name);
    return value && *value && std::strcmp(value, "0") != 0;
}

bool layer_available(const char* name) {
    std::uint32_t count = 0;
    HS_VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    HS_VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::string version_text(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v));
}

void describe_type(VkPhysicalDeviceType type, PhysicalDevice& d) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: d.type = "discrete"; d.rank = 4; break;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: d.type = "integrated"; d.rank = 3; break;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: d.type = "virtual"; d.rank = 2; break;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: d.type = "cpu"; d.rank = 0; break;
        default: d.type = "other"; d.rank = 1; break;
    }
}

/// The first queue family with compute, or UINT32_MAX.
std::uint32_t compute_queue_family(VkPhysicalDevice device) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (std::uint32_t i = 0; i < count; ++i)
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return i;
    return std::numeric_limits<std::uint32_t>::max();
}

/// Why the device cannot run the exact shaders, or "" when it can.
std::string missing_capability(VkPhysicalDevice device, const VkPhysicalDeviceProperties& props,
                               std::uint32_t queue_family) {
    if (props.apiVersion < VK_API_VERSION_1_2)
        return "needs Vulkan 1.2, has " + version_text(props.apiVersion);
    if (queue_family == std::numeric_limits<std::uint32_t>::max()) return "has no compute queue";
    auto v12 = vk_struct<VkPhysicalDeviceVulkan12Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
    auto features = vk_struct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12);
    vkGetPhysicalDeviceFeatures2(device, &features);
    // Exact shadows compare the CPU's double-precision sample values bit for bit.
    if (!features.features.shaderFloat64) return "lacks shaderFloat64 (doubles in shaders), which exact shadows need";
    if (!v12.bufferDeviceAddress) return "lacks bufferDeviceAddress";
    return "";
}

const PhysicalDevice& choose_device(const std::vector<PhysicalDevice>& devices, int index) {
    if (devices.empty()) throw Error("Vulkan: no device found");
    if (index >= 0) {
        for (const PhysicalDevice& d : devices)
            if (d.index == index) {
                if (!d.missing.empty()) throw Error("Vulkan: device " + std::to_string(index) + " (" + d.name + ") " + d.missing);
                return d;
            }
        throw Error("Vulkan: no device " + std::to_string(index) + " (there are " + std::to_string(devices.size()) + ")");
    }
    const PhysicalDevice* best = nullptr;
    std::string why;
    for (const PhysicalDevice& d : devices) {
        if (!d.missing.empty()) {
            why += (why.empty() ? "" : "; ") + d.name + " " + d.missing;
            continue;
        }
        if (!best || d.rank > best->rank) best = &d;
    }
    if (!best) throw Error("Vulkan: no usable device (" + why + ")");
    return *best;
}

}  // namespace

bool disabled_by_environment() { return env_flag("HILLSHADOW_NO_VULKAN"); }

Instance::Instance() {
    std::uint32_t loader_version = 0;
    if (vkEnumerateInstanceVersion(&loader_version) != VK_SUCCESS || loader_version < VK_API_VERSION_1_2)
        throw Error("Vulkan: the Vulkan loader is older than 1.2");
    auto app = vk_struct<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
    app.pApplicationName = "hillshadow";
    app.apiVersion = VK_API_VERSION_1_2;
    auto info = vk_struct<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
    info.pApplicationInfo = &app;
    const bool validate = env_flag("HILLSHADOW_VULKAN_VALIDATION") && layer_available(kValidationLayer);
    if (validate) {
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &kValidationLayer;
    }
    const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER) throw Error("Vulkan: no Vulkan driver is installed");
    HS_VK_CHECK(r);
}

Instance::~Instance() { vkDestroyInstance(instance_, nullptr); }

std::vector<PhysicalDevice> Instance::devices() const {
    std::uint32_t count = 0;
    HS_VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> handles(count);
    HS_VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, handles.data()));
    std::vector<PhysicalDevice> out;
    for (std::uint32_t i = 0; i < count; ++i) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(handles[i], &props);
        PhysicalDevice d;
        d.handle = handles[i];
        d.index = int(i);
        d.name = props.deviceName;
        describe_type(props.deviceType, d);
        d.queue_family = compute_queue_family(handles[i]);
        d.missing = missing_capability(handles[i], props, d.queue_family);
        out.push_back(d);
    }
    return out;
}

void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
    auto barrier = vk_struct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    barrier.srcAccessMask = src_access;
    barrier.dstAccessMask = dst_access;
    vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

Context::Context(int device_index) {
    if (disabled_by_environment()) throw Error("Vulkan is disabled by HILLSHADOW_NO_VULKAN");
    physical_ = choose_device(instance_.devices(), device_index);
    vkGetPhysicalDeviceProperties(physical_.handle, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_.handle, &memory_);
    auto m3 = vk_struct<VkPhysicalDeviceMaintenance3Properties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES);
    auto props2 = vk_struct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &m3);
    vkGetPhysicalDeviceProperties2(physical_.handle, &props2);
    max_allocation_ = m3.maxMemoryAllocationSize;

    const float priority = 1.0f;
    auto queue = vk_struct<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
    queue.queueFamilyIndex = physical_.queue_family;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    auto v12 = vk_struct<VkPhysicalDeviceVulkan12Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
    v12.bufferDeviceAddress = VK_TRUE;
    auto features = vk_struct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12);
    features.features.shaderFloat64 = VK_TRUE;
    auto info = vk_struct<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features);
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    HS_VK_CHECK(vkCreateDevice(physical_.handle, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, physical_.queue_family, 0, &queue_);

    auto pool = vk_struct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = physical_.queue_family;
    HS_VK_CHECK(vkCreateCommandPool(device_, &pool, nullptr, &pool_));
    auto alloc = vk_struct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    HS_VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd_));
    auto fence = vk_struct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
    HS_VK_CHECK(vkCreateFence(device_, &fence, nullptr, &fence_));
}

Context::~Context() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        vkDestroyFence(device_, fence_, nullptr);
        vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
}

void Context::run(const std::function<void(VkCommandBuffer)>& record) {
    HS_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    auto begin = vk_struct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HS_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    constexpr VkPipelineStageFlags kStages = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
    memory_barrier(cmd_, kStages, VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT, kStages,
                   VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT |
                       VK_ACCESS_SHADER_WRITE_BIT);
    record(cmd_);
    HS_VK_CHECK(vkEndCommandBuffer(cmd_));
    auto submit = vk_struct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    HS_VK_CHECK(vkResetFences(device_, 1, &fence_));
    HS_VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence_));
    HS_VK_CHECK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, std::numeric_limits<std::uint64_t>::max()));
}

}  // namespace hillshadow::vulkan
