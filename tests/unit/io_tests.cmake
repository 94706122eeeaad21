# I/O and georeferencing tests (tests/unit/test_io_*.cpp).
hillshadow_add_unit_test(hillshadow_io_tests
  tests/unit/test_io_support.cpp
  tests/unit/test_io_reader.cpp
  tests/unit/test_io_shared_dems.cpp
)
# The tests open images themselves (OpenImageIO) and look at private src/io helpers.
target_link_libraries(hillshadow_io_tests PRIVATE OpenImageIO::OpenImageIO TIFF::TIFF)
target_include_directories(hillshadow_io_tests PRIVATE ${GEOTIFF_INCLUDE_DIR})
