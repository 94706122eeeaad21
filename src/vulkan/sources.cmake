# Vulkan compute backend room (optional): host code, and the compute shaders compiled by glslc
# into the build tree and embedded as SPIR-V words (no SPIR-V in the sources).
if(NOT HILLSHADOW_VULKAN)
  list(APPEND HILLSHADOW_SOURCES src/vulkan/vulkan_disabled.cpp)
  return()
endif()
if(NOT (Vulkan_FOUND AND Vulkan_GLSLC_EXECUTABLE))
  message(FATAL_ERROR "HILLSHADOW_VULKAN=ON needs the Vulkan headers and loader (libvulkan-dev) and glslc")
endif()

set(HILLSHADOW_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/spirv)
set(_hillshadow_shader_dir ${CMAKE_CURRENT_LIST_DIR}/shaders)
set(_hillshadow_spirv)
foreach(_shader canonical smap_links query horizon arithmetic_check)
  set(_out ${HILLSHADOW_SPIRV_DIR}/${_shader}.spv.inc)
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${HILLSHADOW_SPIRV_DIR}
    COMMAND ${Vulkan_GLSLC_EXECUTABLE} --target-env=vulkan1.2 -O -Werror -mfmt=c
            -I ${CMAKE_CURRENT_LIST_DIR} -MD -MF ${_out}.d -MT ${_out}
            -o ${_out} ${_hillshadow_shader_dir}/${_shader}.comp
    MAIN_DEPENDENCY ${_hillshadow_shader_dir}/${_shader}.comp
    DEPFILE ${_out}.d
    COMMENT "Compiling ${_shader}.comp to SPIR-V"
    VERBATIM)
  list(APPEND _hillshadow_spirv ${_out})
endforeach()
set_source_files_properties(src/vulkan/spirv_blobs.cpp PROPERTIES INCLUDE_DIRECTORIES ${HILLSHADOW_SPIRV_DIR})

list(APPEND HILLSHADOW_SOURCES
  src/vulkan/vk_check.cpp
  src/vulkan/context.cpp
  src/vulkan/buffer.cpp
  src/vulkan/pipeline.cpp
  src/vulkan/arithmetic_check.cpp
  src/vulkan/spirv_blobs.cpp
  src/vulkan/line_records.cpp
  src/vulkan/engine.cpp
  src/vulkan/horizon_device.cpp
  src/vulkan/vulkan_api.cpp
  ${_hillshadow_spirv}
)
