// The compute shaders, compiled by glslc at build time and embedded as SPIR-V words.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hillshadow::vulkan {

struct Spirv {
    const std::uint32_t* words;
    std::size_t count;
};

Spirv canonical_spirv();   ///< shaders/canonical.comp
Spirv smap_links_spirv();  ///< shaders/smap_links.comp
Spirv query_spirv();       ///< shaders/query.comp
Spirv horizon_spirv();     ///< shaders/horizon.comp
Spirv arithmetic_check_spirv();  ///< shaders/arithmetic_check.comp

}  // namespace hillshadow::vulkan
