# The layers of ui/: each folder one static library with an explicit source list and the only
# project libraries it may use. stickslip_layer() declares one; stickslip_layer_check() (after all
# are declared) adds the build step that reads every #include "core/…", "app/…" or "ui/…" of the
# layers' sources and fails the build on one that reaches a folder the layer does not use
# (cmake/check_layers.cmake). The libraries link only what their layer uses, so a layer's use of
# another is written once, in the table of ui/CMakeLists.txt.
#
#   stickslip_layer(<name> DIR <folder under the project> [TARGET <library>] [NO_LIBRARY]
#                   SOURCES <files relative to the folder>... [CHECKED <files>...]
#                   USES <layers>... LINKS <targets>...)
#
# <name> is the layer (a folder); USES names other layers, or "core" and "app_common"; LINKS the
# external targets (Qt, Qwt, giflib). TARGET defaults to stickslip_ui_<name>; NO_LIBRARY declares
# a layer whose library is made elsewhere (its sources are still checked); CHECKED lists files of
# the folder compiled into another library (their includes are checked here too).

set_property(GLOBAL PROPERTY STICKSLIP_LAYERS "")

# Layers outside ui/ that ui's layers may name in USES, with the library that stands for them.
set(_stickslip_layer_core_TARGET stickslip_core)
set(_stickslip_layer_core_DIR core)
set(_stickslip_layer_app_common_TARGET stickslip_files)
set(_stickslip_layer_app_common_DIR app/common)

function(stickslip_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "NO_LIBRARY" "DIR;TARGET" "SOURCES;CHECKED;USES;LINKS")
  if(NOT L_DIR)
    message(FATAL_ERROR "stickslip_layer(${name}): DIR is missing")
  endif()
  if(NOT L_TARGET)
    set(L_TARGET stickslip_ui_${name})
  endif()
  set(sources "")
  foreach(s IN LISTS L_SOURCES)
    set(file ${PROJECT_SOURCE_DIR}/${L_DIR}/${s})
    if(NOT EXISTS ${file})
      message(FATAL_ERROR "stickslip_layer(${name}): ${L_DIR}/${s} does not exist")
    endif()
    list(APPEND sources ${file})
  endforeach()
  set(checked ${sources})
  foreach(s IN LISTS L_CHECKED)
    list(APPEND checked ${PROJECT_SOURCE_DIR}/${L_DIR}/${s})
  endforeach()
  set(link_targets "")
  foreach(used IN LISTS L_USES)
    get_property(used_target GLOBAL PROPERTY STICKSLIP_LAYER_${used}_TARGET)
    if(NOT used_target)
      set(used_target ${_stickslip_layer_${used}_TARGET})
    endif()
    if(NOT used_target)
      message(FATAL_ERROR "stickslip_layer(${name}): uses '${used}', which is not declared before it "
                          "(layers are declared bottom up)")
    endif()
    list(APPEND link_targets ${used_target})
  endforeach()
  if(NOT L_NO_LIBRARY)
    add_library(${L_TARGET} STATIC ${sources})
    set_target_properties(${L_TARGET} PROPERTIES AUTOMOC ON)
    target_include_directories(${L_TARGET} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${L_TARGET} PUBLIC ${link_targets} ${L_LINKS})
    if(TARGET stickslip_warnings)
      target_link_libraries(${L_TARGET} PRIVATE stickslip_warnings)
    endif()
  endif()
  set_property(GLOBAL APPEND PROPERTY STICKSLIP_LAYERS ${name})
  set_property(GLOBAL PROPERTY STICKSLIP_LAYER_${name}_TARGET ${L_TARGET})
  set_property(GLOBAL PROPERTY STICKSLIP_LAYER_${name}_DIR ${L_DIR})
  set_property(GLOBAL PROPERTY STICKSLIP_LAYER_${name}_USES ${L_USES})
  set_property(GLOBAL PROPERTY STICKSLIP_LAYER_${name}_SOURCES ${checked})
endfunction()

# Writes the layer table to <build>/stickslip_layers.txt and adds the check as a step that every
# layer's library waits for: a forbidden #include fails the build before anything is compiled.
function(stickslip_layer_check)
  get_property(layers GLOBAL PROPERTY STICKSLIP_LAYERS)
  set(table "# layer | folder | uses | sources (written by cmake/StickslipLayers.cmake)\n")
  set(table "${table}layer core|core||\nlayer app_common|app/common||\n")
  set(all_sources "")
  foreach(name IN LISTS layers)
    get_property(dir GLOBAL PROPERTY STICKSLIP_LAYER_${name}_DIR)
    get_property(uses GLOBAL PROPERTY STICKSLIP_LAYER_${name}_USES)
    get_property(sources GLOBAL PROPERTY STICKSLIP_LAYER_${name}_SOURCES)
    string(REPLACE ";" "," uses_text "${uses}")
    string(REPLACE ";" "," sources_text "${sources}")
    set(table "${table}layer ${name}|${dir}|${uses_text}|${sources_text}\n")
    list(APPEND all_sources ${sources})
  endforeach()
  set(table_file ${CMAKE_BINARY_DIR}/stickslip_layers.txt)
  file(WRITE ${table_file}.new "${table}")
  file(COPY_FILE ${table_file}.new ${table_file} ONLY_IF_DIFFERENT)
  set(stamp ${CMAKE_BINARY_DIR}/stickslip_layers.checked)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DTABLE=${table_file} -DSTAMP=${stamp}
            -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
    DEPENDS ${table_file} ${all_sources} ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
    COMMENT "Checking the layers of ui/ (every #include against the table in ui/CMakeLists.txt)"
    VERBATIM)
  add_custom_target(stickslip_layer_check ALL DEPENDS ${stamp})
  foreach(name IN LISTS layers)
    get_property(target GLOBAL PROPERTY STICKSLIP_LAYER_${name}_TARGET)
    if(TARGET ${target})
      add_dependencies(${target} stickslip_layer_check)
    endif()
  endforeach()
endfunction()
