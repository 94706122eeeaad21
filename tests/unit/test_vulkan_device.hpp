// Whether the Vulkan tests can run: they skip without a usable device, unless
// HILLSHADOW_REQUIRE_VULKAN=1 (CI, where lavapipe must be found), when they fail instead.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "hillshadow/vulkan.hpp"

namespace hillshadow::test {

inline bool vulkan_required() {
    const char* v = std::getenv("HILLSHADOW_REQUIRE_VULKAN");
    return v && std::strcmp(v, "1") == 0;
}

/// In a fixture's SetUp: skips (or fails, when required) the test without a Vulkan device.
#define HILLSHADOW_NEED_VULKAN()                                                          \
    do {                                                                                  \
        if (!::hillshadow::vulkan_available()) {                                          \
            if (::hillshadow::test::vulkan_required())                                    \
                FAIL() << "HILLSHADOW_REQUIRE_VULKAN=1 but no usable Vulkan device";      \
            GTEST_SKIP() << "no usable Vulkan device (HILLSHADOW_REQUIRE_VULKAN=1 fails)"; \
        }                                                                                 \
    } while (0)

}  // namespace hillshadow::test
