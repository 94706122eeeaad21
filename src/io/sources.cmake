# I/O and georeference room: OpenImageIO pixels, libgeotiff georeferencing, atomic writes.
list(APPEND HILLSHADOW_SOURCES
  src/io/dem_reader.cpp
)
