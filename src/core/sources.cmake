# Core algorithm room: pure, no I/O.
list(APPEND HILLSHADOW_SOURCES
)
