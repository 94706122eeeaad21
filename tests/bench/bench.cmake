# Benchmark programs (not tests): run by scripts/bench.sh.
add_executable(hillshadow_bench_smap ${CMAKE_SOURCE_DIR}/tests/bench/bench_smap.cpp)
target_include_directories(hillshadow_bench_smap PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests/unit)
target_link_libraries(hillshadow_bench_smap PRIVATE hillshadow_lib)
if(HILLSHADOW_VULKAN)
  include(${CMAKE_CURRENT_LIST_DIR}/bench_vulkan.cmake)
endif()
