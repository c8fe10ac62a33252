# The animation: the playback clock, the marker in every view, the mechanism and loop views, and
# the GIF / PNG-frame export (in process and through the stickslip-explorer executable).
if(NOT STICKSLIP_GUI)
  return()
endif()
add_executable(tst_animation tst_animation.cpp)
# giflib (to decode the GIFs) comes with stickslip_ui.
target_link_libraries(tst_animation PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_animation PRIVATE stickslip_warnings)
endif()
if(TARGET stickslip-explorer)
  add_dependencies(tst_animation stickslip-explorer)
  add_test(NAME tst_animation COMMAND tst_animation $<TARGET_FILE:stickslip-explorer>)
else()
  add_test(NAME tst_animation COMMAND tst_animation)
endif()
set_tests_properties(tst_animation PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 600)

# Not in ctest: timings depend on the machine. Run bin/bench_animation (offscreen).
add_executable(bench_animation bench_animation.cpp)
target_link_libraries(bench_animation PRIVATE stickslip_ui)
