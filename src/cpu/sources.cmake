# CPU backend room: OpenMP passes and queries.
list(APPEND HILLSHADOW_SOURCES
)
