# Packaging.cmake -- `cpack -G DEB` in a configured build (scripts/package.sh does it in
# build-package/ with CMAKE_INSTALL_PREFIX=/usr).
#
# The package holds what cmake/Install.cmake installs. Its Depends are computed from the
# binaries by dpkg-shlibdeps; the private Qwt in /usr/lib/stickslip is part of the package, so
# dpkg-shlibdeps is told to look there (and Qwt's own Qt dependencies are computed the same way).

set(CPACK_PACKAGE_NAME "stickslip-explorer")
set(CPACK_PACKAGE_VENDOR "stick-slip explorer")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "explore how friction models make a PID-controlled servo hunt")
set(CPACK_PACKAGE_CONTACT "stick-slip explorer maintainers <stickslip@users.noreply.github.com>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR "DEB")
# Only the project's own install rules (no Eigen/Qt/benchmark files from imported projects).
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};ALL;/")

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # stickslip-explorer_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# The extended description; cpack puts CPACK_PACKAGE_DESCRIPTION_SUMMARY before it as the
# synopsis and indents it. No double quotes: they would split the text into a list.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"An interactive explorer of the paper “A Property of Stick-Slip Friction
Models which Promotes Limit Cycle Generation”: a mass with stick-slip
friction (Karnopp's model; Coulomb, stiction and exponential slip laws with
viscous damping) under PD or PID position control. Phase planes, a 3-D view,
time series, the friction law and the iteration map show whether the servo
settles or hunts in a limit cycle; the paper's tables are recomputed.

The package holds the explorer (stickslip-explorer, in the desktop menu) and
the command line (stickslip), and a private copy of Qwt 6.3 for Qt 6 in
/usr/lib/stickslip, used by the explorer only.")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(STICKSLIP_PRIVATE_QWT)
  # dpkg-shlibdeps -l: where the explorer's libqwt.so.6 is found inside the package.
  # Relative to the staging tree, which is dpkg-shlibdeps' working directory under cpack
  # (wherever cpack -B puts it): the package's own /usr/lib/stickslip.
  string(REGEX REPLACE "^/+" "" _stickslip_staged_prefix "${CPACK_PACKAGING_INSTALL_PREFIX}")
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${_stickslip_staged_prefix}/${STICKSLIP_PRIVATE_LIBDIR}")
endif()
# Every Depends comes from the binaries (Qt's xcb and offscreen platform plugins are in
# libqt6gui6); on a Wayland desktop the window runs natively with Qt's Wayland plugin.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland")

include(CPack)
