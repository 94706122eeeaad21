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
hillshadow_cli_test(corrupt_strip 1 "error: .*corrupt_strip.tif: cannot read the pixels \\(truncated or corrupt file\\?\\)" mask ${FIX}/corrupt_strip.tif ${OUT}/corrupt_strip.tif ${LIGHT})
hillshadow_cli_test(two_bands_without_band 1 "error: .*has 2 bands. choose one with --band" mask ${FIX}/two_bands.tif ${OUT}/two_bands_without_band.tif ${LIGHT})
hillshadow_cli_test(zero_pixel_size 1 "error: .*zero pixel size" mask ${FIX}/zero_pixel.tif ${OUT}/zero_pixel_size.tif ${LIGHT})
hillshadow_cli_test(rotated_transform 1 "error: .*rotated or sheared" mask ${FIX}/rotated.tif ${OUT}/rotated_transform.tif ${LIGHT})
hillshadow_cli_test(nan_geotransform 1 "error: .*nan_geotransform.tif: the geotransform's origin x is nan" mask ${FIX}/nan_geotransform.tif ${OUT}/nan_geotransform.tif ${LIGHT})
hillshadow_cli_test(subnormal_pixel 1 "error: .*subnormal_pixel.tif: degenerate pixel size x in the geotransform: 4.94.*e-324" mask ${FIX}/subnormal_pixel.tif ${OUT}/subnormal_pixel.tif ${LIGHT})
hillshadow_cli_test(vanishing_pixel 1 "error: .*vanishing_pixel.tif: degenerate pixel size x in the geotransform: 3.5.*e-17 at an origin of -84.5" relief ${FIX}/vanishing_pixel.tif ${OUT}/vanishing_pixel.tif)
hillshadow_cli_test(off_earth 1 "error: .*off_earth.tif: pixel \\(0.5, 0.5\\) at \\(500044.665, -100000043.6\\) cannot be on the Earth in EPSG:32616" mask ${FIX}/off_earth.tif ${OUT}/off_earth.tif --time 2026-06-21T12:00Z)
hillshadow_cli_test(off_earth_info 1 "error: .*off_earth.tif: .* cannot be on the Earth" info ${FIX}/off_earth.tif)
hillshadow_cli_test(off_earth_series 1 "error: .*off_earth.tif: .* cannot be on the Earth" series ${FIX}/off_earth.tif --date 2026-06-21 --step 1h --outdir ${OUT}/off_earth_series)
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
hillshadow_cli_test(sun_below_horizon 0 "warning: the sun is at or below the horizon" mask ${SAMPLE} ${OUT}/below.tif --azimuth 110 --altitude -2)
hillshadow_cli_test(gdal_spellings 0 "" mask ${SAMPLE} ${OUT}/gdal_spellings.tif -az 110 -alt 8 -of GTiff -co COMPRESS=LZW -co TILED=YES -q)
hillshadow_cli_test(png_output 0 "" mask ${SAMPLE} ${OUT}/mask.png ${LIGHT} -q)
hillshadow_cli_test(no_georef_warning 0 "warning: .*no georeferencing" mask ${FIX}/plain_grid.tif ${OUT}/plain.tif ${LIGHT})
# --dry-run: the window a job reads and its memory estimate, one JSON object, nothing written.
add_test(NAME cli.dry_run COMMAND ${EXPECT} --status 0 --no-stderr --absent ${OUT}/dry_run.tif
         --stdout "^\\{\"target\": \\[0, 0, 403, 344\\], \"read\": \\[0, 0, 403, 344\\], \"read_mpx\": 0.139, \"rasters_read\": 1, \"rasters\": 1, \"peak_memory_bytes\": [0-9]+, \"peak_memory_mib\": [0-9.]+\\}$"
         -- ${HS} mask ${SAMPLE} ${OUT}/dry_run.tif ${LIGHT} --dry-run)
add_test(NAME cli.dry_run_series COMMAND ${EXPECT} --status 0 --no-stderr --absent ${OUT}/dry_run_series_sunhours.tif
         --stdout "\"rasters\": 1, \"peak_memory_bytes\": [0-9]+"
         -- ${HS} series ${SAMPLE} -o ${OUT}/dry_run_series --date 2026-06-21 --step 1h --srcwin 100 100 50 50 --dry-run)
# -s against the DEM's declared units: gdaldem's geographic scale on metres, a metre grid's on degrees.
hillshadow_cli_test(scale_degrees_on_metres 0 "warning: -s 111120 contradicts '.*utm.tif': its horizontal unit is the metre and its vertical unit the metre, for which the scale is 1 .*flat" relief ${FIX}/utm.tif ${OUT}/scale_degrees_on_metres.tif --no-cast-shadows -s 111120)
hillshadow_cli_test(scale_metres_on_degrees 0 "warning: -s 1 contradicts .*horizontal unit is the degree.* the scale is 111120 .*saturated" relief ${SAMPLE} ${OUT}/scale_metres_on_degrees.tif -az 315 -alt 45 -s 1)
add_test(NAME cli.scale_matching_units COMMAND ${EXPECT} --status 0 --no-stderr -- ${HS} relief ${SAMPLE} ${OUT}/scale_matching_units.tif --no-cast-shadows -s 111120)
add_test(NAME cli.scale_matching_units_metres COMMAND ${EXPECT} --status 0 --no-stderr -- ${HS} relief ${FIX}/utm.tif ${OUT}/scale_matching_units_metres.tif -az 315 -alt 30 -s 1)
set_tests_properties(cli.scale_matching_units cli.scale_matching_units_metres PROPERTIES FIXTURES_REQUIRED cli_fixtures)
hillshadow_cli_test(force_pixel_size 0 "" mask ${SAMPLE} ${OUT}/forced.tif ${LIGHT} --pixel-size 90 --force-pixel-size -q)
# --dry-run's memory estimate bounds the real peak (a multi-block DEM on the real Earth).
add_test(NAME cli.dry_run_memory COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/dry_run_memory.sh ${HS} ${OUT}
         ${HILLSHADOW_SHARED_DEM_DIR}/srtm3_N44E005_ventoux_voids.tif)
set_tests_properties(cli.dry_run_memory PROPERTIES SKIP_RETURN_CODE 77)

# One meaning per spelling: -az is gdaldem's grid azimuth, --azimuth a true azimuth; no --az, --alt.
add_test(NAME cli.azimuth_spellings COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/azimuth_spellings.sh ${HS} ${SAMPLE} ${OUT})
# 8- and 16-bit PNG heightmaps: the stored integers are the heights.
add_test(NAME cli.integer_png COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/integer_png.sh ${HS} ${OUT})
# Every backend gives the same mask through the CLI, compared by GDAL (0 differing pixels).
add_test(NAME cli.backends_identical COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/backends_identical.sh ${HS} ${SAMPLE} ${OUT})
# The help of every option appears in the man page and the man page lists no unknown option.
add_test(NAME cli.man_matches_help COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/man_matches_help.sh ${HS} ${CMAKE_SOURCE_DIR}/man/hillshadow.1)
# ... and the same choice lists (--backend, --products, ...), the real sun/info --json keys, and
# it renders without groff warnings (man_drift.py; man_renders skips without man-db, 77).
foreach(check choices json render)
  add_test(NAME cli.man_${check} COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/man_drift.py ${check} ${HS}
           ${CMAKE_SOURCE_DIR}/man/hillshadow.1 ${SAMPLE})
endforeach()
set_tests_properties(cli.man_render PROPERTIES SKIP_RETURN_CODE 77)
# Georeferencing round trip for every shared DEM, checked with gdalinfo -json.
add_test(NAME cli.georef_roundtrip COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/georef_roundtrip.py ${HS} ${HILLSHADOW_SHARED_DEM_DIR} ${OUT}/roundtrip)
set_tests_properties(cli.georef_roundtrip PROPERTIES SKIP_RETURN_CODE 77)
# SIGINT during a run leaves neither the output nor a temporary file.
add_test(NAME cli.interrupt_leaves_nothing COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/interrupt.sh ${HS} ${SAMPLE} ${OUT})

# Sun, time zones and geodesy.
set(SPA_EXAMPLE --lat 39.742476 --lon -105.1786 --time 2003-10-17T12:30:30-07:00 --elevation-m 1830.14 --pressure 820 --temperature 11 --delta-t 67)
add_test(NAME cli.sun_published_example COMMAND ${HS} sun ${SPA_EXAMPLE} --json)
set_tests_properties(cli.sun_published_example PROPERTIES PASS_REGULAR_EXPRESSION
  "\"azimuth\": 194\\.34024[0-9]*, \"elevation\": [0-9.]+, \"zenith\": 50\\.11162[0-9]*, \"sunrise\": \"2003-10-17T06:12:43-07:00\"")
add_test(NAME cli.sun_dem_json COMMAND ${HS} sun --dem ${SAMPLE} --time 2026-06-21T08:30 --tz America/New_York --json)
set_tests_properties(cli.sun_dem_json PROPERTIES PASS_REGULAR_EXPRESSION
  "^\\{\"time\": .*\"azimuth\": .*\"elevation\": .*\"zenith\": .*\"sunrise\": \"2026-06-21T0[0-9]:[0-9:]+-04:00\", \"transit\": .*\"sunset\": .*\"grid_azimuth\": .*\"convergence\": .*\"Lu\": .*\"s\": [0-9.]+\\}\n$")
add_test(NAME cli.info_json COMMAND ${HS} info ${SAMPLE} --json)
set_tests_properties(cli.info_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"width\": 403, \"height\": 344.*\"epsg\": 4326.*\"geotransform\": \\[.*\\].*\"pixel_size_m\": \\[7[0-9.]+, 9[0-9.]+\\].*\"center_lat\": 36\\.[0-9]+.*\"center_lon\": -8[0-9.]+.*\"convergence\": 0.*\"nodata\": null.*\"min\": 236.*\"max\": 1076")
hillshadow_cli_test(time_garbage 2 "error: --time 'yesterday': expected ISO 8601" mask ${SAMPLE} ${OUT}/time_garbage.tif --time yesterday)
hillshadow_cli_test(time_unknown_zone 2 "error: unknown time zone 'Mars/Olympus'" mask ${SAMPLE} ${OUT}/time_unknown_zone.tif --time 2026-06-21T08:30 --tz Mars/Olympus)
hillshadow_cli_test(time_dst_gap 2 "does not exist in America/New_York .*or" mask ${SAMPLE} ${OUT}/time_dst_gap.tif --time 2026-03-08T02:30 --tz America/New_York)
hillshadow_cli_test(time_dst_overlap 2 "is ambiguous in America/New_York" mask ${SAMPLE} ${OUT}/time_dst_overlap.tif --time 2026-11-01T01:30 --tz America/New_York)
hillshadow_cli_test(time_without_offset 2 "has no UTC offset" mask ${SAMPLE} ${OUT}/time_without_offset.tif --time 2026-06-21T08:30)
hillshadow_cli_test(sun_lat_91 2 "error: --lat: .*91" sun --lat 91 --lon 0 --time 2026-06-21T12:00Z)
hillshadow_cli_test(time_and_azimuth 2 "error: --azimuth excludes --time" mask ${SAMPLE} ${OUT}/time_and_azimuth.tif --time 2026-06-21T12:00Z --azimuth 100)
hillshadow_cli_test(time_no_crs 2 "cannot locate the centre .*--lat/--lon" mask ${FIX}/plain_grid.tif ${OUT}/time_no_crs.tif --time 2026-06-21T12:00Z)
hillshadow_cli_test(time_night 0 "warning: the sun is at or below the horizon" mask ${SAMPLE} ${OUT}/night.tif --time 2026-06-21T03:00 --tz America/New_York)

# Shaded relief.
add_test(NAME cli.relief_matches_gdaldem COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/relief_matches_gdaldem.sh ${HS} ${SAMPLE} ${OUT})
hillshadow_cli_test(relief_gdal_spellings 0 "" relief ${SAMPLE} ${OUT}/relief_gdal.tif -az 315 -alt 30 -alg ZevenbergenThorne -compute_edges -s 111120 -q)
hillshadow_cli_test(relief_exr 0 "" relief ${SAMPLE} ${OUT}/relief.exr -q)
hillshadow_cli_test(relief_two_modes 2 "exclude each other" relief ${SAMPLE} ${OUT}/relief_two_modes.tif --combined --igor)
hillshadow_cli_test(relief_strength_range 2 "error: --shadow-strength" relief ${SAMPLE} ${OUT}/relief_strength_range.tif --shadow-strength 2)

# Day series.
# The real Earth's sunrise: on a 153 km plateau each pixel's firstlight is within a step of its
# own sun's rise (SPA there), edges and corners included; the flat model's is minutes off.
# horizon and skyview end to end: horizon > altitude == mask, the analytic terrains, points.
add_test(NAME cli.horizon_skyview COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/horizon.py ${HS} ${OUT} ${SAMPLE}
         ${HILLSHADOW_SHARED_DEM_DIR})
# --backend sweep, brute and vulkan give the same horizons and sky views, and series global the
# same sky with smap and vulkan, bit for bit (raw bytes through GDAL).
add_test(NAME cli.horizon_backends COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/horizon_backends.sh ${HS} ${SAMPLE} ${OUT})
# ... and without a device, --backend vulkan is one line and exit 1, nothing written.
hillshadow_cli_test(horizon_without_vulkan 1 "error: --backend vulkan: no Vulkan device is available" horizon ${SAMPLE}
                    ${OUT}/horizon_without_vulkan.tif --azimuth 30 --backend vulkan)
set_tests_properties(cli.horizon_without_vulkan PROPERTIES ENVIRONMENT HILLSHADOW_NO_VULKAN=1)
add_test(NAME cli.plateau_sunrise COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/plateau_sunrise.py ${HS} ${OUT})
add_test(NAME cli.series_matches_mask COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/series_matches_mask.sh ${HS} ${SAMPLE} ${OUT} ${HILLSHADOW_SHARED_DEM_DIR})
# series --time: one instant's irradiances (W/m2) equal the day series' one-hour sample at
# that instant pixel for pixel, real Earth and flat; its mask equals mask --time.
add_test(NAME cli.series_instant COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/series_instant.sh ${HS} ${SAMPLE} ${OUT})
# The sky's light (diffuse, reflected, global) against pvlib's plane-of-array models on planes,
# a plain and a V-valley; time stamps; bad rows. pvlib is the test-only oracle that
# scripts/install-deps.sh puts in .oracle-venv (the test fails, never skips, without it).
add_test(NAME cli.irradiance_pvlib COMMAND sh -c "test -x \"$1\" || { echo \"no $1: run scripts/install-deps.sh\"; exit 1; }; exec \"$@\""
         oracle ${CMAKE_SOURCE_DIR}/.oracle-venv/bin/python ${CMAKE_SOURCE_DIR}/tests/cli/irradiance_pvlib.py ${HS} ${OUT})
hillshadow_cli_test(series_sky_with_dni 2 "need the sky's diffuse light.*not --dni" series ${SAMPLE} --date 2026-06-21 --step 1h --products global --dni ${CMAKE_SOURCE_DIR}/README.md -o ${OUT}/series_sky_dni)
hillshadow_cli_test(series_bad_albedo 2 "--albedo.*\\[0, 1\\]" series ${SAMPLE} --date 2026-06-21 --step 1h --products global --albedo 1.5 -o ${OUT}/series_bad_albedo)
hillshadow_cli_test(series_bad_diffuse_model 2 "--diffuse-model" series ${SAMPLE} --date 2026-06-21 --step 1h --products diffuse --diffuse-model muneer -o ${OUT}/series_bad_model)
hillshadow_cli_test(points_products_with_time 2 "--time: sunhours, firstlight and lastlight need a day" points ${SAMPLE} ${CMAKE_SOURCE_DIR}/tests/data/points/good.csv --time 2026-06-21T12:00Z --products sunhours,global)
hillshadow_cli_test(points_timeline_with_time 2 "--timeline go with --date" points ${SAMPLE} ${CMAKE_SOURCE_DIR}/tests/data/points/good.csv --time 2026-06-21T12:00Z --timeline)
hillshadow_cli_test(series_bad_step 2 "error: --step '0m'" series ${SAMPLE} --date 2026-06-21 --step 0m -o ${OUT}/series_bad_step)
hillshadow_cli_test(series_bad_product 2 "unknown product 'shade'" series ${SAMPLE} --date 2026-06-21 --step 1h --products shade -o ${OUT}/series_bad_product)
hillshadow_cli_test(series_no_output 2 "--outdir or -o" series ${SAMPLE} --date 2026-06-21 --step 1h)
hillshadow_cli_test(series_bad_date 2 "--date '2026-02-30'" series ${SAMPLE} --date 2026-02-30 --step 1h -o ${OUT}/series_bad_date)
# Every hillshadow command line of the README's sh blocks runs (GNU parallel lines included).
add_test(NAME cli.readme_examples COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/readme_examples.sh ${HS} ${CMAKE_SOURCE_DIR}/README.md ${SAMPLE} ${OUT})
set_tests_properties(cli.readme_examples PROPERTIES SKIP_RETURN_CODE 77)
# The pipeline examples of scripts/ (Makefile over tiles + gdalbuildvrt, a month of sun hours).
add_test(NAME cli.pipelines COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/pipelines.sh ${HS} ${CMAKE_SOURCE_DIR} ${SAMPLE} ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/tiles_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/robustness_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/memory_guard_tests.cmake)
# --above-ground (0 = the ground, bit for bit; never more shadow) and the beam products.
add_test(NAME cli.above_ground_beam COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/above_ground_beam.sh ${HS} ${SAMPLE} ${OUT})
# series: one file name per sample (--separate), all products or none, the --step floor.
add_test(NAME cli.series_outputs COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/series_outputs.sh ${HS} ${SAMPLE} ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/points_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/crs_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/rsun_tests.cmake)
# --threads far above the cores is capped (4 per core), never a libgomp abort.
hillshadow_cli_test(threads_capped 0 "" mask ${SAMPLE} ${OUT}/threads_capped.tif ${LIGHT} --threads 4096 -q)
