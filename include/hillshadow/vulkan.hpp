// hillshadow — the optional Vulkan compute backend.
//
// The SMap of shadow.hpp (Backend::SMap: improved links) on a Vulkan device: the canonical
// transform, Pass0 (classification), NextV (links) and the per-pixel query run as compute
// shaders; the result is exactly hillshadow::shadow_mask's, pixel for pixel (the shaders do
// the sample arithmetic in double precision with the CPU's expressions, no fused operations).
//
// Conventions:
//  * Devices need Vulkan 1.2, shaderFloat64 and bufferDeviceAddress; others are not listed.
//  * The environment variable HILLSHADOW_NO_VULKAN (set, and not "0") switches the backend
//    off: no devices are listed and the engine cannot be created.
//  * A hillshadow built without Vulkan lists no devices, and its engine constructor throws
//    Error("this hillshadow was built without Vulkan").
//  * Errors: hillshadow::Error with a one-line message (no device, initialisation or memory
//    failure, a failed Vulkan call naming its VkResult). The engine checks on the device that
//    every shader loop ran to its bound (llvmpipe silently ends an invocation's loops after
//    65 535 iterations; the work is split so that it does not), so a driver limit gives an
//    Error, never an inexact mask.
//  * Heights are finite or NaN (nodata), as the readers produce them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hillshadow/light.hpp"

namespace hillshadow {

struct VulkanDeviceInfo {
    int index = -1;    ///< the device's position in Vulkan's enumeration (for device_index)
    std::string name;  ///< as the driver reports it
    std::string type;  ///< "discrete", "integrated", "virtual", "cpu" or "other"
};

/// The usable Vulkan devices; empty when Vulkan is unavailable or switched off.
std::vector<VulkanDeviceInfo> vulkan_devices();

/// Whether vulkan_devices() is not empty.
bool vulkan_available();

/// Whether some usable device is a real GPU (discrete or integrated, not a CPU device such as
/// lavapipe): where Backend::Auto, and series' sky view under it, take the device.
bool vulkan_gpu_available();

/// Wall-clock times of the last VulkanShadowEngine::compute, in milliseconds.
struct VulkanTimings {
    double prepare_ms = 0;   ///< DEM upload (a new DEM) and canonical transform (a new octant)
    double build_ms = 0;     ///< the SMap: per-light geometry, Pass0 and NextV on the device
    double query_ms = 0;     ///< the per-pixel query on the device
    double download_ms = 0;  ///< the mask back to the host
    double total_ms = 0;
};

namespace vulkan {
class Engine;
}

/// Shadow masks on one Vulkan device. Keeps the device, the pipelines and the buffers between
/// calls. The DEM stays on the device while compute() receives the same heights again, as in a
/// day series: same data pointer, size, dimensions and contents (a 64-bit fingerprint of the
/// contents, one parallel pass over them, so that a DEM edited in place or a new vector at a
/// freed one's address is uploaded anew). Not thread-safe; one engine per thread.
class VulkanShadowEngine {
public:
    /// device_index: a VulkanDeviceInfo::index, or -1 for the best device (discrete >
    /// integrated > other > cpu). threads_hint: host threads for host-side work (0: all cores).
    /// @exception Error no usable device, Vulkan switched off or not built in, or the device
    ///            failed to initialise.
    explicit VulkanShadowEngine(int device_index = -1, int threads_hint = 0);
    ~VulkanShadowEngine();
    VulkanShadowEngine(VulkanShadowEngine&&) noexcept;
    VulkanShadowEngine& operator=(VulkanShadowEngine&&) noexcept;
    VulkanShadowEngine(const VulkanShadowEngine&) = delete;
    VulkanShadowEngine& operator=(const VulkanShadowEngine&) = delete;

    /// The cast-shadow mask of a width x height DEM (row-major, nodata as NaN) for one light,
    /// written into mask (resized to width*height) in the original layout: exactly
    /// shadow_mask(heights, width, height, light, {Backend::SMap}), every pixel queried at its
    /// height + above_ground (ShadowOptions::above_ground).
    /// @exception Error heights.size() != width*height, or a device failure.
    void compute(const std::vector<float>& heights, int width, int height, const CanonicalLight& light,
                 std::vector<std::uint8_t>& mask, double above_ground = 0.0);

    std::string device_name() const;
    const VulkanTimings& last_timings() const;

private:
    std::unique_ptr<vulkan::Engine> engine_;
};

}  // namespace hillshadow
