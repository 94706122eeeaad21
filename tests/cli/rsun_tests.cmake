# hillshadow's day beam against GRASS r.sun's (tests/cli/rsun_compare.sh and .py): the same
# day, place and Linke turbidity on a crop of a shared UTM DEM; agreement where both say sunlit
# all day and where the shadows differ, and the model differences, printed as "rsun: ..." lines.
# Included from cli_tests.cmake, with its variables (HS, OUT). Skipped (77) without the shared
# DEMs, or without GRASS (grass-core) unless HILLSHADOW_REQUIRE_TOOLS=1.
add_test(NAME cli.rsun_compare COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/rsun_compare.sh ${HS} ${OUT} ${HILLSHADOW_SHARED_DEM_DIR})
set_tests_properties(cli.rsun_compare PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# hillshadow's horizons against GRASS r.horizon (tests/cli/rhorizon_compare.py): 8 directions
# on the same crop, the agreement printed as "rhorizon: ..." lines, the median bounded.
add_test(NAME cli.rhorizon_compare COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/rhorizon_compare.py ${HS} ${OUT}
         ${HILLSHADOW_SHARED_DEM_DIR})
set_tests_properties(cli.rhorizon_compare PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
