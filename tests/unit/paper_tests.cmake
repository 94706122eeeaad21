# Tests showing the defects of the paper as written (tests/unit/test_paper_*.cpp).
hillshadow_add_unit_test(hillshadow_paper_tests tests/unit/test_paper_defects.cpp)
