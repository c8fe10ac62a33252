# Qwt smoke test: a QwtPlot with a curve, exported to PNG with
# QwtPlotRenderer::renderDocument. Added from the top-level CMakeLists.txt.
add_executable(tst_qwtsmoke tst_qwtsmoke.cpp)
target_link_libraries(tst_qwtsmoke PRIVATE Qwt::Qwt Qt6::Test Qt6::Widgets Qt6::Gui stickslip_warnings)

add_test(NAME tst_qwtsmoke COMMAND tst_qwtsmoke)
set_tests_properties(tst_qwtsmoke PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  LABELS "smoke;qwt"
  TIMEOUT 60)
