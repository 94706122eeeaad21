# Non-finite heights (+-Inf, NaN) read from files are nodata for every backend.
hillshadow_add_unit_test(hillshadow_nonfinite_tests tests/unit/test_nonfinite.cpp tests/unit/test_io_support.cpp)
add_dependencies(hillshadow_nonfinite_tests hillshadow_oiio)  # the EXR case reads through the module
