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
# hillshadow's horizons against WhiteboxTools' horizon_angle (tests/cli/wbt_horizon_compare.py,
# whitebox-workflows in .oracle-venv: the test fails, never skips, without it): 12 directions
# on the same crop, the agreement printed as "wbt: ..." lines; equal along the axes at every
# pixel, never higher than horizon_angle, whose samples include hillshadow's.
add_test(NAME cli.wbt_horizon_compare COMMAND sh -c "test -x \"$1\" || { echo \"no $1: run scripts/install-deps.sh\"; exit 1; }; exec \"$@\""
         oracle ${CMAKE_SOURCE_DIR}/.oracle-venv/bin/python ${CMAKE_SOURCE_DIR}/tests/cli/wbt_horizon_compare.py ${HS} ${OUT}
         ${HILLSHADOW_SHARED_DEM_DIR})
set_tests_properties(cli.wbt_horizon_compare PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
