#include "vulkan/pipeline.hpp"

#include <string>

#include "hillshadow/error.hpp"
#include "vulkan/vk_check.hpp"

namespace hillshadow::vulkan {

ComputePipeline::ComputePipeline(const Context& ctx, Spirv code, std::uint32_t group_size,
                                 std::uint32_t push_bytes)
    : device_(ctx.device()), group_size_(group_size), push_bytes_(push_bytes) {
    const VkPhysicalDeviceLimits& limits = ctx.limits();
    if (group_size > limits.maxComputeWorkGroupSize[0] || group_size > limits.maxComputeWorkGroupInvocations)
        throw Error("Vulkan: workgroups of " + std::to_string(group_size) + " invocations exceed the limits of " +
                    ctx.physical().name);
    if (push_bytes > limits.maxPushConstantsSize)
        throw Error("Vulkan: " + ctx.physical().name + " offers too few push-constant bytes");
    max_groups_x_ = limits.maxComputeWorkGroupCount[0];
    max_groups_y_ = limits.maxComputeWorkGroupCount[1];

    auto module = vk_struct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
    module.codeSize = code.count * sizeof(std::uint32_t);
    module.pCode = code.words;
    HS_VK_CHECK(vkCreateShaderModule(device_, &module, nullptr, &module_));

    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes};
    auto layout = vk_struct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &range;
    HS_VK_CHECK(vkCreatePipelineLayout(device_, &layout, nullptr, &layout_));

    const VkSpecializationMapEntry entry{0, 0, sizeof(std::uint32_t)};
    const VkSpecializationInfo spec{1, &entry, sizeof(group_size_), &group_size_};
    auto info = vk_struct<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
    info.stage = vk_struct<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module_;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = &spec;
    info.layout = layout_;
    HS_VK_CHECK(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_));
}

ComputePipeline::~ComputePipeline() {
    vkDestroyPipeline(device_, pipeline_, nullptr);
    vkDestroyPipelineLayout(device_, layout_, nullptr);
    vkDestroyShaderModule(device_, module_, nullptr);
}

void ComputePipeline::dispatch_raw(VkCommandBuffer cmd, const void* push, std::uint32_t bytes,
                                   std::uint64_t invocations) const {
    if (invocations == 0) return;
    if (bytes != push_bytes_) throw Error("Vulkan: push-constant size mismatch (internal error)");
    const std::uint64_t groups = (invocations + group_size_ - 1) / group_size_;
    const std::uint64_t x = groups < max_groups_x_ ? groups : max_groups_x_;
    const std::uint64_t y = (groups + x - 1) / x;
    if (y > max_groups_y_) throw Error("Vulkan: the grid is too large for one dispatch on this device");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, push);
    vkCmdDispatch(cmd, std::uint32_t(x), std::uint32_t(y), 1);
}

}  // namespace hillshadow::vulkan
