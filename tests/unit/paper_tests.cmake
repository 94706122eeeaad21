# Tests showing the defects of the paper as written (tests/unit/test_paper_*.cpp).
