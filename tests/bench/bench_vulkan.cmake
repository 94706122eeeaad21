# The Vulkan backend against the CPU path (not a test): run by scripts/gpu-bench.sh.
add_executable(hillshadow_bench_vulkan ${CMAKE_SOURCE_DIR}/tests/bench/bench_vulkan.cpp)
target_include_directories(hillshadow_bench_vulkan PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests/unit)
target_link_libraries(hillshadow_bench_vulkan PRIVATE hillshadow_lib)
