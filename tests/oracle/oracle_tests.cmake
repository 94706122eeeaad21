# The independent oracle (tests/oracle/earth_oracle.py: numpy + pyproj, no engine code) against
# hillshadow's masks. --flat marches the engine's own definition (EXACTNESS: the rows of the
# major axis, linear along each) in code of its own, from the ground pixel size and convergence
# that `hillshadow info` reports: 0 mismatching pixels of 4000 random ones, ties within 1 mm
# aside (none were seen in 80 runs). Real-Earth figures of the same oracle are measured by
# scripts/earth-gap.sh, not asserted: the engine's model is still the flat one.
# Skips (77) when the shared DEMs are absent.
set(ORACLE ${CMAKE_SOURCE_DIR}/tests/oracle/earth_oracle.py)
foreach(dem ventoux_srtm3_utm31n_90m srtm3_N42E001_pyrenees_voids srtm1_N48W125_olympic_halfvoid)
  foreach(sun "100;3" "250;10" "45;20")
    list(GET sun 0 az)
    list(GET sun 1 alt)
    set(name oracle.flat_${dem}_az${az}_alt${alt})
    add_test(NAME ${name} COMMAND python3 ${ORACLE} --hillshadow ${HS} --dem ${HILLSHADOW_SHARED_DEM_DIR}/${dem}.tif
             --azimuth ${az} --altitude ${alt} --flat --samples 4000 --tie 0.001 --max-disagree-beyond-tie 0)
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endforeach()
