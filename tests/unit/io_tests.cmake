# I/O and georeferencing tests (tests/unit/test_io_*.cpp).
hillshadow_add_unit_test(hillshadow_io_tests
  tests/unit/test_io_support.cpp
  tests/unit/test_io_atomic.cpp
  tests/unit/test_io_georef.cpp
  tests/unit/test_io_module.cpp
  tests/unit/test_io_reader.cpp
  tests/unit/test_io_probe.cpp
  tests/unit/test_io_shared_dems.cpp
  tests/unit/test_io_writer.cpp
)
# The tests write and read fixtures through OpenImageIO themselves (half and multi-channel EXR).
target_link_libraries(hillshadow_io_tests PRIVATE OpenImageIO::OpenImageIO)
# They find the module the way the program does (src/io/oiio_loader.hpp), so it must be built.
add_dependencies(hillshadow_io_tests hillshadow_oiio)

# The program itself must not link OpenImageIO or OpenEXR: loading them costs more than a run.
add_test(NAME io.program_does_not_link_openimageio
  COMMAND sh -c "readelf -d \"$1\" | grep NEEDED; ! readelf -d \"$1\" | grep -i -E 'NEEDED.*(OpenImageIO|OpenEXR|Imath)'"
          sh $<TARGET_FILE:hillshadow>)
