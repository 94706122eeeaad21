# Core algorithm tests.
