# Sun and geodesy room: the DEM's CRS through PROJ (and libgeotiff for user-defined GeoKeys),
# ground pixel sizes as GeographicLib geodesics.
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
  src/sun/diffuse.cpp
  src/sun/irradiance_series.cpp
  src/sun/sun_resolution.cpp
  src/sun/earth_frames.cpp
)
