# hillshadow's day beam against GRASS r.sun's (tests/cli/rsun_compare.sh and .py): the same
# day, place and Linke turbidity on a crop of a shared UTM DEM; agreement where both say sunlit
# all day and where the shadows differ, and the model differences, printed as "rsun: ..." lines.
# Included from cli_tests.cmake, with its variables (HS, OUT). Skipped (77) without the shared
# DEMs, or without GRASS (grass-core) unless HILLSHADOW_REQUIRE_TOOLS=1.
add_test(NAME cli.rsun_compare COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/rsun_compare.sh ${HS} ${OUT} ${HILLSHADOW_SHARED_DEM_DIR})
set_tests_properties(cli.rsun_compare PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
