// Checking Vulkan calls. HS_VK_CHECK is active in every build type: a failed call throws
// hillshadow::Error naming the function and the VkResult, never an assert that Release drops.
#pragma once

#include <vulkan/vulkan.h>

namespace hillshadow::vulkan {

/// The enumerator's name, e.g. "VK_ERROR_OUT_OF_DEVICE_MEMORY".
const char* result_name(VkResult result);

/// @exception Error when result is not VK_SUCCESS: "Vulkan: vkFoo failed (VK_ERROR_...)".
///            call is the call's source text; only the function name goes into the message.
void check(VkResult result, const char* call);

/// A zero-initialised Vulkan structure with its sType and pNext set.
template <typename T>
T vk_struct(VkStructureType type, const void* next = nullptr) {
    T s{};
    s.sType = type;
    s.pNext = const_cast<void*>(next);
    return s;
}

}  // namespace hillshadow::vulkan

#define HS_VK_CHECK(call) ::hillshadow::vulkan::check((call), #call)
