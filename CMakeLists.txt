cmake_minimum_required(VERSION 3.25)

project(stickslip
  VERSION 0.1.0
  DESCRIPTION "Stick-slip oscillator explorer"
  LANGUAGES CXX)

# ---- language and build type ------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

get_property(_stickslip_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT _stickslip_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Debug, Release, RelWithDebInfo, MinSizeRel)" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

# Release uses -O2 instead of CMake's default -O3. Done once, on the first
# configure, so that a value given with -DCMAKE_CXX_FLAGS_RELEASE=... later wins.
if(NOT _STICKSLIP_RELEASE_FLAGS_DONE)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_CXX_FLAGS_RELEASE MATCHES "-O3")
    string(REPLACE "-O3" "-O2" _stickslip_release_flags "${CMAKE_CXX_FLAGS_RELEASE}")
    set(CMAKE_CXX_FLAGS_RELEASE "${_stickslip_release_flags}" CACHE STRING
      "Flags used by the CXX compiler during RELEASE builds." FORCE)
  endif()
  set(_STICKSLIP_RELEASE_FLAGS_DONE ON CACHE INTERNAL "")
endif()

# All executables (apps, tests, benchmarks) go to <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(PREPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# ---- options -------------------------------------------------------------------
# STICKSLIP_GUI=OFF builds the core, the command line and their tests only (no ui/, no
# stickslip-explorer, no GUI tests): no Qt Widgets and no Qwt needed.
option(STICKSLIP_GUI "Build the explorer, its views and their tests (Qt Widgets, Qwt)" ON)
# Warnings are errors for the project's own targets (those linking stickslip_warnings below);
# Qt, Qwt and Eigen headers come in as SYSTEM includes of their imported targets.
option(STICKSLIP_WERROR "Treat compiler warnings as errors in the project's own code" OFF)
# AddressSanitizer + UndefinedBehaviorSanitizer for everything built here; the first undefined
# behaviour ends the process (no recovery). Used by .ci/run in its own build folder.
option(STICKSLIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(STICKSLIP_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "STICKSLIP_SANITIZE needs GCC or Clang")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "AddressSanitizer + UndefinedBehaviorSanitizer: on")
endif()

# ---- dependencies -------------------------------------------------------------
if(STICKSLIP_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent Test)
else()
  find_package(Qt6 REQUIRED COMPONENTS Core Test)
endif()
qt_standard_project_setup()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(STICKSLIP_GUI)
  # Qwt for Qt 6: pass -DQWT_ROOT=<prefix> (scripts/build.sh does, with the
  # prefix printed by scripts/install-deps.sh); see cmake/FindQwt.cmake.
  find_package(Qwt REQUIRED)
  message(STATUS "Qwt ${Qwt_VERSION}: ${Qwt_LIBRARY} (headers in ${Qwt_INCLUDE_DIR})")
endif()

option(STICKSLIP_BENCHMARKS "Build the Google Benchmark benchmarks" ON)
if(STICKSLIP_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    message(STATUS "Google Benchmark ${benchmark_VERSION}: benchmarks enabled")
  else()
    message(WARNING "STICKSLIP_BENCHMARKS is ON but Google Benchmark was not found "
                    "(install libbenchmark-dev); benchmarks are skipped")
  endif()
endif()
# Subdirectories test this to decide whether to add benchmark targets.
if(STICKSLIP_BENCHMARKS AND benchmark_FOUND)
  set(STICKSLIP_BUILD_BENCHMARKS ON)
else()
  set(STICKSLIP_BUILD_BENCHMARKS OFF)
endif()

# ---- warnings -----------------------------------------------------------------
# Link this INTERFACE target PRIVATE-ly to project targets:
#   target_link_libraries(foo PRIVATE stickslip_warnings)
# or call stickslip_enable_warnings(foo).
add_library(stickslip_warnings INTERFACE)
add_library(stickslip::warnings ALIAS stickslip_warnings)
target_compile_options(stickslip_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic>
  $<$<CXX_COMPILER_ID:MSVC>:/W4>)
if(STICKSLIP_WERROR)
  target_compile_options(stickslip_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Werror>
    $<$<CXX_COMPILER_ID:MSVC>:/WX>)
endif()

function(stickslip_enable_warnings)
  foreach(_target IN LISTS ARGN)
    target_link_libraries(${_target} PRIVATE stickslip_warnings)
  endforeach()
endfunction()

# ---- install, package, fuzz: options (the rules are in the block at the end) ------
# Standard install folders (bin, share, share/man) for the install() rules of every part.
include(GNUInstallDirs)
# libFuzzer targets of the parsers (tests/fuzz): needs clang; scripts/fuzz.sh builds them in
# build-fuzz/. Their corpus is replayed in every build by tests/fuzz (no libFuzzer needed).
option(STICKSLIP_FUZZ "Build the libFuzzer targets (clang; -fsanitize=fuzzer,address,undefined)" OFF)
if(STICKSLIP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STICKSLIP_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # The code that reads the inputs is instrumented for coverage and checked by the sanitizers
  # (the block at the end names the libraries; tests/fuzz the targets, which link libFuzzer's
  # main). The ui library the explorer's parser links for its view names is not: instrumenting
  # it would double the build and teach the fuzzer nothing about parsing.
  set(STICKSLIP_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
  # Every executable links the sanitizer runtimes (it may link an instrumented library).
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- project parts ------------------------------------------------------------
enable_testing()

# core/, ui/, app/ and tests/ are added when they exist.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()
if(STICKSLIP_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# Qwt smoke test (owned by the build infrastructure, added from here).
if(STICKSLIP_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/qwt_smoke/CMakeLists.txt
   AND NOT TARGET tst_qwtsmoke)
  add_subdirectory(tests/qwt_smoke)
endif()

# Top-level benchmarks directory, if there is one (tests/bench is added by tests/).
if(STICKSLIP_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()

# ---- install, package, fuzz ----------------------------------------------------
# cmake --install build --prefix P: cmake/Install.cmake (executables, private Qwt, desktop entry,
# icons, metainfo, man pages); cpack -G DEB: cmake/Packaging.cmake (scripts/package.sh).
include(Install)
include(Packaging)
# The session file's reader (QtCore only): linked by ui/ and read by tests/fuzz, so it exists in
# every configuration, also without the GUI.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/persist/CMakeLists.txt)
  add_subdirectory(ui/persist)
endif()
# STICKSLIP_FUZZ: the libraries under the parsers get the fuzz instrumentation.
if(STICKSLIP_FUZZ)
  foreach(_stickslip_lib stickslip_core stickslip_options stickslip_cli stickslip_session)
    if(TARGET ${_stickslip_lib})
      target_compile_options(${_stickslip_lib} PRIVATE ${STICKSLIP_FUZZ_FLAGS})
    endif()
  endforeach()
  # The explorer's parser only asks the ui library for names (views, export suffixes): built
  # unoptimized, it compiles in a fraction of the time.
  get_property(_stickslip_ui_layers GLOBAL PROPERTY STICKSLIP_LAYERS)
  foreach(_stickslip_layer IN LISTS _stickslip_ui_layers)
    get_property(_stickslip_layer_target GLOBAL PROPERTY STICKSLIP_LAYER_${_stickslip_layer}_TARGET)
    if(TARGET ${_stickslip_layer_target})
      target_compile_options(${_stickslip_layer_target} PRIVATE -O0)
    endif()
  endforeach()
endif()
# The fuzz targets and their corpus replay (tests/fuzz), the install tree and the package
# (tests/install).
foreach(_stickslip_dir tests/fuzz tests/install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_stickslip_dir}/CMakeLists.txt)
    add_subdirectory(${_stickslip_dir})
  endif()
endforeach()
