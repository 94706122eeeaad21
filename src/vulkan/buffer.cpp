#include "vulkan/buffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "hillshadow/error.hpp"
#include "vulkan/vk_check.hpp"

namespace hillshadow::vulkan {

namespace {

/// Staging chunk: bounds the host-visible memory a transfer of a large DEM or mask needs.
constexpr VkDeviceSize kStagingChunk = VkDeviceSize(64) << 20;

VkBufferUsageFlags usage_of(Memory memory) {
    switch (memory) {
        case Memory::Device:
            return VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        case Memory::Upload: return VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
        case Memory::Readback: return VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    }
    return 0;
}

/// The memory properties a kind needs, and those it prefers.
void memory_flags(Memory memory, VkMemoryPropertyFlags& required, VkMemoryPropertyFlags& wanted) {
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    switch (memory) {
        case Memory::Device: required = 0; wanted = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
        case Memory::Upload: required = wanted = host; break;
        case Memory::Readback: required = host; wanted = host | VK_MEMORY_PROPERTY_HOST_CACHED_BIT; break;
    }
}

/// A memory type allowed by type_bits with all of `required`, preferring those with `wanted`.
std::uint32_t memory_type(const Context& ctx, std::uint32_t type_bits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags wanted) {
    const VkPhysicalDeviceMemoryProperties& mp = ctx.memory_properties();
    std::uint32_t fallback = UINT32_MAX;
    for (std::uint32_t i = 0; i < mp.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags f = mp.memoryTypes[i].propertyFlags;
        if (!(type_bits & (1u << i)) || (f & required) != required) continue;
        if ((f & wanted) == wanted) return i;
        if (fallback == UINT32_MAX) fallback = i;
    }
    if (fallback == UINT32_MAX) throw Error("Vulkan: " + ctx.physical().name + " has no suitable memory type");
    return fallback;
}

std::string mib(VkDeviceSize bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB"; }

}  // namespace

Buffer::Buffer(const Context& ctx, VkDeviceSize bytes, Memory memory) : device_(ctx.device()) {
    size_ = std::max<VkDeviceSize>(bytes, 16);
    if (size_ > ctx.max_allocation())
        throw Error("Vulkan: " + mib(size_) + " exceed the largest allocation of " + ctx.physical().name + " (" +
                    mib(ctx.max_allocation()) + ")");
    auto info = vk_struct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
    info.size = size_;
    info.usage = usage_of(memory);
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    HS_VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer_));
    try {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device_, buffer_, &req);
        const bool host = memory != Memory::Device;
        VkMemoryPropertyFlags required = 0, wanted = 0;
        memory_flags(memory, required, wanted);
        auto flags = vk_struct<VkMemoryAllocateFlagsInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO);
        flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
        auto alloc = vk_struct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, host ? nullptr : &flags);
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = memory_type(ctx, req.memoryTypeBits, required, wanted);
        const VkResult r = vkAllocateMemory(device_, &alloc, nullptr, &memory_);
        if (r != VK_SUCCESS)
            throw Error("Vulkan: cannot allocate " + mib(req.size) + " on " + ctx.physical().name + " (" +
                        result_name(r) + ")");
        HS_VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
        if (host) HS_VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
        if (!host) {
            auto address = vk_struct<VkBufferDeviceAddressInfo>(VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO);
            address.buffer = buffer_;
            address_ = vkGetBufferDeviceAddress(device_, &address);
        }
    } catch (...) {
        release();
        throw;
    }
}

void Buffer::release() noexcept {
    if (!device_) return;
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps too
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
    address_ = 0;
    size_ = 0;
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& other) noexcept { *this = std::move(other); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        address_ = std::exchange(other.address_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
        size_ = std::exchange(other.size_, 0);
    }
    return *this;
}

void reserve(const Context& ctx, Buffer& buffer, VkDeviceSize bytes, Memory memory) {
    if (buffer.handle() && buffer.size() >= bytes) return;
    buffer = Buffer();  // free first: the old and the new one need not fit together
    buffer = Buffer(ctx, bytes, memory);
}

void upload(Context& ctx, Buffer& staging, const Buffer& dst, VkDeviceSize offset, const void* src,
            std::size_t bytes) {
    reserve(ctx, staging, std::min<VkDeviceSize>(bytes, kStagingChunk), Memory::Upload);
    for (std::size_t done = 0; done < bytes;) {
        const std::size_t n = std::min<std::size_t>(bytes - done, staging.size());
        std::memcpy(staging.mapped(), static_cast<const char*>(src) + done, n);
        ctx.run([&](VkCommandBuffer cmd) {
            const VkBufferCopy region{0, offset + done, n};
            vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
        });
        done += n;
    }
}

void download(Context& ctx, Buffer& staging, const Buffer& src, VkDeviceSize offset, void* dst,
              std::size_t bytes) {
    reserve(ctx, staging, std::min<VkDeviceSize>(bytes, kStagingChunk), Memory::Readback);
    for (std::size_t done = 0; done < bytes;) {
        const std::size_t n = std::min<std::size_t>(bytes - done, staging.size());
        ctx.run([&](VkCommandBuffer cmd) {
            const VkBufferCopy region{offset + done, 0, n};
            vkCmdCopyBuffer(cmd, src.handle(), staging.handle(), 1, &region);
            memory_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
        });
        std::memcpy(static_cast<char*>(dst) + done, staging.mapped(), n);
        done += n;
    }
}

}  // namespace hillshadow::vulkan
