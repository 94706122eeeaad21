// The host's view of the shaders' interface: the shared constants and records
// (shader_constants.h), checked against core/smap.hpp, and the push-constant blocks, which
// mirror the `Push` blocks of shaders/*.comp member for member. Every block puts its 8-byte
// members (device addresses, doubles) first, so std430 and C++ lay them out alike.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

#include "core/horizon.hpp"
#include "core/smap.hpp"
#include "vulkan/shader_constants.h"

namespace hillshadow::vulkan {

namespace sc = shader;

static_assert(sc::kEpsilonU == core::kEpsilonU, "shader_constants.h is out of sync with core/smap.hpp");
static_assert(sc::kColumnOffset == core::kColumnOffset, "shader_constants.h is out of sync with core/smap.hpp");
static_assert(sc::kExtraColumns == core::kExtraColumns, "shader_constants.h is out of sync with core/smap.hpp");
static_assert(sc::kNoLink == core::kNoLine, "shader_constants.h is out of sync with core/smap.hpp");
static_assert(sc::kMaxCuts == core::LinePlan::kMaxCuts, "shader_constants.h is out of sync with core/smap.hpp");
static_assert(sc::kHorizonPad == core::ShearedPyramid::kPad, "shader_constants.h is out of sync with core/horizon.hpp");
static_assert(sc::kBandOfSlope == core::kBandOfSlope && sc::kBandOfHeights == core::kBandOfHeights,
              "shader_constants.h is out of sync with core/horizon.hpp");
static_assert(sizeof(int) == 4, "GLSL int is 32 bits");
// std430: the record's members at their natural alignment, the array stride its size.
static_assert(offsetof(sc::LineRecord, t) == 8 && offsetof(sc::LineRecord, floor_luv) == 8 * (1 + 4 * sc::kMaxCuts) &&
                  sizeof(sc::LineRecord) == 8 * (1 + 4 * sc::kMaxCuts) + 4 * (4 + 3 * sc::kMaxCuts),
              "LineRecord must have its std430 layout");

/// shaders/canonical.comp
struct TransformPush {
    VkDeviceAddress dem, grid;
    std::int32_t width, height, W, N;
    std::int32_t transpose, flip_u, flip_v;
};

/// shaders/smap_links.comp
struct SweepPush {
    VkDeviceAddress grid, lines, floor_luv, next, stack_q, stack_v, depth, status;
    double s, delta;
    std::int32_t W, N, stride, min_beam;
    std::uint32_t slots, capacity;
    std::int32_t list_offset, from_list;
    std::int32_t band_begin, band_end;
};

/// shaders/query.comp
struct QueryPush {
    VkDeviceAddress grid, floor_luv, next, mask, status;
    double Lu, s, above_ground;
    std::int32_t width, height, W, N, stride;
    std::int32_t transpose, flip_u, flip_v;
    std::uint32_t words;
};

/// shaders/horizon.comp
struct HorizonPush {
    VkDeviceAddress grid, shift, frac, up_to, levels, offsets, rays, status;
    double above_ground, highest;
    std::int32_t W, N, u0, v0, rect_W, rect_N;
    std::int32_t F, columns, stride, first_level_and_top;
};

/// shaders/arithmetic_check.comp
struct ArithmeticPush {
    VkDeviceAddress a, b, results;
    std::uint32_t count;
};

static_assert(offsetof(HorizonPush, W) == 80 && sizeof(HorizonPush) == 120,
              "HorizonPush must match its GLSL declaration");
static_assert(offsetof(TransformPush, width) == 16 && offsetof(SweepPush, W) == 80 && offsetof(QueryPush, width) == 64,
              "push-constant blocks must match their GLSL declarations");

}  // namespace hillshadow::vulkan
