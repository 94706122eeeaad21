# Hostile inputs and failing disks (tracker issue 13): each script states what it checks.
# Included from cli_tests.cmake, with its variables (HS, SAMPLE, OUT).
set(ROBUST ${CMAKE_SOURCE_DIR}/tests/cli)

# A full file system for every output format: exit 1 and nothing left, or the whole file.
add_test(NAME cli.full_disk COMMAND ${ROBUST}/full_disk.sh ${HS} ${SAMPLE} ${OUT})
set_tests_properties(cli.full_disk PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Devices, FIFOs, directories, random bytes, 8-byte PNG/EXR: exit 1 at once, one line, no output.
add_test(NAME cli.special_inputs COMMAND ${ROBUST}/special_inputs.sh ${HS} ${OUT})
set_tests_properties(cli.special_inputs PROPERTIES TIMEOUT 300)

# Tiny files claiming huge rasters: exit 1 in well under a second, one line, low peak memory.
add_test(NAME cli.huge_claims COMMAND ${ROBUST}/huge_claims.py ${HS} ${OUT})
set_tests_properties(cli.huge_claims PROPERTIES TIMEOUT 300)

# Each catchable terminating signal while an output is being written: no temporary left.
add_test(NAME cli.signals COMMAND ${ROBUST}/signals.sh ${HS} ${SAMPLE} ${OUT})
set_tests_properties(cli.signals PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
