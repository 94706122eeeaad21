cmake_minimum_required(VERSION 3.25)
project(hillshadow VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact terrain cast shadows and shaded relief from DEMs (SMap ray casting)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HILLSHADOW_TESTS "Build the test suite" ON)

include(GNUInstallDirs)

find_package(OpenImageIO REQUIRED CONFIG)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 even when OpenCV's headers are not
# installed; drop include directories that do not exist instead of pulling in OpenCV.
foreach(_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_oiio_target})
    get_target_property(_dirs ${_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(_dirs)
      set(_existing)
      foreach(_d IN LISTS _dirs)
        if(EXISTS "${_d}")
          list(APPEND _existing "${_d}")
        endif()
      endforeach()
      set_target_properties(${_oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_existing}")
    endif()
  endif()
endforeach()
find_package(OpenEXR REQUIRED CONFIG)
find_package(TIFF REQUIRED)
# libdeflate: the DEFLATE strips of the GeoTIFFs written (libtiff decodes with it too).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(CLI11 REQUIRED CONFIG)
find_package(OpenMP REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
# Howard Hinnant's date/tz: IANA time zones from the system tzdata (--time, --tz).
find_package(date REQUIRED CONFIG)
find_path(GEOTIFF_INCLUDE_DIR geotiff.h PATH_SUFFIXES geotiff REQUIRED)
find_library(GEOTIFF_LIBRARY NAMES geotiff REQUIRED)
# PROJ: the DEM's CRS (EPSG database, user-defined GeoKeys via libgeotiff, inverse projection).
find_package(PROJ REQUIRED CONFIG)
# tinyxml2: the VRT mosaics given as --context.
find_package(tinyxml2 REQUIRED CONFIG)

# The exactness argument (man/hillshadow.1, "EXACTNESS") relies on the reference ray cast and
# the SMap query evaluating the same expressions with the same rounding: no FMA contraction.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

configure_file(include/hillshadow/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/hillshadow/version.hpp @ONLY)

# Each room of src/ lists its own sources.
set(HILLSHADOW_SOURCES)
include(src/core/sources.cmake)
include(src/cpu/sources.cmake)
include(src/io/sources.cmake)
include(src/sun/sources.cmake)

# Optional Vulkan compute backend (src/vulkan): ON by default when the Vulkan headers, the
# loader and glslc are found; -DHILLSHADOW_VULKAN=OFF builds the CPU backend alone (the Vulkan
# API then reports no devices). src/vulkan/sources.cmake compiles and embeds the shaders.
find_package(Vulkan QUIET COMPONENTS glslc)
if(Vulkan_FOUND AND Vulkan_GLSLC_EXECUTABLE)
  set(_hillshadow_vulkan_default ON)
else()
  set(_hillshadow_vulkan_default OFF)
endif()
option(HILLSHADOW_VULKAN "Build the Vulkan compute backend" ${_hillshadow_vulkan_default})
include(src/vulkan/sources.cmake)
if(HILLSHADOW_VULKAN)
  add_compile_definitions(HILLSHADOW_HAVE_VULKAN)
  # hillshadow_lib is created below: link it once this file has been read.
  cmake_language(DEFER CALL target_link_libraries hillshadow_lib PRIVATE Vulkan::Vulkan)
endif()

add_library(hillshadow_lib STATIC ${HILLSHADOW_SOURCES})
set_target_properties(hillshadow_lib PROPERTIES OUTPUT_NAME hillshadow)
target_include_directories(hillshadow_lib
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${GEOTIFF_INCLUDE_DIR})
target_link_libraries(hillshadow_lib
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE TIFF::TIFF PkgConfig::LIBDEFLATE ${GEOTIFF_LIBRARY} PROJ::proj ${CMAKE_DL_LIBS}
          ${GeographicLib_LIBRARIES} date::date-tz tinyxml2::tinyxml2)

# OpenImageIO lives in a module that hillshadow_lib loads at run time, not at link time.
include(src/io/oiio_module.cmake)

include(src/cli/sources.cmake)
add_executable(hillshadow ${HILLSHADOW_CLI_SOURCES})
target_include_directories(hillshadow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hillshadow PRIVATE hillshadow_lib CLI11::CLI11)

install(TARGETS hillshadow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES man/hillshadow.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(HILLSHADOW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The readers' fuzz targets (HILLSHADOW_FUZZ=ON with Clang), or their corpus replay tests.
include(tests/fuzz/fuzz.cmake)
