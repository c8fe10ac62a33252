# ui: Qt Widgets + Qwt. The model object, the compute worker, the panels, the views and export.
file(GLOB STICKSLIP_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/views/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/views/*.h)
add_library(stickslip_ui STATIC ${STICKSLIP_UI_SOURCES})
set_target_properties(stickslip_ui PROPERTIES AUTOMOC ON)
target_include_directories(stickslip_ui PUBLIC ${PROJECT_SOURCE_DIR})
# giflib writes the animated GIFs of ui/animation.h (Debian: libgif-dev).
find_package(GIF 5 REQUIRED)
target_link_libraries(stickslip_ui PUBLIC stickslip_core stickslip_session Qwt::Qwt
  Qt6::Widgets Qt6::Svg Qt6::PrintSupport Qt6::Concurrent GIF::GIF)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip_ui PRIVATE stickslip_warnings)
endif()
