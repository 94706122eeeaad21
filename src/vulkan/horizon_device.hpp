// The horizon walk on a Vulkan device (shaders/horizon.comp): for every grid point of a
// canonical rectangle, the highest sample of its ray, found with the CPU's samples and skips.
// What the host does with it (cpu/horizon.cpp) keeps every bit the CPU's:
//  * a point whose `tie` is set had two samples too close to order without dividing: the host
//    casts its ray itself (core::horizon_row over that one point);
//  * otherwise its slope is rise / k, divided on the host as the CPU divides;
//  * the candidates' bounds (nearest, tallest) cover at least the CPU's candidates, so the
//    angle's shortcut (cpu/horizon.cpp, angle_beyond_rounding) is never surer than on the
//    CPU; where it is unsure, the host casts the ray.
// Without Vulkan in the build, the constructor throws Error. No Vulkan types here, so the CPU
// room includes it in every build.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/horizon.hpp"

namespace hillshadow::vulkan {

/// One grid point's ray as the device found it, in the device's own layout (four doubles, so
/// that the host reads the rays straight into a vector of them).
struct DeviceRay {
    double rise = 0;     ///< h - w of the highest sample (its slope is rise / k)
    double signed_k = 0; ///< its line distance k; negative: a tie; 0: no valid sample (or nodata)
    double nearest = 0;  ///< the least k of the samples kept above the band's (lowered) floor
    double tallest = 0;  ///< their highest |h|
    /// Another sample's slope is within rounding of this one's: the host casts the ray.
    bool tie() const { return signed_k < 0; }
    double k() const { return signed_k < 0 ? -signed_k : signed_k; }
};
static_assert(sizeof(DeviceRay) == 4 * sizeof(double), "DeviceRay is the device's four doubles per point");

/// The canonical rectangle [u0, u0 + W) x [v0, v0 + N) of a frame's grid.
struct PointRect {
    int u0 = 0, v0 = 0, W = 0, N = 0;
};

class HorizonDevice {
public:
    /// device_index: a VulkanDeviceInfo::index, or -1 for the best device.
    /// @exception Error no usable device, or Vulkan not in this build.
    explicit HorizonDevice(int device_index);
    ~HorizonDevice();
    HorizonDevice(const HorizonDevice&) = delete;
    HorizonDevice& operator=(const HorizonDevice&) = delete;

    /// Puts a frame's grid g on the device, with its sheared pyramid and line steps as the
    /// sweep builds them: what rays() walks until the next load.
    /// @exception Error device failure, or a grid too large for 32-bit indices.
    void load(const core::CanonicalGrid& g, const core::LineSteps& steps, const core::ShearedPyramid& pyramid);

    /// The rays of rect's points over the loaded grid, each point at its cell's height +
    /// above_ground, into out (row-major in the rectangle). The host takes a large grid's
    /// points a band of rows at a time, so that their rays (32 bytes each) stay bounded.
    /// @exception Error nothing loaded, a device failure, or a loop the device cut short.
    void rays(const PointRect& rect, double above_ground, std::vector<DeviceRay>& out);

    std::string device_name() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hillshadow::vulkan
