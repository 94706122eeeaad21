# I/O and georeference room: OpenImageIO pixels, libgeotiff georeferencing, atomic writes.
list(APPEND HILLSHADOW_SOURCES
  src/io/atomic_file.cpp
  src/io/channel_choice.cpp
  src/io/creation_options.cpp
  src/io/dem_reader.cpp
  src/io/epsg_tables.cpp
  src/io/gdal_tiff_text.cpp
  src/io/geotiff_georef.cpp
  src/io/geotiff_writer.cpp
  src/io/oiio_writer.cpp
  src/io/raster_writer.cpp
  src/io/tiff_messages.cpp
  src/io/tiff_tags.cpp
  src/io/tiff_tile_reader.cpp
)
