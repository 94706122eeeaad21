#include "vulkan/engine.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/canonical.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"
#include "vulkan/arithmetic_check.hpp"
#include "vulkan/line_records.hpp"

namespace hillshadow::vulkan {

namespace {

using Clock = std::chrono::steady_clock;

// The query packs 4 mask bytes into a word, which the host copies out as bytes.
static_assert(std::endian::native == std::endian::little, "the mask words are unpacked as little-endian bytes");

/// Device memory for the stacks of the beams swept again (per batch of beams).
constexpr std::uint64_t kResweepStackBytes = std::uint64_t(256) << 20;
constexpr std::uint64_t kStackEntryBytes = sizeof(double) + sizeof(std::int32_t);

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// The shaders index every buffer with 32-bit unsigned integers.
void require_32bit_indices(std::uint64_t elements) {
    if (elements >= std::numeric_limits<std::uint32_t>::max())
        throw Error("Vulkan: the DEM is too large for the Vulkan backend (more than 2^32 SMap elements)");
}

/// A 64-bit fingerprint of the heights' bits and positions (splitmix64 of each 8-byte word
/// and its index, combined by xor): one parallel pass over the DEM, far cheaper than an upload.
std::uint64_t fingerprint(const std::vector<float>& heights, int threads) {
    const auto mix = [](std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    };
    const std::ptrdiff_t words = std::ptrdiff_t(heights.size() / 2);
    const char* bytes = reinterpret_cast<const char*>(heights.data());
    std::uint64_t acc = mix(heights.size());
#pragma omp parallel for num_threads(threads) reduction(^ : acc)
    for (std::ptrdiff_t i = 0; i < words; ++i) {
        std::uint64_t w;
        std::memcpy(&w, bytes + 8 * i, 8);
        acc ^= mix(w + 0x9e3779b97f4a7c15ULL * std::uint64_t(i + 1));
    }
    if (heights.size() % 2) acc ^= mix(std::bit_cast<std::uint32_t>(heights.back()) + 0x632be59bd9b4e019ULL);
    return acc;
}

}  // namespace

Engine::Engine(int device_index, int threads_hint)
    : ctx_(device_index),
      transform_(ctx_, canonical_spirv(), sc::kTransformGroupSize, sizeof(TransformPush)),
      sweep_(ctx_, smap_links_spirv(), sc::kSweepGroupSize, sizeof(SweepPush)),
      query_(ctx_, query_spirv(), sc::kQueryGroupSize, sizeof(QueryPush)),
      threads_(threads_hint > 0 ? threads_hint : omp_get_max_threads()) {
    check_double_arithmetic(ctx_);  // the exact shaders' premise, before any of them runs
}

void Engine::compute(const std::vector<float>& heights, int width, int height, const CanonicalLight& light,
                     std::vector<std::uint8_t>& mask, double above_ground) {
    if (width <= 0 || height <= 0 || heights.size() != std::size_t(width) * std::size_t(height))
        throw Error("shadow_mask: the height grid does not match its size");
    const Clock::time_point t0 = Clock::now();
    timings_ = {};
    if (light.below_horizon) {  // as the CPU: every valid pixel in shadow
        mask.resize(heights.size());
        for (std::size_t i = 0; i < heights.size(); ++i)
            mask[i] = std::isnan(heights[i]) ? kMaskNodata : kMaskShadow;
        timings_.total_ms = ms_since(t0);
        return;
    }
    load_dem(heights, width, height);
    if (!have_grid_ || octant_ != light.octant) make_canonical(light.octant);
    timings_.prepare_ms = ms_since(t0);

    const Clock::time_point t1 = Clock::now();
    build_links(core::RayLight{light.Lu, light.s});
    timings_.build_ms = ms_since(t1);
    run_query(light, mask, above_ground);
    timings_.total_ms = ms_since(t0);
}

// The same vector again (same data, size, dimensions and contents) keeps the resident DEM. The
// contents are checked too: a freed vector's address is soon reused by a different DEM.
void Engine::load_dem(const std::vector<float>& heights, int width, int height) {
    const std::uint64_t print = fingerprint(heights, threads_);
    if (heights.data() == dem_key_ && heights.size() == dem_size_ && width == width_ && height == height_ &&
        print == dem_fingerprint_)
        return;
    dem_key_ = nullptr;  // until the upload has succeeded
    have_grid_ = false;
    const int longest = std::max(width, height);
    require_32bit_indices(std::uint64_t(longest + sc::kExtraColumns) * std::uint64_t(longest));
    const std::size_t bytes = heights.size() * sizeof(float);
    reserve(ctx_, dem_, bytes, Memory::Device);
    reserve(ctx_, grid_, bytes, Memory::Device);
    upload(ctx_, upload_, dem_, 0, heights.data(), bytes);

    // The range of the valid heights, which is all core::make_geometry reads of the grid.
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    const std::ptrdiff_t n = std::ptrdiff_t(heights.size());
#pragma omp parallel for num_threads(threads_) reduction(min : lo) reduction(max : hi)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const float h = heights[std::size_t(i)];
        if (std::isnan(h)) continue;
        lo = std::min(lo, h);
        hi = std::max(hi, h);
    }
    dem_has_valid_ = lo <= hi;
    dem_lo_ = lo;
    dem_hi_ = hi;
    dem_key_ = heights.data();
    dem_size_ = heights.size();
    dem_fingerprint_ = print;
    width_ = width;
    height_ = height;
}

void Engine::make_canonical(const Octant& octant) {
    const core::CanonicalSize c = core::canonical_size(width_, height_, octant);
    const TransformPush push{dem_.address(), grid_.address(), width_, height_, c.W, c.N,
                             octant.transpose, octant.flip_u, octant.flip_v};
    ctx_.run([&](VkCommandBuffer cmd) { transform_.dispatch(cmd, push, std::uint64_t(c.W) * std::uint64_t(c.N)); });
    have_grid_ = true;
    octant_ = octant;
    W_ = c.W;
    N_ = c.N;
}

void Engine::build_links(const core::RayLight& ray) {
    geo_ = geometry_for_range(W_, N_, dem_has_valid_, dem_lo_, dem_hi_, ray);
    const std::uint64_t elements = std::uint64_t(geo_.stride) * std::uint64_t(N_);
    require_32bit_indices(elements);
    const std::vector<shader::LineRecord> records = line_records(geo_);
    const std::size_t record_bytes = records.size() * sizeof(shader::LineRecord);
    const std::size_t luv_bytes = geo_.floor_luv.size() * sizeof(std::int32_t);
    const std::uint32_t beams = std::uint32_t(geo_.max_beam() - geo_.min_beam() + 1);
    const std::uint32_t capacity = std::min<std::uint32_t>(capacity_, std::uint32_t(N_));
    require_32bit_indices(std::uint64_t(beams) * capacity);

    reserve(ctx_, lines_, record_bytes, Memory::Device);
    reserve(ctx_, floor_luv_, luv_bytes, Memory::Device);
    reserve(ctx_, next_, elements * sizeof(std::int32_t), Memory::Device);
    reserve(ctx_, stack_, std::uint64_t(beams) * capacity * kStackEntryBytes, Memory::Device);
    reserve(ctx_, depth_, std::uint64_t(beams) * sizeof(std::int32_t), Memory::Device);
    reserve(ctx_, status_, (sc::kStatusOverflowList + std::uint64_t(beams)) * sizeof(std::int32_t), Memory::Device);
    reserve(ctx_, upload_, record_bytes + luv_bytes, Memory::Upload);
    reserve(ctx_, readback_, sizeof(status_words_), Memory::Readback);
    std::memcpy(upload_.mapped(), records.data(), record_bytes);
    std::memcpy(static_cast<char*>(upload_.mapped()) + record_bytes, geo_.floor_luv.data(), luv_bytes);

    SweepPush push{};
    push.grid = grid_.address();
    push.lines = lines_.address();
    push.floor_luv = floor_luv_.address();
    push.next = next_.address();
    push.stack_q = stack_.address();
    push.stack_v = stack_.address() + std::uint64_t(beams) * capacity * sizeof(double);
    push.depth = depth_.address();
    push.status = status_.address();
    push.s = geo_.light.s;
    push.delta = geo_.delta;
    push.W = W_;
    push.N = N_;
    push.stride = geo_.stride;
    push.min_beam = geo_.min_beam();
    push.slots = beams;
    push.capacity = capacity;
    ctx_.run([&](VkCommandBuffer cmd) {
        const VkBufferCopy records_region{0, 0, record_bytes}, luv_region{record_bytes, 0, luv_bytes};
        vkCmdCopyBuffer(cmd, upload_.handle(), lines_.handle(), 1, &records_region);
        vkCmdCopyBuffer(cmd, upload_.handle(), floor_luv_.handle(), 1, &luv_region);
        vkCmdFillBuffer(cmd, status_.handle(), 0, sizeof(status_words_), 0);
        memory_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
        sweep_in_bands(cmd, push);
        record_status_copy(cmd);
    });
    fetch_status();
    overflowed_ = std::uint32_t(status_words_[sc::kStatusOverflowCount]);
    if (overflowed_ > 0) resweep_overflowed(push, overflowed_);
}

// One dispatch per band of lines, in increasing v: each band continues the stacks the last
// one left.
void Engine::sweep_in_bands(VkCommandBuffer cmd, SweepPush push) const {
    for (int begin = 0; begin < N_; begin += band_lines_) {
        if (begin > 0)
            memory_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
        push.band_begin = begin;
        push.band_end = std::min(N_, begin + band_lines_);
        sweep_.dispatch(cmd, push, push.slots);
    }
}

// The listed beams again, from their first line, each with a stack as deep as the grid (no
// beam has more Black lines), in batches that bound the stack memory.
void Engine::resweep_overflowed(SweepPush push, std::uint32_t count) {
    const std::uint64_t per_beam = std::uint64_t(N_) * kStackEntryBytes;
    const std::uint32_t batch = std::uint32_t(std::clamp<std::uint64_t>(kResweepStackBytes / per_beam, 1, count));
    const Buffer stack(ctx_, batch * per_beam, Memory::Device);
    push.stack_q = stack.address();
    push.stack_v = stack.address() + std::uint64_t(batch) * std::uint64_t(N_) * sizeof(double);
    push.capacity = std::uint32_t(N_);
    push.from_list = 1;
    ctx_.run([&](VkCommandBuffer cmd) {
        for (std::uint32_t first = 0; first < count; first += batch) {
            if (first > 0)  // the next batch reuses the stacks and the depths
                memory_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                               VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
            push.list_offset = std::int32_t(first);
            push.slots = std::min(batch, count - first);
            sweep_in_bands(cmd, push);
        }
        record_status_copy(cmd);
    });
    fetch_status();
}

void Engine::record_status_copy(VkCommandBuffer cmd) const {
    memory_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_READ_BIT);
    const VkBufferCopy region{0, 0, sizeof(status_words_)};
    vkCmdCopyBuffer(cmd, status_.handle(), readback_.handle(), 1, &region);
    memory_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                   VK_ACCESS_HOST_READ_BIT);
}

// A loop the device ended before its bound leaves links or mask bytes unwritten: an error,
// never a mask that differs from the CPU's.
void Engine::fetch_status() {
    std::memcpy(status_words_, readback_.mapped(), sizeof(status_words_));
    if (status_words_[sc::kStatusLoopCut] != 0)
        throw Error("Vulkan: " + ctx_.physical().name +
                    " ended a shader loop before its bound (a driver limit); no exact result");
}

void Engine::run_query(const CanonicalLight& light, std::vector<std::uint8_t>& mask, double above_ground) {
    const std::uint64_t pixels = std::uint64_t(width_) * std::uint64_t(height_);
    const std::uint64_t words = (pixels + sc::kPixelsPerQueryInvocation - 1) / sc::kPixelsPerQueryInvocation;
    reserve(ctx_, mask_, words * sizeof(std::uint32_t), Memory::Device);
    const QueryPush push{grid_.address(), floor_luv_.address(), next_.address(), mask_.address(), status_.address(),
                         light.Lu, light.s, above_ground, width_, height_, W_, N_, geo_.stride,
                         light.octant.transpose, light.octant.flip_u, light.octant.flip_v, std::uint32_t(words)};
    const Clock::time_point t0 = Clock::now();
    ctx_.run([&](VkCommandBuffer cmd) {
        query_.dispatch(cmd, push, words);
        record_status_copy(cmd);
    });
    fetch_status();  // the build left kStatusLoopCut at 0
    timings_.query_ms = ms_since(t0);

    const Clock::time_point t1 = Clock::now();
    mask.resize(std::size_t(pixels));
    download(ctx_, readback_, mask_, 0, mask.data(), mask.size());
    timings_.download_ms = ms_since(t1);
}

std::vector<std::int32_t> Engine::download_links() {
    std::vector<std::int32_t> links(std::size_t(geo_.stride) * std::size_t(geo_.N));
    download(ctx_, readback_, next_, 0, links.data(), links.size() * sizeof(std::int32_t));
    return links;
}

}  // namespace hillshadow::vulkan
