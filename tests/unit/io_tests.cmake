# I/O and georeferencing tests (tests/unit/test_io_*.cpp).
hillshadow_add_unit_test(hillshadow_io_tests
  tests/unit/test_io_support.cpp
  tests/unit/test_io_atomic.cpp
  tests/unit/test_io_georef.cpp
  tests/unit/test_io_reader.cpp
  tests/unit/test_io_shared_dems.cpp
  tests/unit/test_io_writer.cpp
)
# The tests write and read fixtures through OpenImageIO themselves (half and multi-channel EXR).
target_link_libraries(hillshadow_io_tests PRIVATE OpenImageIO::OpenImageIO)
