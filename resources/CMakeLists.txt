# resources: the files installed beside the executables (cmake/Install.cmake adds this folder):
# the desktop entry, the icon (SVG and PNGs rendered from it at build time), the AppStream
# metainfo and the man pages. STICKSLIP_APP_ID names the first three.

# The command line exists in every configuration.
install(FILES man/stickslip.1 DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")

if(NOT TARGET stickslip-explorer)
  return()  # STICKSLIP_GUI=OFF: no window, so no menu entry, icon or metainfo
endif()

install(FILES man/stickslip-explorer.1 DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
install(FILES ${STICKSLIP_APP_ID}.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES ${STICKSLIP_APP_ID}.metainfo.xml DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")

set(_icon_svg "${CMAKE_CURRENT_SOURCE_DIR}/icons/stickslip-explorer.svg")
install(FILES "${_icon_svg}" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps"
        RENAME ${STICKSLIP_APP_ID}.svg)

# PNG sizes of the hicolor theme, rasterized by Qt's SVG renderer (the one the window uses).
add_executable(stickslip_render_icon icons/render_icon.cpp)
set_target_properties(stickslip_render_icon PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
                      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(stickslip_render_icon PRIVATE Qt6::Gui Qt6::Svg stickslip_warnings)
set(_icon_pngs)
foreach(_size 48 128 256)
  set(_png "${CMAKE_CURRENT_BINARY_DIR}/icons/${_size}x${_size}/${STICKSLIP_APP_ID}.png")
  add_custom_command(OUTPUT "${_png}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/icons/${_size}x${_size}"
    COMMAND stickslip_render_icon "${_icon_svg}" "${_png}" ${_size}
    DEPENDS stickslip_render_icon "${_icon_svg}"
    COMMENT "Rendering the ${_size}x${_size} icon"
    VERBATIM)
  install(FILES "${_png}" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${_size}x${_size}/apps")
  list(APPEND _icon_pngs "${_png}")
endforeach()
add_custom_target(stickslip_icons ALL DEPENDS ${_icon_pngs})
