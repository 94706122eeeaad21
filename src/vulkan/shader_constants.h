// Constants and records shared by the Vulkan host code (C++) and the compute shaders (GLSL 450),
// so that both sides agree on the SMap layout, the tolerances and the record layouts. The SMap
// values mirror core/smap.hpp; vulkan/shader_interface.hpp checks them with static_asserts.
//
// Written in the common subset of C++20 and GLSL: `int` is 32 bits on both sides, double
// constants are ratios of integers (GLSL would read a plain literal such as 1e-7 as a float;
// a correctly rounded quotient of two exact integers is the same double as the literal), and
// records hold only double and int members, 8-byte members first, so their std430 layout is
// their C++ layout.
#ifndef HILLSHADOW_VULKAN_SHADER_CONSTANTS_H
#define HILLSHADOW_VULKAN_SHADER_CONSTANTS_H

#ifdef __cplusplus
#define HS_CONST inline constexpr
namespace hillshadow::vulkan::shader {
#else
#define HS_CONST const
#endif

// --- The SMap (core/smap.hpp) ------------------------------------------------------------
HS_CONST double kEpsilonU = double(1) / double(10000000);  // 1e-7: segment widening in u
HS_CONST int kColumnOffset = 3;
HS_CONST int kExtraColumns = 5;
// The device's links are line indices (4 bytes), -1 for none: core::kNoLine. The CPU stores
// distances of 2 bytes (core::Link); the two agree through core::linked_line.
HS_CONST int kNoLink = -1;
HS_CONST int kMaxCuts = 8;  // core::LinePlan::kMaxCuts
// Slack in the piece parameter lambda of the exact silhouette test ("Black when in doubt");
// the literal 1e-9 of core/smap_classify.cpp.
HS_CONST double kLambdaSlack = double(1) / double(1000000000);
// At most 2 cut points per line and 2 segment ends, plus room as in core/smap_classify.cpp.
HS_CONST int kMaxSilhouetteCuts = 11;

// --- Shader-only conventions --------------------------------------------------------------
// Stand-in for infinity in the q bounds: larger than any |q| a float DEM can produce
// (3.4e38 + s*N) and absorbing every such addend, so comparisons decide as with +-inf without
// relying on the device preserving infinities (Vulkan makes that optional).
HS_CONST double kHuge = double(1e38) * double(1e38);

// The status words the sweep and the query write (the host reads them after each pass):
// how many beams outgrew their stack and which, and whether the device ended a loop before
// its bound (llvmpipe stops every invocation after 65535 loop iterations in all; the host then
// reports an error rather than return a wrong mask).
HS_CONST int kStatusOverflowCount = 0;
HS_CONST int kStatusLoopCut = 1;
HS_CONST int kStatusOverflowList = 2;  // beams from here on

// --- Workgroup sizes (passed to the pipelines as specialization constant 0) ---------------
HS_CONST int kTransformGroupSize = 256;
HS_CONST int kSweepGroupSize = 64;  // one invocation per beam
HS_CONST int kQueryGroupSize = 128;  // one invocation per 4 mask bytes
HS_CONST int kPixelsPerQueryInvocation = 4;
HS_CONST int kHorizonGroupSize = 64;  // one invocation per grid point

// --- The horizon walk (core/horizon.hpp) -------------------------------------------------
HS_CONST int kHorizonPad = 2;  // core::ShearedPyramid::kPad: readable columns either side
// core::horizon_band's terms: 1e-6 of the slope, 1e-12 of the heights.
HS_CONST double kBandOfSlope = double(1) / double(1000000);
HS_CONST double kBandOfHeights = double(1) / double(1000000) / double(1000000);

// --- Per-line geometry of one light (from core::make_geometry), one record per canonical row.
// interior_lo <= beam < interior_hi: the element is classified by the fast path of
// core::classify_block (three segments inside the map); empty on the first and last lines.
struct LineRecord {
    double luv;                        // Lu * v
    double t[kMaxCuts];                // cut points of the segment, as core::LinePlan::t
    double weight[kMaxCuts * 3];       // [cut * 3 + line k]: LinePlan::weight[cut][k]
    int floor_luv;                     // floor(Lu * v)
    int cuts;                          // LinePlan::cuts
    int interior_lo;
    int interior_hi;
    int cell[kMaxCuts * 3];            // [cut * 3 + line k]: LinePlan::cell[cut][k]
};

#ifdef __cplusplus
}  // namespace hillshadow::vulkan::shader
#endif
#undef HS_CONST

#endif  // HILLSHADOW_VULKAN_SHADER_CONSTANTS_H
