# UI tests: the model, worker, panels and window (tst_explorer), the stickslip-explorer executable
# (tst_explorer_cli), and a benchmark that is built but not run by ctest (bench_redraw).
if(NOT STICKSLIP_GUI)
  return()
endif()

# The Scene as the worker builds it, without widgets (tst_scene).
add_executable(tst_scene tst_scene.cpp)
target_link_libraries(tst_scene PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_scene PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_scene COMMAND tst_scene)
set_tests_properties(tst_scene PROPERTIES LABELS "ui" TIMEOUT 300)


add_executable(tst_explorer tst_explorer.cpp)
target_link_libraries(tst_explorer PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_explorer PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_explorer COMMAND tst_explorer)
set_tests_properties(tst_explorer PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 600)

# The parameter table in the panel and the session, undo and redo, settings.
add_executable(tst_table_undo_settings tst_table_undo_settings.cpp)
target_link_libraries(tst_table_undo_settings PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_table_undo_settings PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_table_undo_settings COMMAND tst_table_undo_settings)
set_tests_properties(tst_table_undo_settings PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 600)

# A slider drag: intermediate scenes reach the views, the newest ends it, stale requests dropped.
add_executable(tst_drag tst_drag.cpp)
target_link_libraries(tst_drag PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_drag PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_drag COMMAND tst_drag)
set_tests_properties(tst_drag PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 300)

# Lessons and their reveal, damaged sessions refused with the current one kept.
add_executable(tst_classroom tst_classroom.cpp)
target_link_libraries(tst_classroom PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_classroom PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_classroom COMMAND tst_classroom)
set_tests_properties(tst_classroom PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 300)

# Issue 17 in the window: a failed save (status bar and dialog), a failed autosave (the previous
# one kept, one warning), Restore from a FIFO or device autosave refused, a cancelled animation
# export leaving nothing. The full disk is a tmpfs the test mounts (root; skipped otherwise).
add_executable(tst_window_nothing_lost tst_window_nothing_lost.cpp ${PROJECT_SOURCE_DIR}/tests/files/small_tmpfs.h)
target_link_libraries(tst_window_nothing_lost PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_window_nothing_lost PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_window_nothing_lost COMMAND tst_window_nothing_lost)
set_tests_properties(tst_window_nothing_lost PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 300)

# Themes: every view in each theme (contrast, background, mode colours), the window's theme, the
# mechanism figure's layout.
add_executable(tst_themes tst_themes.cpp classroom_tolerances.h)
target_link_libraries(tst_themes PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_themes PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_themes COMMAND tst_themes)
set_tests_properties(tst_themes PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 300)

# The limit-cycle report, "physical or the band's?", the highlight and the reference in the window.
add_executable(tst_analysis_window tst_analysis_window.cpp analysis_tolerances.h)
target_link_libraries(tst_analysis_window PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_analysis_window PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_analysis_window COMMAND tst_analysis_window)
set_tests_properties(tst_analysis_window PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "ui"
  TIMEOUT 300)

if(TARGET stickslip-explorer)
  add_executable(tst_explorer_cli tst_explorer_cli.cpp)
  target_link_libraries(tst_explorer_cli PRIVATE stickslip_ui Qt6::Test)
  if(TARGET stickslip_warnings)
    target_link_libraries(tst_explorer_cli PRIVATE stickslip_warnings)
  endif()
  add_dependencies(tst_explorer_cli stickslip-explorer)
  add_test(NAME tst_explorer_cli COMMAND tst_explorer_cli $<TARGET_FILE:stickslip-explorer>)
  set_tests_properties(tst_explorer_cli PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    LABELS "ui;cli"
    TIMEOUT 600)
  # The sweep and gain-atlas views with their background jobs, and their headless export.
  add_executable(tst_sweep_atlas_views tst_sweep_atlas_views.cpp sweep_atlas_tolerances.h)
  target_link_libraries(tst_sweep_atlas_views PRIVATE stickslip_ui Qt6::Test)
  if(TARGET stickslip_warnings)
    target_link_libraries(tst_sweep_atlas_views PRIVATE stickslip_warnings)
  endif()
  add_dependencies(tst_sweep_atlas_views stickslip-explorer)
  add_test(NAME tst_sweep_atlas_views COMMAND tst_sweep_atlas_views $<TARGET_FILE:stickslip-explorer>)
  set_tests_properties(tst_sweep_atlas_views PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    LABELS "ui"
    TIMEOUT 600)
endif()

# Not in ctest: timings depend on the machine. Run bin/bench_redraw (offscreen or under xvfb).
add_executable(bench_redraw bench_redraw.cpp)
target_link_libraries(bench_redraw PRIVATE stickslip_ui Qt6::Test stickslip_warnings)
# The sweep and atlas views: a refining atlas's frame, the export render, the jobs (not in ctest).
add_executable(bench_analysis_views bench_analysis_views.cpp)
target_link_libraries(bench_analysis_views PRIVATE stickslip_ui Qt6::Test stickslip_warnings)
