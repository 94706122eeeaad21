find_package(GTest REQUIRED)
include(GoogleTest)

# Where the shared real-world DEMs live; tests that need them skip cleanly when it is absent.
set(HILLSHADOW_SHARED_DEM_DIR "${CMAKE_SOURCE_DIR}/../shared/data/dem" CACHE PATH
    "Folder of real DEMs used by the tests (skipped when absent)")

include(unit/unit_tests.cmake)
include(cli/cli_tests.cmake)
include(oracle/oracle_tests.cmake)
include(bench/bench.cmake)

# The longest tests, by their measured seconds on a 2-core machine, so that a fresh build's
# ctest --parallel starts them first instead of ending on them (ctest has no timings yet then).
foreach(entry "cli.tiles_geographic_voids;78" "cli.tiles_utm_tiled_tiff;70" "cli.tiles_utm_wedges;62"
              "cli.tiles_sample;59" "cli.horizon_skyview;44" "cli.slurm_tiles;29" "cli.irradiance_pvlib;28"
              "cli.rsun_compare;28" "cli.crs_sweep;28" "cli.relief_matches_gdaldem;19" "cli.full_disk;18")
  list(GET entry 0 name)
  list(GET entry 1 seconds)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${seconds})
  endif()
endforeach()
