# Command-line tests, registered with CTest: exit status, one-line messages on stderr, no
# partial outputs, georeferencing checked with gdalinfo (GDAL as the independent client).
set(HS $<TARGET_FILE:hillshadow>)
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(SAMPLE ${CMAKE_SOURCE_DIR}/tests/data/jacksboro_fault_3as.tif)
set(FIX ${CMAKE_CURRENT_BINARY_DIR}/cli_fixtures)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
file(MAKE_DIRECTORY ${OUT})

add_test(NAME cli.fixtures COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/make_fixtures.sh ${SAMPLE} ${FIX})
set_tests_properties(cli.fixtures PROPERTIES FIXTURES_SETUP cli_fixtures)

# hillshadow_cli_test(NAME STATUS STDERR_REGEX ARGS...): runs `hillshadow ARGS`, expects the
# exit status and, for failures, exactly one line on stderr matching the regex and no output
# file (nor temporary file) named ${OUT}/NAME.tif left behind.
function(hillshadow_cli_test name status regex)
  set(checks --status ${status})
  if(NOT status EQUAL 0)
    list(APPEND checks --one-line --absent ${OUT}/${name}.tif)
  endif()
  if(regex)
    list(APPEND checks --stderr ${regex})
  endif()
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${checks} -- ${HS} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED cli_fixtures)
endfunction()

set(LIGHT --azimuth 110 --altitude 8)
# Bad input: status 1 (input or runtime error).
hillshadow_cli_test(missing_input 1 "error: .*no such file" mask ${FIX}/nothing.tif ${OUT}/missing_input.tif ${LIGHT})
hillshadow_cli_test(not_a_raster 1 "error: .*text.tif: not a readable raster" mask ${FIX}/text.tif ${OUT}/not_a_raster.tif ${LIGHT})
hillshadow_cli_test(truncated_tiff 1 "error: .*truncated" mask ${FIX}/truncated.tif ${OUT}/truncated_tiff.tif ${LIGHT})
hillshadow_cli_test(two_bands_without_band 1 "error: .*has 2 bands. choose one with --band" mask ${FIX}/two_bands.tif ${OUT}/two_bands_without_band.tif ${LIGHT})
hillshadow_cli_test(zero_pixel_size 1 "error: .*zero pixel size" mask ${FIX}/zero_pixel.tif ${OUT}/zero_pixel_size.tif ${LIGHT})
hillshadow_cli_test(rotated_transform 1 "error: .*rotated or sheared" mask ${FIX}/rotated.tif ${OUT}/rotated_transform.tif ${LIGHT})
hillshadow_cli_test(missing_output_dir 1 "error: .*cannot write: directory .* does not exist" mask ${SAMPLE} ${OUT}/no/such/dir.tif ${LIGHT})
# Usage errors: status 2.
hillshadow_cli_test(altitude_out_of_range 2 "error: --altitude: .*93.* not in range" mask ${SAMPLE} ${OUT}/altitude_out_of_range.tif --azimuth 110 --altitude 93)
hillshadow_cli_test(altitude_missing 2 "error: --altitude is required" mask ${SAMPLE} ${OUT}/altitude_missing.tif --azimuth 110)
hillshadow_cli_test(pixel_size_on_georeferenced 2 "is georeferenced .*--force-pixel-size" mask ${SAMPLE} ${OUT}/pixel_size_on_georeferenced.tif ${LIGHT} --pixel-size 3)
hillshadow_cli_test(pixel_size_zero 2 "error: --pixel-size: expected X or X,Y" mask ${FIX}/plain_grid.tif ${OUT}/pixel_size_zero.tif ${LIGHT} --pixel-size 0)
hillshadow_cli_test(bad_creation_option 2 "error: -co COMPRESS=ZIP: unknown value" mask ${SAMPLE} ${OUT}/bad_creation_option.tif ${LIGHT} -co COMPRESS=ZIP)
hillshadow_cli_test(unknown_extension 2 "error: cannot tell the output format" mask ${SAMPLE} ${OUT}/unknown_extension.foo ${LIGHT})
hillshadow_cli_test(unknown_option 2 "error: .*--frobnicate" mask ${SAMPLE} ${OUT}/unknown_option.tif ${LIGHT} --frobnicate)
hillshadow_cli_test(bad_backend 2 "error: --backend" mask ${SAMPLE} ${OUT}/bad_backend.tif ${LIGHT} --backend gpu)
hillshadow_cli_test(no_command 2 "error: " )
# Successes.
# The version printed is project(VERSION)'s, the single source of truth.
add_test(NAME cli.version COMMAND ${HS} --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^hillshadow ${PROJECT_VERSION}\n$")
hillshadow_cli_test(sun_below_horizon 0 "warning: the sun is at or below the horizon" mask ${SAMPLE} ${OUT}/below.tif --az 110 --alt -2)
hillshadow_cli_test(gdal_spellings 0 "" mask ${SAMPLE} ${OUT}/gdal_spellings.tif -az 110 -alt 8 -of GTiff -co COMPRESS=LZW -co TILED=YES -q)
hillshadow_cli_test(png_output 0 "" mask ${SAMPLE} ${OUT}/mask.png ${LIGHT} -q)
hillshadow_cli_test(no_georef_warning 0 "warning: .*no georeferencing" mask ${FIX}/plain_grid.tif ${OUT}/plain.tif ${LIGHT})
hillshadow_cli_test(force_pixel_size 0 "" mask ${SAMPLE} ${OUT}/forced.tif ${LIGHT} --pixel-size 90 --force-pixel-size -q)

# Every backend gives the same mask through the CLI, compared by GDAL (0 differing pixels).
add_test(NAME cli.backends_identical COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/backends_identical.sh ${HS} ${SAMPLE} ${OUT})
# The help of every option appears in the man page and the man page lists no unknown option.
add_test(NAME cli.man_matches_help COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/man_matches_help.sh ${HS} ${CMAKE_SOURCE_DIR}/man/hillshadow.1)
# Georeferencing round trip for every shared DEM, checked with gdalinfo -json.
add_test(NAME cli.georef_roundtrip COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/georef_roundtrip.py ${HS} ${HILLSHADOW_SHARED_DEM_DIR} ${OUT}/roundtrip)
set_tests_properties(cli.georef_roundtrip PROPERTIES SKIP_RETURN_CODE 77)
# SIGINT during a run leaves neither the output nor a temporary file.
add_test(NAME cli.interrupt_leaves_nothing COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/interrupt.sh ${HS} ${SAMPLE} ${OUT})
