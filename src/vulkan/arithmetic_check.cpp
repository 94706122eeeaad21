#include "vulkan/arithmetic_check.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <vector>

#include "hillshadow/error.hpp"
#include "vulkan/buffer.hpp"
#include "vulkan/pipeline.hpp"
#include "vulkan/shader_interface.hpp"

namespace hillshadow::vulkan {

namespace {

/// The operand pairs: random values with full 53-bit mantissas over the magnitudes the shaders
/// meet (heights, distances, weights and their products: 2^-30 to 2^40, both signs), and pairs
/// whose exact product or sum lies halfway between two doubles (ties to even).
void operands(std::vector<double>& a, std::vector<double>& b) {
    std::mt19937_64 rng(0x6869'6c6c'7368'6164ULL);
    std::uniform_real_distribution<double> mantissa(1.0, 2.0);
    std::uniform_int_distribution<int> exponent(-30, 40);
    const auto random_value = [&] {
        const double v = std::ldexp(mantissa(rng), exponent(rng));
        return rng() & 1 ? -v : v;
    };
    for (int i = 0; i < 4000; ++i) {
        a.push_back(random_value());
        b.push_back(random_value());
    }
    for (int i = 0; i < 64; ++i) {
        // (1 + (2i + 1) 2^-52) x 1.5 = 1.5 + (3i + 1.5) 2^-52: exactly halfway between two
        // doubles, rounded to the even one.
        a.push_back(1.0 + std::ldexp(double(2 * i + 1), -52));
        b.push_back(1.5);
        // 2^e + 2^(e - 53): exactly halfway between 2^e and the next double, rounded to 2^e.
        a.push_back(std::ldexp(1.0, i - 20));
        b.push_back(std::ldexp(1.0, i - 20 - 53));
    }
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

}  // namespace

void check_double_arithmetic(Context& ctx) {
    std::vector<double> a, b;
    operands(a, b);
    const std::uint32_t n = std::uint32_t(a.size());
    const std::size_t bytes = n * sizeof(double);
    // One invocation per pair, in groups the size of the canonical transform's (any size works).
    const ComputePipeline pipeline(ctx, arithmetic_check_spirv(), sc::kTransformGroupSize, sizeof(ArithmeticPush));
    Buffer da(ctx, bytes, Memory::Device), db(ctx, bytes, Memory::Device), out(ctx, 4 * bytes, Memory::Device);
    Buffer staging;
    upload(ctx, staging, da, 0, a.data(), bytes);
    upload(ctx, staging, db, 0, b.data(), bytes);
    const ArithmeticPush push{da.address(), db.address(), out.address(), n};
    ctx.run([&](VkCommandBuffer cmd) { pipeline.dispatch(cmd, push, n); });
    std::vector<double> r(4 * std::size_t(n));
    download(ctx, staging, out, 0, r.data(), 4 * bytes);
    for (std::uint32_t i = 0; i < n; ++i) {
        // -ffp-contract=off: the CPU's own operations, each rounded once.
        const double expected[4] = {a[i] + b[i], a[i] - b[i], a[i] * b[i], std::floor(a[i])};
        static const char* const names[4] = {"+", "-", "*", "floor"};
        for (int k = 0; k < 4; ++k) {
            if (same_bits(r[4 * std::size_t(i) + std::size_t(k)], expected[k])) continue;
            std::ostringstream what;
            what.precision(17);
            what << "Vulkan: " << ctx.physical().name << " does not round double precision as IEEE-754 does (";
            if (k == 3) what << "floor(" << a[i] << ")";
            else what << a[i] << " " << names[k] << " " << b[i];
            what << " gave " << r[4 * std::size_t(i) + std::size_t(k)] << ", not " << expected[k]
                 << "); its results would not be exact";
            throw Error(what.str());
        }
    }
}

}  // namespace hillshadow::vulkan
