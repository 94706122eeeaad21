# I/O and georeference room: libtiff/libgeotiff pixels and georeferencing, atomic writes. What
# needs OpenImageIO (non-TIFF inputs, EXR and PNG outputs) is a separate module, loaded at run
# time: see src/io/oiio_module.cmake.
list(APPEND HILLSHADOW_SOURCES
  src/io/atomic_file.cpp
  src/io/channel_choice.cpp
  src/io/creation_options.cpp
  src/io/dem_reader.cpp
  src/io/gdal_tiff_text.cpp
  src/io/geotiff_georef.cpp
  src/io/geotiff_writer.cpp
  src/io/mosaic.cpp
  src/io/points_geojson.cpp
  src/io/points_reader.cpp
  src/io/oiio_loader.cpp
  src/io/raster_writer.cpp
  src/io/tiff_messages.cpp
  src/io/tiff_pixels.cpp
  src/io/tiff_predictor.cpp
  src/io/tiff_reader.cpp
  src/io/tiff_probe.cpp
  src/io/tiff_sanity.cpp
  src/io/tiff_tags.cpp
  src/io/vrt.cpp
)
