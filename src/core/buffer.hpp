// Buffers that are written whole before they are read: no zero fill on allocation.
//
// A std::vector<T> value-initialises what it allocates, on the allocating thread: for the
// canonical grid and the SMap links of a 2048^2 DEM that is 32 MB of zeros written on one
// core, and on a fresh allocation the first touch of every page (the kernel's own zeroing)
// with it, before the parallel passes overwrite every element anyway. With this allocator
// resize() leaves trivial elements uninitialised, so the pages are first touched by the
// threads that fill them. Only for buffers whose every element is written before any is read.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace hillshadow::core {

template <typename T>
struct UninitializedAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <typename U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}

    /// Default-initialisation: nothing at all for a trivial type.
    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

template <typename T>
using Buffer = std::vector<T, UninitializedAllocator<T>>;

}  // namespace hillshadow::core
