# Vulkan backend tests: the device's masks (and links) and horizons against the CPU's, 0
# mismatches. They
# skip without a Vulkan device unless HILLSHADOW_REQUIRE_VULKAN=1 (CI, on lavapipe).
if(HILLSHADOW_VULKAN)
  hillshadow_add_unit_test(hillshadow_vulkan_tests
    tests/unit/test_vulkan.cpp
    tests/unit/test_vulkan_links.cpp
    tests/unit/test_vulkan_above_ground.cpp
    tests/unit/test_vulkan_horizon.cpp
    tests/unit/test_geodesy_support.cpp
  )
  target_link_libraries(hillshadow_vulkan_tests PRIVATE Vulkan::Vulkan)  # engine.hpp's headers
endif()
