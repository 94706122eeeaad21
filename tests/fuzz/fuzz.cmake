# Fuzz targets of the readers (tests/fuzz/fuzz_tiff.cpp, fuzz_oiio.cpp, fuzz_vrt.cpp), built from the
# reader sources themselves rather than from hillshadow_lib, so that only the code under test
# is compiled with the fuzzing instrumentation.
#  * -DHILLSHADOW_FUZZ=ON with Clang (scripts/fuzz.sh): libFuzzer executables fuzz_tiff,
#    fuzz_oiio and fuzz_vrt, with AddressSanitizer and UndefinedBehaviorSanitizer.
#  * otherwise, with the tests: fuzz_tiff_replay, fuzz_oiio_replay and fuzz_vrt_replay (replay_main.cpp) run the
#    regression corpus (tests/fuzz/corpus: inputs that once failed, and small seeds) under CTest.
# Included from the top-level CMakeLists.txt.
option(HILLSHADOW_FUZZ "Build the libFuzzer targets (Clang only; see scripts/fuzz.sh)" OFF)

set(_fuzz_dir ${CMAKE_CURRENT_LIST_DIR})
set(_fuzz_tiff_sources
  src/io/channel_choice.cpp src/io/gdal_tiff_text.cpp src/io/geotiff_georef.cpp
  src/io/tiff_messages.cpp src/io/tiff_pixels.cpp src/io/tiff_predictor.cpp src/io/tiff_reader.cpp
  src/io/tiff_sanity.cpp src/io/tiff_tags.cpp
  src/sun/crs.cpp src/sun/crs_locate.cpp src/sun/geokeys.cpp)  # the GeoKeys' CRS through PROJ
set(_fuzz_oiio_sources src/io/channel_choice.cpp src/io/oiio_reader.cpp)
set(_fuzz_vrt_sources ${_fuzz_tiff_sources} src/io/vrt.cpp)  # check_geotransform is the GeoTIFF room's
list(TRANSFORM _fuzz_tiff_sources PREPEND "${CMAKE_SOURCE_DIR}/")
list(TRANSFORM _fuzz_oiio_sources PREPEND "${CMAKE_SOURCE_DIR}/")
list(TRANSFORM _fuzz_vrt_sources PREPEND "${CMAKE_SOURCE_DIR}/")

# hillshadow_fuzz_target(NAME DRIVER SOURCES...): the target NAME from tests/fuzz/NAME.cpp.
function(hillshadow_fuzz_target name target_source)
  add_executable(${name} ${_fuzz_dir}/${target_source} ${ARGN})
  target_include_directories(${name} PRIVATE
    ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated ${CMAKE_SOURCE_DIR}/src ${GEOTIFF_INCLUDE_DIR} ${_fuzz_dir})
  if(target_source STREQUAL "fuzz_tiff.cpp")
    target_link_libraries(${name} PRIVATE TIFF::TIFF ${GEOTIFF_LIBRARY} PROJ::proj OpenMP::OpenMP_CXX)
  elseif(target_source STREQUAL "fuzz_vrt.cpp")
    target_link_libraries(${name} PRIVATE TIFF::TIFF ${GEOTIFF_LIBRARY} PROJ::proj OpenMP::OpenMP_CXX tinyxml2::tinyxml2)
  else()
    target_link_libraries(${name} PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
  endif()
endfunction()

if(HILLSHADOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HILLSHADOW_FUZZ=ON needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  foreach(kind tiff oiio vrt)
    hillshadow_fuzz_target(fuzz_${kind} fuzz_${kind}.cpp ${_fuzz_${kind}_sources})
    target_compile_options(fuzz_${kind} PRIVATE ${_fuzz_flags})
    target_link_options(fuzz_${kind} PRIVATE ${_fuzz_flags})
  endforeach()
elseif(HILLSHADOW_TESTS)
  foreach(kind tiff oiio vrt)
    hillshadow_fuzz_target(fuzz_${kind}_replay fuzz_${kind}.cpp ${_fuzz_dir}/replay_main.cpp ${_fuzz_${kind}_sources})
    set_target_properties(fuzz_${kind}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME fuzz.${kind}_corpus
             COMMAND fuzz_${kind}_replay ${_fuzz_dir}/corpus/${kind} ${CMAKE_SOURCE_DIR}/tests/data)
    set_tests_properties(fuzz.${kind}_corpus PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "replayed [1-9]")
  endforeach()
endif()
