# Seamless tiles (--context, --srcwin, --projwin): tiled runs equal the whole run bit for bit,
# and the documented errors and bounds of the context. The shared DEMs are used when the
# directory exists; without it those tests report "skipped" (status 77), by design.
set(TILES_SH ${CMAKE_SOURCE_DIR}/tests/cli/tiles.sh)
set(SHARED ${HILLSHADOW_SHARED_DEM_DIR})
# name, DEM, tile width, tile height [, crop width, crop height]
add_test(NAME cli.tiles_sample COMMAND ${TILES_SH} ${HS} ${OUT} ${SAMPLE} 150 120)
# Geographic with SRTM voids, 600 px tiles over 1201 px: a last row and column 1 px wide.
add_test(NAME cli.tiles_geographic_voids COMMAND ${TILES_SH} ${HS} ${OUT} ${SHARED}/srtm3_N44E005_ventoux_voids.tif 600 600)
# UTM with nodata wedges, 2x2 tiles that divide it.
add_test(NAME cli.tiles_utm_wedges COMMAND ${TILES_SH} ${HS} ${OUT} ${SHARED}/ventoux_srtm3_utm31n_90m.tif 461 631)
# UTM, 128x128-tiled TIFF, cropped to 1197x642 so that 3x3 tiles of 399x214 divide it.
add_test(NAME cli.tiles_utm_tiled_tiff COMMAND ${TILES_SH} ${HS} ${OUT} ${SHARED}/bigtujunga_srtm30_utm11n.tif 399 214 1197 642)
add_test(NAME cli.tiles_context COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/tiles_context.sh ${HS} ${OUT} ${SHARED}/srtm3_N44E005_ventoux_voids.tif)
set_tests_properties(cli.tiles_geographic_voids cli.tiles_utm_wedges cli.tiles_utm_tiled_tiff cli.tiles_context
                     PROPERTIES SKIP_RETURN_CODE 77)
# The shared DEMs' series sample every hour (about 16 lights, sunrise and sunset included).
set_tests_properties(cli.tiles_geographic_voids cli.tiles_utm_wedges cli.tiles_utm_tiled_tiff
                     PROPERTIES ENVIRONMENT SERIES_STEP=1h)
add_test(NAME cli.tiles_pipelines COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/tiles_pipelines.sh ${HS} ${CMAKE_SOURCE_DIR} ${OUT} ${SHARED}/srtm3_eastern_turkey_1000.tif)
set_tests_properties(cli.tiles_pipelines PROPERTIES SKIP_RETURN_CODE 77)

# One tile's job with a VRT context of 20 000 tiles: the same mask as with its 3x3 neighbours,
# reading only what its reach meets (tests/cli/vrt_many_tiles.sh).
add_test(NAME cli.vrt_many_tiles COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/vrt_many_tiles.sh ${HS} ${SAMPLE} ${OUT})

# scripts/slurm-tiles.sh on a one-node Slurm cluster of the test's own: a task cancelled
# mid-run leaves nothing, a resubmission completes only what is missing, the mosaic equals the
# whole run (tests/cli/slurm_tiles.sh; needs root and slurm-wlm + munge, 77 without them).
add_test(NAME cli.slurm_tiles COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/slurm_tiles.sh ${HS} ${CMAKE_SOURCE_DIR} ${SAMPLE} ${OUT})
set_tests_properties(cli.slurm_tiles PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 300)
