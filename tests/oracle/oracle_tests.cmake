# The independent oracle (tests/oracle/earth_oracle.py: numpy + pyproj, no engine code) against
# hillshadow's masks. --flat marches the engine's own definition (EXACTNESS: the rows of the
# major axis, linear along each) in code of its own, from the ground pixel size and convergence
# that `hillshadow info` reports: 0 mismatching pixels of 4000 random ones, ties within 1 mm
# aside (none were seen in 80 runs); those runs pass --flat-earth to the engine.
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

# The real Earth (the default model) against the oracle's real Earth: the ray a straight line in
# Earth-centred coordinates, every sample taken back to the grid through PROJ, 10 000 random
# pixels, suns of 3, 5, 10 and 20 degrees. Disagreements whose |clearance| exceeds the 0.5 m tie
# tolerance are bounded: 2 (0.02 %) on the UTM grid; 15 (0.15 %) on the geographic ones, where
# the sun's azimuth turns across a block with the meridians' convergence (x_E tan(latitude) / R
# for a pixel x_E east of its anchor: a ray off by L times that) and its ground track (a great
# circle) curves away from the grid line by about L^2 tan(latitude) / 2R over a reach L, which
# no frame of parallel straight rays follows (man, EXACTNESS).
# The old flat model (--flat-earth) must fail the same oracle: at least 20 beyond the tie at 3 deg.
foreach(dem ventoux_srtm3_utm31n_90m srtm3_N42E001_pyrenees_voids srtm1_N48W125_olympic_halfvoid)
  if(dem MATCHES "utm")
    set(bound 2)
  else()
    set(bound 15)
  endif()
  foreach(sun "100;3" "250;5" "100;10" "250;20")
    list(GET sun 0 az)
    list(GET sun 1 alt)
    set(name oracle.earth_${dem}_az${az}_alt${alt})
    add_test(NAME ${name} COMMAND python3 ${ORACLE} --hillshadow ${HS} --dem ${HILLSHADOW_SHARED_DEM_DIR}/${dem}.tif
             --azimuth ${az} --altitude ${alt} --sampler grid --samples 10000 --tie 0.5 --max-disagree-beyond-tie ${bound})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  set(name oracle.flat_model_refuted_${dem})
  add_test(NAME ${name} COMMAND python3 ${ORACLE} --hillshadow ${HS} --dem ${HILLSHADOW_SHARED_DEM_DIR}/${dem}.tif
           --azimuth 100 --altitude 3 --sampler grid --samples 10000 --tie 0.5 --engine-flat --min-disagree-beyond-tie 20)
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Refraction (--refraction-coefficient 0.13, the oracle's ray bent with the same K): a frame gives
# its pixels the sun alt_A + (1 - K) x / R where theirs is alt_A + x / R (man, EXACTNESS), so a
# few more pixels pass the tie: at most 15 of 10 000 on the UTM DEM at 3 deg (6 measured).
add_test(NAME oracle.earth_refraction_ventoux_az100_alt3 COMMAND python3 ${ORACLE} --hillshadow ${HS}
         --dem ${HILLSHADOW_SHARED_DEM_DIR}/ventoux_srtm3_utm31n_90m.tif --azimuth 100 --altitude 3 --sampler grid
         --samples 10000 --tie 0.5 --refraction 0.13 --max-disagree-beyond-tie 15)
set_tests_properties(oracle.earth_refraction_ventoux_az100_alt3 PROPERTIES SKIP_RETURN_CODE 77)
