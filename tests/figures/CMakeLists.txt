# The paper's figures (ui/output/figures.h): every figure has content beyond its frame, every file of an
# export exists and is valid, an unwritable folder is refused; offscreen.
if(NOT STICKSLIP_GUI)
  return()
endif()

add_executable(tst_figures tst_figures.cpp figure_tolerances.h)
target_link_libraries(tst_figures PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_figures PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_figures COMMAND tst_figures)
set_tests_properties(tst_figures PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen LABELS "ui" TIMEOUT 600)
