# Fuzz targets of the parsers and the number formatting, and their corpus replay.
#
#   fuzz_session          the session-file reader (ui/persist/session_file.h; QtCore only)
#   fuzz_stickslip_args   stickslip's command line (runCommandLine, Stage::ParseOnly)
#   fuzz_explorer_args    stickslip-explorer's command line (parseExplorerOptions; links the
#                         ui library, which holds the view and export names the parser checks)
#   fuzz_number_format    formatRoundTrip / formatShortG10 / JsonWriter::value on any double
#
# Every build replays corpus/<target>/ and regressions/<target>/ through replay_main.cpp as the
# ctest tests fuzz_replay_<target> (no libFuzzer needed). With STICKSLIP_FUZZ=ON (clang,
# scripts/fuzz.sh, build-fuzz/) the libFuzzer executables fuzz_<target> are built as well.
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

function(stickslip_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(_sources fuzz_${name}.cpp fuzz_check.h ${F_SOURCES})
  add_executable(replay_${name} replay_main.cpp ${_sources})
  target_include_directories(replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(replay_${name} PRIVATE ${F_LIBRARIES} stickslip_warnings)
  set_target_properties(replay_${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} ${_corpus}/${name} ${_regressions}/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "fuzz" ENVIRONMENT QT_QPA_PLATFORM=offscreen)
  if(STICKSLIP_FUZZ)
    add_executable(fuzz_${name} ${_sources})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBRARIES} stickslip_warnings)
    target_compile_options(fuzz_${name} PRIVATE ${STICKSLIP_FUZZ_FLAGS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    set_property(GLOBAL APPEND PROPERTY STICKSLIP_FUZZ_TARGETS fuzz_${name})
  endif()
endfunction()

stickslip_fuzz_target(session LIBRARIES stickslip_session)
if(TARGET stickslip_cli)
  stickslip_fuzz_target(stickslip_args LIBRARIES stickslip_cli)
  stickslip_fuzz_target(number_format LIBRARIES stickslip_cli)
endif()
if(TARGET stickslip_ui)
  stickslip_fuzz_target(explorer_args
    SOURCES ${PROJECT_SOURCE_DIR}/app/explorer/explorer_options.cpp
    LIBRARIES stickslip_ui stickslip_options)
  target_include_directories(replay_explorer_args PRIVATE ${PROJECT_SOURCE_DIR}/app/explorer)
  if(STICKSLIP_FUZZ)
    target_include_directories(fuzz_explorer_args PRIVATE ${PROJECT_SOURCE_DIR}/app/explorer)
  endif()
endif()

# scripts/fuzz.sh builds this one target: every fuzz_<target> of the configuration.
if(STICKSLIP_FUZZ)
  get_property(_targets GLOBAL PROPERTY STICKSLIP_FUZZ_TARGETS)
  add_custom_target(stickslip_fuzzers DEPENDS ${_targets})
endif()
