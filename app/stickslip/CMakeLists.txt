# stickslip: the command line (simulate, map, tables and the analyses cycle, sweep, atlas). Plain C++17 on the core: no Qt, so that
# the process starts fast (simulate's 200,000-row CSV has a 40 ms budget).
#
# stickslip_cli holds everything but main(): the commands, their parsers and writers, so that
# tests/fuzz can call runCommandLine(args, Stage::ParseOnly) and the number formatting directly.
add_library(stickslip_cli STATIC
  analysis_options.cpp
  arguments.cpp
  command_atlas.cpp
  command_cycle.cpp
  command_line.cpp
  command_map.cpp
  command_simulate.cpp
  command_sweep.cpp
  command_tables.cpp
  csv_export.cpp
  json_writer.cpp
  map_report.cpp
  number_format.cpp
  output_file.cpp
  text_table.cpp
  usage.cpp
)
# No Qt in these targets, so nothing for AUTOMOC/AUTOUIC/AUTORCC to do (qt_standard_project_setup
# turns them on everywhere).
set_target_properties(stickslip_cli PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_include_directories(stickslip_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(stickslip_cli PUBLIC stickslip_options stickslip_files stickslip_core Threads::Threads)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip_cli PRIVATE stickslip_warnings)
endif()
set(_stickslip_version "${PROJECT_VERSION}")
if(NOT _stickslip_version)
  set(_stickslip_version "0.0.0")
endif()
# usage.cpp prints it (--version).
target_compile_definitions(stickslip_cli PRIVATE STICKSLIP_VERSION="${_stickslip_version}")

add_executable(stickslip main.cpp)
set_target_properties(stickslip PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_link_libraries(stickslip PRIVATE stickslip_cli)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip PRIVATE stickslip_warnings)
endif()
# No Qt and no Qwt: it needs no RUNPATH. Its man page: resources/man/stickslip.1.
install(TARGETS stickslip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
