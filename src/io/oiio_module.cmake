# The OpenImageIO module, hillshadow_oiio.so (see src/io/oiio_module_api.hpp): everything that
# needs OpenImageIO/OpenEXR. The program does not link it; the library dlopen()s it on first
# use, so that runs on GeoTIFFs never pay for loading OpenImageIO's ~250 libraries.
# Included from the top-level CMakeLists.txt after hillshadow_lib is defined.
add_library(hillshadow_oiio MODULE
  src/io/channel_choice.cpp
  src/io/oiio_module.cpp
  src/io/oiio_reader.cpp
  src/io/oiio_writer.cpp
)
target_include_directories(hillshadow_oiio PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hillshadow_oiio PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
# Next to the hillshadow binary (the library's first place to look), named without "lib".
# Default visibility on purpose: exceptions thrown here are caught in the program.
set_target_properties(hillshadow_oiio PROPERTIES
  PREFIX ""
  OUTPUT_NAME hillshadow_oiio
  LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:hillshadow>)
install(TARGETS hillshadow_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hillshadow)

# Where the loader looks (src/io/oiio_loader.hpp): the install directory, and this build's module
# for the programs inside the build tree (the tests and benchmarks, in subdirectories).
set_property(SOURCE src/io/oiio_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  HILLSHADOW_OIIO_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/hillshadow"
  HILLSHADOW_OIIO_LIBDIR_NAME="${CMAKE_INSTALL_LIBDIR}"
  HILLSHADOW_BUILD_TREE="${CMAKE_BINARY_DIR}"
  HILLSHADOW_OIIO_BUILD_MODULE="$<TARGET_FILE:hillshadow_oiio>")
# Whatever links the library (the program, the tests, the benchmarks) finds the module built.
add_dependencies(hillshadow_lib hillshadow_oiio)
