# I/O and georeferencing tests (tests/unit/test_io_*.cpp).
# hillshadow_add_unit_test(hillshadow_io_tests tests/unit/test_io_reader.cpp ...)
