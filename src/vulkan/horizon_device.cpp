#include "vulkan/horizon_device.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>

#include "hillshadow/error.hpp"
#include "vulkan/arithmetic_check.hpp"
#include "vulkan/buffer.hpp"
#include "vulkan/context.hpp"
#include "vulkan/pipeline.hpp"
#include "vulkan/shader_interface.hpp"

namespace hillshadow::vulkan {

namespace {

/// -inf (a block without a valid cell) as the most negative float: the shader never relies
/// on the device keeping infinities (Vulkan makes that optional), and a rise from it is still
/// below every floor it is compared with.
float finite_low(float x) { return x == -INFINITY ? -FLT_MAX : x; }

template <typename T>
std::size_t bytes_of(const std::vector<T>& v) {
    return v.size() * sizeof(T);
}

}  // namespace

struct HorizonDevice::Impl {
    Context ctx;
    ComputePipeline walk;
    Buffer grid, shift, frac, up_to, levels, offsets, rays, status;
    Buffer upload_staging, readback_staging;
    HorizonPush push{};   ///< the loaded grid's part of the push constants
    bool loaded = false;
    explicit Impl(int device_index)
        : ctx(device_index), walk(ctx, horizon_spirv(), sc::kHorizonGroupSize, sizeof(HorizonPush)) {
        check_double_arithmetic(ctx);  // the walk's premise (shaders/horizon.comp), before it runs
    }

    template <typename T>
    void put(Buffer& dst, const std::vector<T>& v) {
        const std::size_t bytes = std::max<std::size_t>(bytes_of(v), sizeof(T));
        reserve(ctx, dst, bytes, Memory::Device);
        if (!v.empty()) upload(ctx, upload_staging, dst, 0, v.data(), bytes_of(v));
    }
};

HorizonDevice::HorizonDevice(int device_index) : impl_(std::make_unique<Impl>(device_index)) {}
HorizonDevice::~HorizonDevice() = default;

std::string HorizonDevice::device_name() const { return impl_->ctx.physical().name; }

void HorizonDevice::load(const core::CanonicalGrid& g, const core::LineSteps& steps,
                         const core::ShearedPyramid& pyramid) {
    Impl& m = *impl_;
    m.loaded = false;
    if (std::uint64_t(g.W) * std::uint64_t(g.N) >= std::numeric_limits<std::uint32_t>::max())
        throw Error("Vulkan: the grid is too large for the Vulkan horizon (more than 2^32 cells)");
    if (steps.shift.size() < std::size_t(g.N) || pyramid.up_to.size() != std::size_t(g.N))
        throw Error("Vulkan horizon: the line steps or the pyramid do not match the grid");

    // The grid in one block, rows in canonical order: as it is when its rows follow one another
    // (a copy, or a view that keeps the original's order), else copied (a view's rows may run
    // backwards).
    if (!g.view || g.view_step == g.W) {
        const std::size_t bytes = std::size_t(g.W) * std::size_t(g.N) * sizeof(float);
        reserve(m.ctx, m.grid, bytes, Memory::Device);
        upload(m.ctx, m.upload_staging, m.grid, 0, g.row(0), bytes);
    } else {
        std::vector<float> cells(std::size_t(g.W) * std::size_t(g.N));
#pragma omp parallel for schedule(static)
        for (int v = 0; v < g.N; ++v)
            std::memcpy(cells.data() + std::size_t(v) * std::size_t(g.W), g.row(v), sizeof(float) * std::size_t(g.W));
        m.put(m.grid, cells);
    }
    std::vector<std::int32_t> shift(steps.shift.begin(), steps.shift.begin() + g.N);
    m.put(m.shift, shift);
    m.put(m.frac, std::vector<double>(steps.frac.begin(), steps.frac.begin() + g.N));
    std::vector<float> up_to(pyramid.up_to.size());
    std::transform(pyramid.up_to.begin(), pyramid.up_to.end(), up_to.begin(), finite_low);
    m.put(m.up_to, up_to);
    std::vector<float> levels;
    std::vector<std::int32_t> offsets;
    for (const std::vector<float>& level : pyramid.levels) {
        offsets.push_back(std::int32_t(levels.size()));
        std::transform(level.begin(), level.end(), std::back_inserter(levels), finite_low);
    }
    if (levels.size() >= std::numeric_limits<std::uint32_t>::max())
        throw Error("Vulkan: the grid is too large for the Vulkan horizon (its pyramid)");
    m.put(m.levels, levels);
    m.put(m.offsets, offsets);
    reserve(m.ctx, m.status, 2 * sizeof(std::int32_t), Memory::Device);

    HorizonPush& push = m.push;
    push = HorizonPush{};
    push.grid = m.grid.address();
    push.shift = m.shift.address();
    push.frac = m.frac.address();
    push.up_to = m.up_to.address();
    push.levels = m.levels.address();
    push.offsets = m.offsets.address();
    push.status = m.status.address();
    push.highest = double(g.max_height);
    push.W = g.W;
    push.N = g.N;
    push.F = pyramid.F;
    push.columns = pyramid.columns;
    push.stride = pyramid.stride;
    push.first_level_and_top = pyramid.levels.empty() ? pyramid.first_level | (pyramid.first_level - 1) << 16
                                                      : pyramid.first_level | pyramid.top_level() << 16;
    m.loaded = true;
}

void HorizonDevice::rays(const PointRect& rect, double above_ground, std::vector<DeviceRay>& out) {
    Impl& m = *impl_;
    if (!m.loaded) throw Error("Vulkan horizon: no grid loaded");
    const std::size_t points = std::size_t(rect.W) * std::size_t(rect.N);
    out.resize(points);  // every element downloaded below
    if (points == 0) return;
    if (4 * std::uint64_t(points) >= std::numeric_limits<std::uint32_t>::max())
        throw Error("Vulkan: too many points for one Vulkan horizon dispatch (more than 2^30)");
    reserve(m.ctx, m.rays, points * sizeof(DeviceRay), Memory::Device);
    HorizonPush push = m.push;
    push.rays = m.rays.address();
    push.above_ground = above_ground;
    push.u0 = rect.u0;
    push.v0 = rect.v0;
    push.rect_W = rect.W;
    push.rect_N = rect.N;
    m.ctx.run([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, m.status.handle(), 0, 2 * sizeof(std::int32_t), 0);
        memory_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
        m.walk.dispatch(cmd, push, points);
    });
    std::int32_t status[2] = {0, 0};
    download(m.ctx, m.readback_staging, m.status, 0, status, sizeof status);
    if (status[sc::kStatusLoopCut] != 0)
        throw Error("Vulkan: " + m.ctx.physical().name +
                    " ended a shader loop before its bound (a driver limit); no exact horizon");
    download(m.ctx, m.readback_staging, m.rays, 0, out.data(), points * sizeof(DeviceRay));
}

}  // namespace hillshadow::vulkan
