# Outputs under failure: OutputBatch (all or nothing), every terminating signal, long names.
hillshadow_add_unit_test(hillshadow_robust_io_tests
  tests/unit/test_io_support.cpp
  tests/unit/test_io_signals.cpp
  tests/unit/test_output_batch.cpp
)
add_dependencies(hillshadow_robust_io_tests hillshadow_oiio)  # EXR and PNG outputs
