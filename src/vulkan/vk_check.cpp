#include "vulkan/vk_check.hpp"

#include <string>

#include "hillshadow/error.hpp"

namespace hillshadow::vulkan {

const char* result_name(VkResult result) {
    switch (result) {
#define HS_RESULT_CASE(name) \
    case name:               \
        return #name;
        HS_RESULT_CASE(VK_SUCCESS)
        HS_RESULT_CASE(VK_NOT_READY)
        HS_RESULT_CASE(VK_TIMEOUT)
        HS_RESULT_CASE(VK_EVENT_SET)
        HS_RESULT_CASE(VK_EVENT_RESET)
        HS_RESULT_CASE(VK_INCOMPLETE)
        HS_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        HS_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        HS_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        HS_RESULT_CASE(VK_ERROR_DEVICE_LOST)
        HS_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        HS_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        HS_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        HS_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        HS_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        HS_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        HS_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        HS_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
        HS_RESULT_CASE(VK_ERROR_UNKNOWN)
        HS_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        HS_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        HS_RESULT_CASE(VK_ERROR_FRAGMENTATION)
        HS_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
#undef HS_RESULT_CASE
        default:
            return "unknown VkResult";
    }
}

void check(VkResult result, const char* call) {
    if (result == VK_SUCCESS) return;
    std::string function(call);
    function = function.substr(0, function.find('('));
    throw Error("Vulkan: " + function + " failed (" + result_name(result) + " = " +
                std::to_string(int(result)) + ")");
}

}  // namespace hillshadow::vulkan
