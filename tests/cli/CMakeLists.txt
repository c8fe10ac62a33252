# Tests of the stickslip command line. tst_cli runs the real executable through QProcess;
# tst_cli_number_format checks the fast CSV number formatting against printf.
add_executable(tst_cli tst_cli.cpp cli_tolerances.h)
target_link_libraries(tst_cli PRIVATE Qt6::Core Qt6::Test stickslip_core)
target_compile_definitions(tst_cli PRIVATE STICKSLIP_EXE="$<TARGET_FILE:stickslip>")
add_dependencies(tst_cli stickslip)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_cli PRIVATE stickslip_warnings)
endif()
add_test(NAME cli COMMAND tst_cli)
# `tables` recomputes 18 iteration maps.
set_tests_properties(cli PROPERTIES TIMEOUT 900 LABELS cli)

add_executable(tst_cli_number_format tst_cli_number_format.cpp
  ${PROJECT_SOURCE_DIR}/app/stickslip/number_format.cpp)
target_include_directories(tst_cli_number_format PRIVATE ${PROJECT_SOURCE_DIR}/app/stickslip)
target_link_libraries(tst_cli_number_format PRIVATE Qt6::Core Qt6::Test stickslip_options)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_cli_number_format PRIVATE stickslip_warnings)
endif()
add_test(NAME cli_number_format COMMAND tst_cli_number_format)
set_tests_properties(cli_number_format PROPERTIES LABELS cli)

# Both command lines read the model options with one parser: the same bad value, the same line.
if(TARGET stickslip-explorer)
  add_executable(tst_shared_options tst_shared_options.cpp)
  target_link_libraries(tst_shared_options PRIVATE Qt6::Core Qt6::Test stickslip_options)
  target_compile_definitions(tst_shared_options PRIVATE
    STICKSLIP_EXE="$<TARGET_FILE:stickslip>"
    STICKSLIP_EXPLORER_EXE="$<TARGET_FILE:stickslip-explorer>")
  add_dependencies(tst_shared_options stickslip stickslip-explorer)
  if(TARGET stickslip_warnings)
    target_link_libraries(tst_shared_options PRIVATE stickslip_warnings)
  endif()
  add_test(NAME shared_options COMMAND tst_shared_options)
  set_tests_properties(shared_options PROPERTIES LABELS cli TIMEOUT 300)
endif()

# The analysis commands: cycle, sweep, atlas.
add_executable(tst_cli_analyses tst_cli_analyses.cpp cli_tolerances.h)
target_link_libraries(tst_cli_analyses PRIVATE Qt6::Core Qt6::Test)
target_compile_definitions(tst_cli_analyses PRIVATE STICKSLIP_EXE="$<TARGET_FILE:stickslip>")
add_dependencies(tst_cli_analyses stickslip)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_cli_analyses PRIVATE stickslip_warnings)
endif()
add_test(NAME cli_analyses COMMAND tst_cli_analyses)
set_tests_properties(cli_analyses PROPERTIES LABELS cli TIMEOUT 300)
