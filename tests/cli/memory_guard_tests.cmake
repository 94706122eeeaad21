# The pre-flight memory check on a real DEM (not a header claiming pixels it lacks, as in
# cli.huge_claims): a 2048^2 Float32 fBm GeoTIFF written at test time, ~84 MB estimated.
# The same DEM shows that --threads 1 holds for a whole run (last test).
# Included from cli_tests.cmake, with its variables (HS, EXPECT, OUT).
set(MEMORY_DEM ${OUT}/memory_fbm2048.tif)
add_test(NAME cli.memory_dem COMMAND $<TARGET_FILE:hillshadow_bench_smap> --write-fbm ${MEMORY_DEM} 2048)
set_tests_properties(cli.memory_dem PROPERTIES FIXTURES_SETUP memory_dem)

# Less memory than the estimate: exit 1 at once, one line with the need against what is
# available, no output file (nor temporary) left.
add_test(NAME cli.memory_guard_refuses COMMAND ${EXPECT} --status 1 --one-line --absent ${OUT}/memory_refused.tif
         --stderr "memory_fbm2048.tif: 2048 x 2048 pixels need about [0-9]+ MB of memory; only 40 MB is available: compute it in parts with --srcwin"
         -- ${HS} mask ${MEMORY_DEM} ${OUT}/memory_refused.tif -az 315 -alt 15)
# More than the estimate: the same run goes through (the guard is not a blanket refusal).
add_test(NAME cli.memory_guard_allows COMMAND ${EXPECT} --status 0 --exists ${OUT}/memory_allowed.tif
         -- ${HS} mask ${MEMORY_DEM} ${OUT}/memory_allowed.tif -az 315 -alt 15 -q)
set_tests_properties(cli.memory_guard_refuses PROPERTIES ENVIRONMENT HILLSHADOW_MEMORY_MB=40)
set_tests_properties(cli.memory_guard_allows PROPERTIES ENVIRONMENT HILLSHADOW_MEMORY_MB=200)
set_tests_properties(cli.memory_guard_refuses cli.memory_guard_allows PROPERTIES FIXTURES_REQUIRED memory_dem TIMEOUT 10)
# A series holds its products as well: with beam, 76 bytes per pixel by the estimate (72 measured),
# so 200 MB, which a mask of the same DEM gets through with, is refused before any work. On the
# real Earth (this DEM is located) its lattice block's lowered heights add 4 more once the frames
# are known: 336 MB checked, 309 MB measured (325 MB over a whole day at 30-minute steps), so
# 400 MB is enough. Three hourly samples keep the allowed run short.
add_test(NAME cli.memory_guard_series_refuses COMMAND ${EXPECT} --status 1 --one-line --absent ${OUT}/memory_series_beam.tif
         --stderr "memory_fbm2048.tif \\(the window read, with its context\\): 2048 x 2048 pixels need about 3[0-9][0-9] MB of memory; only 200 MB"
         -- ${HS} series ${MEMORY_DEM} --date 2026-06-21 --from 11:00 --to 13:00 --step 1h --products sunhours,beam
            -o ${OUT}/memory_series)
add_test(NAME cli.memory_guard_series_allows COMMAND ${EXPECT} --status 0 --exists ${OUT}/memory_series_ok_beam.tif
         -- ${HS} series ${MEMORY_DEM} --date 2026-06-21 --from 11:00 --to 13:00 --step 1h --products sunhours,beam -q
            -o ${OUT}/memory_series_ok)
set_tests_properties(cli.memory_guard_series_refuses PROPERTIES ENVIRONMENT HILLSHADOW_MEMORY_MB=200)
set_tests_properties(cli.memory_guard_series_allows PROPERTIES ENVIRONMENT HILLSHADOW_MEMORY_MB=400)
set_tests_properties(cli.memory_guard_series_refuses cli.memory_guard_series_allows PROPERTIES
                     FIXTURES_REQUIRED memory_dem TIMEOUT 30)

# --threads 1 holds for every step of a run, reading and writing included (the same DEM).
add_test(NAME cli.threads_one_core COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/cli/threads_one_core.py ${HS} ${MEMORY_DEM}
         ${OUT}/threads)
set_tests_properties(cli.threads_one_core PROPERTIES FIXTURES_REQUIRED memory_dem TIMEOUT 60)
