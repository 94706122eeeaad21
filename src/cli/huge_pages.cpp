// The executable's allocation policy: large buffers on transparent huge pages.
//
// A run allocates a handful of buffers of the DEM's size (the heights, their canonical copy,
// the SMap, the masks) and touches each page of them once. With 4 KiB pages that is a page
// fault per 4 KiB: on a 2048^2 mask, anonymous page faults took 7% of the CPU time, clearing
// the pages only 1.2% of it (perf). Where the kernel gives huge pages only to regions that
// ask for them (/sys/kernel/mm/transparent_hugepage/enabled = madvise, the default of several
// distributions), every allocation of at least kHugeAllocation bytes asks, with
// madvise(MADV_HUGEPAGE) over its 2 MiB-aligned interior: one fault per 2 MiB. Measured on a
// 2-core Xeon, 2048^2 fBm, best of 9 interleaved: `mask` 0.184 -> 0.163 s (the same effect as
// glibc's GLIBC_TUNABLES=glibc.malloc.hugetlb=1). Where the kernel setting is `always` this
// changes nothing; `never` refuses the advice, which is harmless.
//
// Only the one replaceable ::operator new(size_t) is replaced: the library's array, nothrow
// and sized forms and every delete go through it or straight to free(), and the memory still
// comes from malloc, so nothing else changes (RSS grows by at most a page per buffer).
// The library itself keeps the allocator of whatever program links it. Sanitizer builds keep
// the sanitizer's operator new, which checks that new pairs with delete.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define HILLSHADOW_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define HILLSHADOW_SANITIZED 1
#endif

#ifndef HILLSHADOW_SANITIZED
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kHugeAllocation = std::size_t(4) << 20;

void advise_huge_pages(void* p, std::size_t bytes) {
    const std::uintptr_t begin = (std::uintptr_t(p) + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t end = (std::uintptr_t(p) + bytes) & ~(kHugePage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only
}

}  // namespace

void* operator new(std::size_t bytes) {
    void* p;
    while (!(p = std::malloc(bytes ? bytes : 1))) {  // the standard's new-handler loop
        const std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
    if (bytes >= kHugeAllocation) advise_huge_pages(p, bytes);
    return p;
}
#endif
