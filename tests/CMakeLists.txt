find_package(GTest REQUIRED)
include(GoogleTest)

# Where the shared real-world DEMs live; tests that need them skip cleanly when it is absent.
set(HILLSHADOW_SHARED_DEM_DIR "${CMAKE_SOURCE_DIR}/../shared/data/dem" CACHE PATH
    "Folder of real DEMs used by the tests (skipped when absent)")

include(unit/unit_tests.cmake)
include(cli/cli_tests.cmake)
include(oracle/oracle_tests.cmake)
include(bench/bench.cmake)
