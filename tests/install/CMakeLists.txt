# The install tree, the Debian package, the desktop entry, the metainfo and the man pages.
# Shell checks run by ctest; each failure line says what was expected.
find_program(STICKSLIP_BASH bash REQUIRED)
set(_here ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME install_tree
  COMMAND ${STICKSLIP_BASH} ${_here}/check_install_tree.sh ${PROJECT_BINARY_DIR} ${STICKSLIP_APP_ID}
          ${STICKSLIP_GUI} ${STICKSLIP_PRIVATE_QWT})
set_tests_properties(install_tree PROPERTIES LABELS "install")

add_test(NAME man_stickslip_options
  COMMAND ${STICKSLIP_BASH} ${_here}/check_man_options.sh $<TARGET_FILE:stickslip>
          ${PROJECT_SOURCE_DIR}/resources/man/stickslip.1)
set_tests_properties(man_stickslip_options PROPERTIES LABELS "install")

if(TARGET stickslip-explorer)
  add_test(NAME man_explorer_options
    COMMAND ${STICKSLIP_BASH} ${_here}/check_man_options.sh $<TARGET_FILE:stickslip-explorer>
            ${PROJECT_SOURCE_DIR}/resources/man/stickslip-explorer.1)
  set_tests_properties(man_explorer_options PROPERTIES LABELS "install")

  # The validators are test dependencies (scripts/install-deps.sh installs them); a machine
  # without them fails these tests rather than skipping them silently.
  add_test(NAME desktop_entry_valid
    COMMAND ${STICKSLIP_BASH} -c "command -v desktop-file-validate >/dev/null || { echo 'FAIL: desktop-file-validate not found (apt install desktop-file-utils)'; exit 1; }; desktop-file-validate \"$0\" && echo 'desktop entry: valid'"
            ${PROJECT_SOURCE_DIR}/resources/${STICKSLIP_APP_ID}.desktop)
  add_test(NAME metainfo_valid
    COMMAND ${STICKSLIP_BASH} -c "command -v appstreamcli >/dev/null || { echo 'FAIL: appstreamcli not found (apt install appstream)'; exit 1; }; appstreamcli validate --no-net \"$0\""
            ${PROJECT_SOURCE_DIR}/resources/${STICKSLIP_APP_ID}.metainfo.xml)
  set_tests_properties(desktop_entry_valid metainfo_valid PROPERTIES LABELS "install")
endif()

# Builds the .deb (cpack, about half a minute): label "package" (ctest -L package / -LE package).
find_program(STICKSLIP_DPKG_DEB dpkg-deb)
if(STICKSLIP_DPKG_DEB AND TARGET stickslip-explorer)
  add_test(NAME package_deb
    COMMAND ${STICKSLIP_BASH} ${_here}/check_package.sh ${PROJECT_BINARY_DIR} ${STICKSLIP_APP_ID}
            ${STICKSLIP_PRIVATE_QWT})
  set_tests_properties(package_deb PROPERTIES LABELS "package;slow" TIMEOUT 600)
endif()
