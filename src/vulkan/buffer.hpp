// Device buffers reached by address from the shaders, and the host-visible staging buffers that
// carry data to and from them.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>

#include "vulkan/context.hpp"

namespace hillshadow::vulkan {

enum class Memory {
    Device,    ///< device-local storage, reached by device address; transfer source and target
    Upload,    ///< host-visible, coherent, mapped: staging toward the device
    Readback,  ///< host-visible, coherent (cached when offered), mapped: staging back
};

/// One VkBuffer with its own allocation. Empty when default-constructed.
class Buffer {
public:
    Buffer() = default;
    /// @exception Error allocation failure (the message gives the size and the device).
    Buffer(const Context& ctx, VkDeviceSize bytes, Memory memory);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceAddress address() const { return address_; }  ///< Memory::Device only
    void* mapped() const { return mapped_; }               ///< host kinds only
    VkDeviceSize size() const { return size_; }

private:
    void release() noexcept;

    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceAddress address_ = 0;
    void* mapped_ = nullptr;
    VkDeviceSize size_ = 0;
};

/// Makes buffer hold at least bytes, reallocating (contents lost) when it is smaller.
void reserve(const Context& ctx, Buffer& buffer, VkDeviceSize bytes, Memory memory);

/// Copies bytes from host memory into dst at offset, through staging in chunks.
void upload(Context& ctx, Buffer& staging, const Buffer& dst, VkDeviceSize offset, const void* src,
            std::size_t bytes);

/// Copies bytes of src from offset into host memory, through staging in chunks.
void download(Context& ctx, Buffer& staging, const Buffer& src, VkDeviceSize offset, void* dst,
              std::size_t bytes);

}  // namespace hillshadow::vulkan
