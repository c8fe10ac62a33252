# The Qwt views (ui/views) and export (ui/export): rendering, export formats and failures, and
# click-to-launch, offscreen.
if(NOT STICKSLIP_GUI)
  return()
endif()

add_executable(tst_views tst_views.cpp viewscenes.h)
target_link_libraries(tst_views PRIVATE stickslip_ui Qt6::Test Qt6::Svg)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_views PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_views COMMAND tst_views)
set_tests_properties(tst_views PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 300)

# Not a test: exports every view of the PD and PID scenes to PNG for looking at them by eye
# (views_gallery <output dir> [width height]).
add_executable(views_gallery views_gallery.cpp viewscenes.h)
target_link_libraries(views_gallery PRIVATE stickslip_ui stickslip_warnings)

# Not a test: the paint cost of every view for the Table 2 PID scene at the default dock size
# (bench_views_paint [runs [width height]]).
add_executable(bench_views_paint bench_views_paint.cpp)
target_link_libraries(bench_views_paint PRIVATE stickslip_ui stickslip_warnings)

# Not a test: the explorer's polyline path (decimation + PolylineRaster) against Qwt's own
# (QwtPlotCurve with FilterPointsAggressive / FilterPoints) and against the same decimated polygon
# through QPainter::drawPolyline and QwtPlotCurve, for one trajectory (bench_polyline [runs [folder]]).
add_executable(bench_polyline bench_polyline.cpp viewscenes.h)
target_link_libraries(bench_polyline PRIVATE stickslip_ui stickslip_warnings)

# A playback tick repaints the marker over the cached picture; renders without layout drift.
add_executable(tst_playback_layer tst_playback_layer.cpp viewscenes.h)
target_link_libraries(tst_playback_layer PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_playback_layer PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_playback_layer COMMAND tst_playback_layer)
set_tests_properties(tst_playback_layer PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 300)

# Not a test: the time series' stick intervals as one VerticalBandsItem against QwtPlotZoneItems
# (bench_bands [runs]).
add_executable(bench_bands bench_bands.cpp viewscenes.h)
target_link_libraries(bench_bands PRIVATE stickslip_ui stickslip_warnings)

# The light rich-text engine against QwtRichTextEngine: sizes of the views' texts, ink, fallbacks.
add_executable(tst_richtextlite tst_richtextlite.cpp richtext_tolerances.h viewscenes.h)
target_link_libraries(tst_richtextlite PRIVATE stickslip_ui Qt6::Test)
if(TARGET stickslip_warnings)
  target_link_libraries(tst_richtextlite PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_richtextlite COMMAND tst_richtextlite)
set_tests_properties(tst_richtextlite PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 300)

# Not a test: the map's number table measured and drawn, RichTextLite against QwtRichTextEngine and
# against Qwt's layout cached (QStaticText, a QPixmap per text) (bench_richtext [QtTest options]).
add_executable(bench_richtext bench_richtext.cpp viewscenes.h)
target_link_libraries(bench_richtext PRIVATE stickslip_ui Qt6::Test stickslip_warnings)

# Every view in every theme and at both text scales renders the pixels fingerprinted in
# export_fingerprints.txt (skipped, and says so, on a stack other than the one they were taken on).
add_executable(tst_export_identity tst_export_identity.cpp viewscenes.h)
target_link_libraries(tst_export_identity PRIVATE stickslip_ui Qt6::Test)
target_compile_definitions(tst_export_identity PRIVATE
  STICKSLIP_EXPORT_FINGERPRINTS="${CMAKE_CURRENT_SOURCE_DIR}/export_fingerprints.txt")
if(TARGET stickslip_warnings)
  target_link_libraries(tst_export_identity PRIVATE stickslip_warnings)
endif()
add_test(NAME tst_export_identity COMMAND tst_export_identity)
set_tests_properties(tst_export_identity PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 600)
