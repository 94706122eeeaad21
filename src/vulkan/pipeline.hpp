// A compute pipeline built from embedded SPIR-V: no descriptor sets (the shaders reach their
// buffers by device address), one push-constant block, the workgroup size as specialization
// constant 0.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "vulkan/context.hpp"
#include "vulkan/spirv.hpp"

namespace hillshadow::vulkan {

class ComputePipeline {
public:
    ComputePipeline(const Context& ctx, Spirv code, std::uint32_t group_size, std::uint32_t push_bytes);
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    /// Binds the pipeline, pushes `push` and dispatches at least `invocations` invocations
    /// (the shader skips the excess). Groups beyond maxComputeWorkGroupCount[0] go to y.
    template <typename Push>
    void dispatch(VkCommandBuffer cmd, const Push& push, std::uint64_t invocations) const {
        static_assert(sizeof(Push) <= 128, "Vulkan guarantees only 128 bytes of push constants");
        dispatch_raw(cmd, &push, sizeof(Push), invocations);
    }

    /// For the tests: split dispatches over y beyond `groups` groups in x, as large grids do.
    void limit_groups_x(std::uint32_t groups) { max_groups_x_ = groups > 0 ? groups : 1; }

private:
    void dispatch_raw(VkCommandBuffer cmd, const void* push, std::uint32_t bytes, std::uint64_t invocations) const;

    VkDevice device_ = VK_NULL_HANDLE;
    VkShaderModule module_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::uint32_t group_size_ = 1;
    std::uint32_t push_bytes_ = 0;
    std::uint32_t max_groups_x_ = 65535;
    std::uint32_t max_groups_y_ = 65535;
};

}  // namespace hillshadow::vulkan
