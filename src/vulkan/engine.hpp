// The Vulkan SMap engine behind hillshadow::VulkanShadowEngine. What runs where:
//   host:   the DEM's fingerprint (every call) and height range (once per DEM), per-light
//           geometry (core::make_geometry: cut plans, tolerance; O(N)), sizing, submission;
//   device: the canonical transform (once per DEM and octant), Pass0 + NextV (one invocation
//           per beam, one dispatch per band of kSweepBandLines lines), the per-pixel query
//           writing the mask in the original layout.
// After each pass the host reads two status words: beams whose stack overflowed (swept again
// exactly) and whether the device cut a loop short (an Error: no inexact mask ever leaves).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/smap.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/vulkan.hpp"
#include "vulkan/buffer.hpp"
#include "vulkan/context.hpp"
#include "vulkan/pipeline.hpp"
#include "vulkan/shader_interface.hpp"

namespace hillshadow::vulkan {

/// Lines per sweep dispatch. Bounds the loop iterations of one invocation (about 100 per
/// element on the slowest path, so some 26 000 here): llvmpipe ends every invocation's loops
/// after 65 535 iterations in all, and a short dispatch also stays clear of GPU watchdogs.
inline constexpr int kSweepBandLines = 256;

/// Stack entries per beam in the first sweep; deeper beams are swept again (exactly) with a
/// stack of N entries. Most beams of real terrain stay far below this.
inline constexpr std::uint32_t kDefaultStackCapacity = 256;

class Engine {
public:
    /// @exception Error as VulkanShadowEngine's constructor.
    Engine(int device_index, int threads_hint);

    /// As VulkanShadowEngine::compute.
    void compute(const std::vector<float>& heights, int width, int height, const CanonicalLight& light,
                 std::vector<std::uint8_t>& mask, double above_ground = 0.0);

    std::string device_name() const { return ctx_.physical().name; }
    const VulkanTimings& timings() const { return timings_; }

    // --- For the tests -------------------------------------------------------------------
    /// The links of the last light (canonical layout, geometry().stride x N), as core::SMap::next.
    std::vector<std::int32_t> download_links();
    const core::SMapGeometry& geometry() const { return geo_; }
    /// Beams of the last light that outgrew the first sweep's stack.
    std::uint32_t overflowed_beams() const { return overflowed_; }
    void set_stack_capacity(std::uint32_t entries) { capacity_ = entries > 0 ? entries : 1; }
    /// Lines per sweep dispatch (default kSweepBandLines).
    void set_sweep_band_lines(int lines) { band_lines_ = lines > 0 ? lines : 1; }
    /// Makes every dispatch beyond `groups` workgroups use the y dimension (a large grid's path).
    void limit_groups_x(std::uint32_t groups) {
        transform_.limit_groups_x(groups);
        sweep_.limit_groups_x(groups);
        query_.limit_groups_x(groups);
    }

private:
    void load_dem(const std::vector<float>& heights, int width, int height);
    void make_canonical(const Octant& octant);
    void build_links(const core::RayLight& ray);
    void sweep_in_bands(VkCommandBuffer cmd, SweepPush push) const;
    void resweep_overflowed(SweepPush push, std::uint32_t count);
    void record_status_copy(VkCommandBuffer cmd) const;
    void fetch_status();
    void run_query(const CanonicalLight& light, std::vector<std::uint8_t>& mask, double above_ground);

    Context ctx_;
    ComputePipeline transform_, sweep_, query_;
    int threads_;
    std::uint32_t capacity_ = kDefaultStackCapacity;
    int band_lines_ = kSweepBandLines;

    // The resident DEM (original layout), its valid height range, its canonical copy.
    const float* dem_key_ = nullptr;
    std::size_t dem_size_ = 0;
    std::uint64_t dem_fingerprint_ = 0;
    int width_ = 0, height_ = 0;
    bool dem_has_valid_ = false;
    float dem_lo_ = 0, dem_hi_ = 0;
    bool have_grid_ = false;
    Octant octant_;
    int W_ = 0, N_ = 0;
    Buffer dem_, grid_;

    // The SMap of the last light and the buffers reused from light to light.
    core::SMapGeometry geo_;
    Buffer lines_, floor_luv_, next_, stack_, depth_, status_, mask_;
    Buffer upload_, readback_;  // staging
    std::uint32_t overflowed_ = 0;
    std::int32_t status_words_[2] = {0, 0};  ///< kStatusOverflowCount, kStatusLoopCut
    VulkanTimings timings_;
};

}  // namespace hillshadow::vulkan
