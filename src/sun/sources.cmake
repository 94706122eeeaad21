# Sun and geodesy room: ground pixel sizes (GeographicLib).
list(APPEND HILLSHADOW_SOURCES
  src/sun/ground_pixel.cpp
  src/sun/crs.cpp
  src/sun/crs_locate.cpp
  src/sun/geokeys.cpp
)
# The sun's position, sunrise and sunset (NREL SPA); instants and time zones (date/tz).
list(APPEND HILLSHADOW_SOURCES
  src/sun/delta_t.cpp
  src/sun/spa.cpp
  src/sun/spa_tables.cpp
  src/sun/sunrise.cpp
  src/sun/time.cpp
  src/sun/irradiance.cpp
)
