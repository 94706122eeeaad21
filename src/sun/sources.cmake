# Sun and geodesy room.
list(APPEND HILLSHADOW_SOURCES
)
