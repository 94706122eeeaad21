# Every CRS that PROJ knows (tests/cli/crs_sweep.py): 23 CRSs on shared DEMs warped into them at
# test time (or given a synthetic georeference in their area of use) against gdaltransform,
# proj -V and GeodSolve, with mask --time, series and sun --dem agreeing; heights and
# coordinates in feet; an engineering CRS's error. Skipped (77) without the shared DEMs.
set(CRS_SWEEP ${CMAKE_SOURCE_DIR}/tests/cli/crs_sweep.py)
foreach(mode sweep feet unlocatable)
  add_test(NAME cli.crs_${mode} COMMAND python3 ${CRS_SWEEP} ${mode} ${HS} ${HILLSHADOW_SHARED_DEM_DIR} ${OUT})
  set_tests_properties(cli.crs_${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
