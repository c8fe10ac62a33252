# ui/: Qt Widgets + Qwt, one static library per folder, declared bottom up. This table is the
# architecture (docs/architecture.md): USES names the only layers a folder may include and link;
# an #include that reaches any other fails the build (cmake/check_layers.cmake).
include(StickslipLayers)
# giflib writes the animated GIFs of ui/output/animation.h (Debian: libgif-dev).
find_package(GIF 5 REQUIRED)

stickslip_layer(style DIR ui/style
  SOURCES theme.h theme.cpp style.h
  USES core
  LINKS Qt6::Widgets)

stickslip_layer(scene DIR ui/scene
  SOURCES scene.h scene.cpp compare.h compare.cpp reveal.h reveal.cpp
          parameter_text.h parameter_text.cpp analysis_inputs.h analysis_inputs.cpp
  USES core style
  LINKS Qt6::Gui)

stickslip_layer(render DIR ui/render
  SOURCES polyline_raster.h polyline_raster.cpp rich_text_lite.h rich_text_lite.cpp
  LINKS Qt6::Gui Qwt::Qwt)

# The session file and the all-or-nothing writer are their own library (stickslip_session, QtCore
# only, in ui/persist/CMakeLists.txt) for the fuzz targets; the settings need the widgets' theme.
stickslip_layer(persist DIR ui/persist
  SOURCES settings.h settings.cpp
  CHECKED session_file.h session_file.cpp file_writer.h file_writer.cpp
  USES core app_common style
  LINKS stickslip_session Qt6::Core)

stickslip_layer(compute DIR ui/compute
  SOURCES compute_worker.h compute_worker.cpp analysis_jobs.h analysis_jobs.cpp
  USES core scene
  LINKS Qt6::Concurrent)

stickslip_layer(model DIR ui/model
  SOURCES explorer_model.h explorer_model.cpp undo.h undo.cpp playback_clock.h playback_clock.cpp
          autosave.h autosave.cpp
  USES core scene compute persist
  LINKS Qt6::Gui)

stickslip_layer(views_items DIR ui/views/items
  SOURCES plot_common.h trajectory_items.h trajectory_items.cpp band_line_items.h band_line_items.cpp
          legend_items.h legend_items.cpp plot_items.h plot_items.cpp cycle_overlay.h cycle_overlay.cpp
          direction_field_item.h direction_field_item.cpp
  USES core scene style render
  LINKS Qwt::Qwt Qt6::Widgets)

stickslip_layer(views_frame DIR ui/views/frame
  SOURCES view.h view.cpp plot_view.h plot_view.cpp painted_view.h painted_view.cpp
          analysis_plot_view.h analysis_plot_view.cpp
  USES core scene style render views_items
  LINKS Qwt::Qwt Qt6::Widgets)

stickslip_layer(views_plots DIR ui/views/plots
  SOURCES time_series_view.h time_series_view.cpp phase_plane_view.h phase_plane_view.cpp
          phase_xv_view.h phase_xv_view.cpp phase_yv_view.h phase_yv_view.cpp
          sticking_plane_view.h sticking_plane_view.cpp friction_law_view.h friction_law_view.cpp
          iteration_map_view.h iteration_map_view.cpp
  USES core scene style render views_items views_frame
  LINKS Qwt::Qwt Qt6::Widgets)

stickslip_layer(views_painted DIR ui/views/painted
  SOURCES mechanism_view.h mechanism_view.cpp loop_view.h loop_view.cpp
  USES core scene style views_frame
  LINKS Qt6::Widgets)

stickslip_layer(views_phase3d DIR ui/views/phase3d
  SOURCES camera3d.h camera3d.cpp phase3d_geometry.h phase3d_geometry.cpp
          phase3d_view.h phase3d_view.cpp
  USES core scene style render views_items views_frame
  LINKS Qt6::Widgets)

stickslip_layer(views_analysis DIR ui/views/analysis
  SOURCES sweep_view.h sweep_view.cpp atlas_view.h atlas_view.cpp
  USES core scene style render views_items views_frame
  LINKS Qwt::Qwt Qt6::Widgets)

# The one place that knows every view: creates one by name.
stickslip_layer(views DIR ui/views
  SOURCES view_factory.h view_factory.cpp
  USES views_frame views_plots views_painted views_phase3d views_analysis
  LINKS Qt6::Widgets)

stickslip_layer(output DIR ui/output
  SOURCES export.h export.cpp animation.h animation.cpp figures.h figures.cpp
  USES core scene style persist compute views_frame views
  LINKS Qt6::Svg Qt6::PrintSupport GIF::GIF)

stickslip_layer(window DIR ui/window
  SOURCES main_window.h main_window.cpp main_window_actions.cpp main_window_layout.cpp
          main_window_playback.cpp main_window_settings.cpp main_window_lessons.cpp
          scene_presenter.h scene_presenter.cpp
          analysis_panel.h analysis_panel.cpp parameter_panel.h parameter_panel.cpp
          playback_bar.h playback_bar.cpp dock_title_bar.h dock_title_bar.cpp
          export_dialog.h export_dialog.cpp animation_dialog.h animation_dialog.cpp
          lessons.h lessons.cpp analysis_controller.h analysis_controller.cpp
  USES core app_common style scene render persist compute model views_items views_frame views_plots
       views_painted views_phase3d views_analysis views output
  LINKS Qt6::Widgets)

stickslip_layer_check()

# Everything of ui/ for the programs and the tests.
add_library(stickslip_ui INTERFACE)
target_link_libraries(stickslip_ui INTERFACE stickslip_ui_window)
