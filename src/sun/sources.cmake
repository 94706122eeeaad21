# Sun and geodesy room: ground pixel sizes (GeographicLib).
list(APPEND HILLSHADOW_SOURCES
  src/sun/ground_pixel.cpp
)
