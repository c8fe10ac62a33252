# Issue 17, "Nothing lost": both programs on a full 64 KiB tmpfs (mounted by the test, which needs
# root and skips with the reason otherwise), under SIGINT / SIGTERM in the middle of long writes,
# and against FIFOs, device nodes, sockets and links made by the test.
# Without the GUI (the sanitizer build) the stickslip half runs and the explorer's half is skipped.
if(TARGET stickslip-explorer)
  set(_explorer_exe "$<TARGET_FILE:stickslip-explorer>")
else()
  set(_explorer_exe "")
endif()
add_executable(tst_nothing_lost tst_nothing_lost.cpp small_tmpfs.h)
target_link_libraries(tst_nothing_lost PRIVATE Qt6::Core Qt6::Test stickslip_session stickslip_files)
target_compile_definitions(tst_nothing_lost PRIVATE
  STICKSLIP_EXE="$<TARGET_FILE:stickslip>"
  STICKSLIP_EXPLORER_EXE="${_explorer_exe}")
add_dependencies(tst_nothing_lost stickslip)
if(TARGET stickslip-explorer)
  add_dependencies(tst_nothing_lost stickslip-explorer)
endif()
if(TARGET stickslip_warnings)
  target_link_libraries(tst_nothing_lost PRIVATE stickslip_warnings)
endif()
add_test(NAME nothing_lost COMMAND tst_nothing_lost)
set_tests_properties(nothing_lost PROPERTIES LABELS "cli;ui" TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
