// The Vulkan SMap engine behind hillshadow::VulkanShadowEngine. What runs where:
//   host:   per-light geometry (core::make_geometry: cut plans, tolerance; O(N)), the DEM's
//           height range (once per DEM), sizing and submission;
//   device: the canonical transform (once per DEM and octant), Pass0 + NextV (one invocation
//           per beam), the per-pixel query writing the mask in the original layout.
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

/// Stack entries per beam in the first sweep; deeper beams are swept again (exactly) with a
/// stack of N entries. Most beams of real terrain stay far below this.
inline constexpr std::uint32_t kDefaultStackCapacity = 256;

class Engine {
public:
    /// @exception Error as VulkanShadowEngine's constructor.
    Engine(int device_index, int threads_hint);

    /// As VulkanShadowEngine::compute.
    void compute(const std::vector<float>& heights, int width, int height, const CanonicalLight& light,
                 std::vector<std::uint8_t>& mask);

    std::string device_name() const { return ctx_.physical().name; }
    const VulkanTimings& timings() const { return timings_; }

    // --- For the tests -------------------------------------------------------------------
    /// The links of the last light (canonical layout, geometry().stride x N), as core::SMap::next.
    std::vector<std::int32_t> download_links();
    const core::SMapGeometry& geometry() const { return geo_; }
    /// Beams of the last light that outgrew the first sweep's stack.
    std::uint32_t overflowed_beams() const { return overflowed_; }
    void set_stack_capacity(std::uint32_t entries) { capacity_ = entries > 0 ? entries : 1; }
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
    void resweep_overflowed(SweepPush push, std::uint32_t count);
    void run_query(const CanonicalLight& light, std::vector<std::uint8_t>& mask);

    Context ctx_;
    ComputePipeline transform_, sweep_, query_;
    int threads_;
    std::uint32_t capacity_ = kDefaultStackCapacity;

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
    Buffer lines_, floor_luv_, next_, stack_, overflow_, mask_;
    Buffer upload_, readback_;  // staging
    std::uint32_t overflowed_ = 0;
    VulkanTimings timings_;
};

}  // namespace hillshadow::vulkan
