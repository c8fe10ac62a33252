# Install.cmake -- what `cmake --install build --prefix P` puts under P.
#
#   bin/stickslip, bin/stickslip-explorer                 (rules in app/*/CMakeLists.txt)
#   lib/stickslip/libqwt.so.6*                            the private Qwt, when it is not the system's
#   share/applications/<id>.desktop                       (resources/CMakeLists.txt)
#   share/icons/hicolor/{scalable,48x48,128x128,256x256}/apps/<id>.{svg,png}
#   share/metainfo/<id>.metainfo.xml
#   share/man/man1/stickslip.1, stickslip-explorer.1
#
# Included from the top level after the project's targets exist. Rules name targets and folders,
# not lists of source files, so that new views or commands need no change here.

include(GNUInstallDirs)

# The desktop id (reverse DNS): the name of the desktop entry, the icon and the metainfo.
set(STICKSLIP_APP_ID "io.github.stickslip.Explorer")
# The folder of libraries only stickslip-explorer loads (Debian 12 packages Qwt for Qt 5 only).
# Relative to the prefix and outside the system library path: the executables find it through
# their RUNPATH, nothing else does.
set(STICKSLIP_PRIVATE_LIBDIR "lib/stickslip")

# The explorer finds the private Qwt relative to itself, wherever the tree is installed.
if(TARGET stickslip-explorer)
  set_target_properties(stickslip-explorer PROPERTIES
    INSTALL_RPATH "$ORIGIN/../${STICKSLIP_PRIVATE_LIBDIR}")
endif()

# The private Qwt: the library with its SONAME link (libqwt.so.6 -> libqwt.so.6.3.0), not the
# development link libqwt.so. Skipped when Qwt comes from the system (a libqwt-qt6 package): the
# package's dependency then names it.
set(STICKSLIP_PRIVATE_QWT OFF)
if(TARGET stickslip-explorer AND Qwt_LIBRARY)
  get_filename_component(_stickslip_qwt_dir "${Qwt_LIBRARY}" DIRECTORY)
  get_filename_component(_stickslip_qwt_name "${Qwt_LIBRARY}" NAME)
  if(NOT _stickslip_qwt_dir MATCHES "^/usr/(lib|lib64|lib/${CMAKE_LIBRARY_ARCHITECTURE})$")
    set(STICKSLIP_PRIVATE_QWT ON)
    # libqwt.so.6, libqwt.so.6.3, libqwt.so.6.3.0 (file(INSTALL) keeps symbolic links as links).
    file(GLOB _stickslip_qwt_files "${_stickslip_qwt_dir}/${_stickslip_qwt_name}.*")
    if(NOT _stickslip_qwt_files)
      message(FATAL_ERROR "Install: no ${_stickslip_qwt_name}.* next to ${Qwt_LIBRARY} to install privately")
    endif()
    install(FILES ${_stickslip_qwt_files} DESTINATION "${STICKSLIP_PRIVATE_LIBDIR}"
            PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
    message(STATUS "Install: private Qwt from ${_stickslip_qwt_dir} into <prefix>/${STICKSLIP_PRIVATE_LIBDIR}")
  endif()
endif()

# Desktop entry, icons, metainfo and man pages.
if(EXISTS "${PROJECT_SOURCE_DIR}/resources/CMakeLists.txt")
  add_subdirectory("${PROJECT_SOURCE_DIR}/resources" "${PROJECT_BINARY_DIR}/resources")
endif()
