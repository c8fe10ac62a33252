# FindQwt.cmake -- find Qwt (>= 6.2) built for Qt 6.
#
# Search order:
#   (a) a Qwt built from source (scripts/install-deps.sh), i.e. a prefix with
#       <prefix>/lib/libqwt.so and the headers directly in <prefix>/include.
#       Prefixes tried: the CMake variable QWT_ROOT (or Qwt_ROOT), the
#       environment variable STICKSLIP_QWT_PREFIX, and the default cache
#       ${XDG_CACHE_HOME:-$HOME/.cache}/stickslip/qwt-6.3.0-qt6.
#   (b) a system package built for Qt 6: libqwt-qt6.so with the headers in
#       <include>/qwt (Debian/Ubuntu libqwt-qt6-dev; qt6/qwt and qwt-qt6 are
#       accepted as well).
#
# The pkg-config file shipped with Qwt 6.3 is deliberately NOT used: it lists
# Qt 5 modules under Requires.
#
# Result:
#   Qwt::Qwt          imported SHARED target (IMPORTED_LOCATION = full path of
#                     the library, so that the build RPATH works)
#   Qwt_FOUND, Qwt_VERSION, Qwt_LIBRARY, Qwt_INCLUDE_DIR, Qwt_INCLUDE_DIRS,
#   Qwt_LIBRARIES
#
# Cache entries Qwt_LIBRARY / Qwt_INCLUDE_DIR may be set by hand; they are
# re-searched when the QWT_ROOT hint changes.

include(FindPackageHandleStandardArgs)

# ---- hints ---------------------------------------------------------------
set(_qwt_hint_prefixes)
foreach(_qwt_p IN ITEMS "${QWT_ROOT}" "${Qwt_ROOT}" "$ENV{STICKSLIP_QWT_PREFIX}")
  if(_qwt_p)
    list(APPEND _qwt_hint_prefixes "${_qwt_p}")
  endif()
endforeach()
if(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
  list(APPEND _qwt_hint_prefixes "$ENV{XDG_CACHE_HOME}/stickslip/qwt-6.3.0-qt6")
elseif(DEFINED ENV{HOME})
  list(APPEND _qwt_hint_prefixes "$ENV{HOME}/.cache/stickslip/qwt-6.3.0-qt6")
endif()
list(REMOVE_DUPLICATES _qwt_hint_prefixes)

# Forget earlier results when the hints changed (e.g. a new -DQWT_ROOT=...).
if(DEFINED _Qwt_HINTS_USED AND NOT "${_Qwt_HINTS_USED}" STREQUAL "${_qwt_hint_prefixes}")
  unset(Qwt_LIBRARY CACHE)
  unset(Qwt_INCLUDE_DIR CACHE)
endif()
set(_Qwt_HINTS_USED "${_qwt_hint_prefixes}" CACHE INTERNAL "Qwt search prefixes of the last run")

# A Qwt built for Qt 5 must not be mixed with Qt 6.
function(_qwt_is_qt5_build lib out)
  set(${out} FALSE PARENT_SCOPE)
  if(EXISTS "${lib}")
    file(STRINGS "${lib}" _qt5 REGEX "^libQt5(Core|Widgets|Gui)\\.so" LIMIT_COUNT 1)
    if(_qt5)
      set(${out} TRUE PARENT_SCOPE)
    endif()
  endif()
endfunction()

# ---- (a) a prefix from the hints: lib/libqwt.so + include/qwt.h ------------
if(NOT Qwt_LIBRARY OR NOT Qwt_INCLUDE_DIR)
  foreach(_qwt_prefix IN LISTS _qwt_hint_prefixes)
    unset(_qwt_lib CACHE)
    unset(_qwt_inc CACHE)
    find_library(_qwt_lib NAMES qwt
      PATHS "${_qwt_prefix}"
      PATH_SUFFIXES lib lib64 "lib/${CMAKE_LIBRARY_ARCHITECTURE}"
      NO_DEFAULT_PATH)
    find_path(_qwt_inc NAMES qwt.h qwt_global.h
      PATHS "${_qwt_prefix}"
      PATH_SUFFIXES include
      NO_DEFAULT_PATH)
    if(_qwt_lib AND _qwt_inc AND EXISTS "${_qwt_inc}/qwt_global.h")
      _qwt_is_qt5_build("${_qwt_lib}" _qwt_qt5)
      if(_qwt_qt5)
        message(STATUS "Qwt: ignoring ${_qwt_lib} (built for Qt 5)")
      else()
        set(Qwt_LIBRARY "${_qwt_lib}" CACHE FILEPATH "Qwt (Qt 6) library" FORCE)
        set(Qwt_INCLUDE_DIR "${_qwt_inc}" CACHE PATH "Directory containing qwt.h" FORCE)
        break()
      endif()
    endif()
  endforeach()
  unset(_qwt_lib CACHE)
  unset(_qwt_inc CACHE)
endif()

# ---- (b) system package: libqwt-qt6.so + <include>/qwt/qwt.h ---------------
if(NOT Qwt_LIBRARY OR NOT Qwt_INCLUDE_DIR)
  find_library(Qwt_LIBRARY NAMES qwt-qt6 DOC "Qwt (Qt 6) library")
  find_path(Qwt_INCLUDE_DIR NAMES qwt.h
    PATH_SUFFIXES qwt qt6/qwt qwt-qt6 qwt6
    DOC "Directory containing qwt.h")
endif()

# ---- version ---------------------------------------------------------------
unset(Qwt_VERSION)
if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line
    REGEX "^#[ \t]*define[ \t]+QWT_VERSION_STR[ \t]+\"[^\"]*\"")
  if(_qwt_version_line MATCHES "\"([^\"]*)\"")
    set(Qwt_VERSION "${CMAKE_MATCH_1}")
  endif()
endif()

find_package_handle_standard_args(Qwt
  REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION
  REASON_FAILURE_MESSAGE
    "Qwt for Qt 6 not found. Run scripts/install-deps.sh and pass -DQWT_ROOT=<prefix it prints>, or install libqwt-qt6-dev.")

if(Qwt_FOUND)
  set(Qwt_INCLUDE_DIRS "${Qwt_INCLUDE_DIR}")
  set(Qwt_LIBRARIES Qwt::Qwt)

  if(NOT TARGET Qt6::Widgets OR NOT TARGET Qt6::Svg OR NOT TARGET Qt6::PrintSupport
     OR NOT TARGET Qt6::Concurrent)
    find_package(Qt6 REQUIRED COMPONENTS Widgets Svg PrintSupport Concurrent)
  endif()

  if(NOT TARGET Qwt::Qwt)
    add_library(Qwt::Qwt SHARED IMPORTED)
    set_target_properties(Qwt::Qwt PROPERTIES
      IMPORTED_LOCATION "${Qwt_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
      INTERFACE_COMPILE_DEFINITIONS QWT_DLL
      INTERFACE_LINK_LIBRARIES "Qt6::Widgets;Qt6::Svg;Qt6::PrintSupport;Qt6::Concurrent")
  endif()
endif()

mark_as_advanced(Qwt_LIBRARY Qwt_INCLUDE_DIR)
unset(_qwt_hint_prefixes)
unset(_qwt_prefix)
unset(_qwt_p)
unset(_qwt_qt5)
unset(_qwt_version_line)
