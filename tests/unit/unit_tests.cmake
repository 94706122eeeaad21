# GoogleTest suites of the library, one executable per room so that each builds on its own.
function(hillshadow_add_unit_test name)
  list(TRANSFORM ARGN PREPEND "${CMAKE_SOURCE_DIR}/")  # sources are given from the repository root
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE hillshadow_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HILLSHADOW_SHARED_DEM_DIR="${HILLSHADOW_SHARED_DEM_DIR}"
    HILLSHADOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HILLSHADOW_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/io_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/core_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/paper_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/sun_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/geodesy_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/horizon_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/vulkan_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/hillshade_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/nonfinite_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/robust_io_tests.cmake)
