# stickslip-explorer: the window, or one view rendered headless (--export).
add_executable(stickslip-explorer
  main.cpp
  explorer_options.cpp
  explorer_options.h
  display_check.cpp
  display_check.h
  ${PROJECT_SOURCE_DIR}/resources/stickslip-explorer.qrc
)
set_target_properties(stickslip-explorer PROPERTIES AUTORCC ON AUTOMOC ON)
target_include_directories(stickslip-explorer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stickslip-explorer PRIVATE stickslip_ui stickslip_options)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip-explorer PRIVATE stickslip_warnings)
endif()
# Installed to <prefix>/bin; its RUNPATH ($ORIGIN/../lib/stickslip) and the desktop entry, icons,
# metainfo and man page are set up in cmake/Install.cmake and resources/CMakeLists.txt.
install(TARGETS stickslip-explorer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
