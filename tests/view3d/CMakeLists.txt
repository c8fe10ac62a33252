# The 3-D phase portrait (ui/views/phase3dview): rendering, interaction and export, offscreen.
if(NOT STICKSLIP_GUI)
  return()
endif()

add_executable(tst_view3d tst_view3d.cpp)
target_link_libraries(tst_view3d PRIVATE stickslip_ui Qt6::Test Qt6::Svg stickslip_warnings)
add_test(NAME tst_view3d COMMAND tst_view3d)
set_tests_properties(tst_view3d PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# Not a test: renders the view's standard pictures to PNG and prints paint times, for looking at
# the view by eye (view3d_snapshots <output dir>).
add_executable(view3d_snapshots view3d_snapshots.cpp)
target_link_libraries(view3d_snapshots PRIVATE stickslip_ui stickslip_warnings)
