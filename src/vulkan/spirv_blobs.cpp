// Embeds the SPIR-V that the build generates from shaders/*.comp (glslc -mfmt=c writes each
// module as a brace-enclosed list of 32-bit words). Nothing generated is kept in the sources.
#include "vulkan/spirv.hpp"

namespace hillshadow::vulkan {

namespace {

constexpr std::uint32_t kCanonical[] =
#include "canonical.spv.inc"
    ;
constexpr std::uint32_t kSmapLinks[] =
#include "smap_links.spv.inc"
    ;
constexpr std::uint32_t kQuery[] =
#include "query.spv.inc"
    ;
constexpr std::uint32_t kHorizon[] =
#include "horizon.spv.inc"
    ;
constexpr std::uint32_t kArithmeticCheck[] =
#include "arithmetic_check.spv.inc"
    ;

template <std::size_t N>
Spirv blob(const std::uint32_t (&words)[N]) {
    return {words, N};
}

}  // namespace

Spirv canonical_spirv() { return blob(kCanonical); }
Spirv smap_links_spirv() { return blob(kSmapLinks); }
Spirv query_spirv() { return blob(kQuery); }
Spirv horizon_spirv() { return blob(kHorizon); }
Spirv arithmetic_check_spirv() { return blob(kArithmeticCheck); }

}  // namespace hillshadow::vulkan
