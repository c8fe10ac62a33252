# QtTest suites (run by ctest) and benchmarks. tests/qwt_smoke is added from the top level.
foreach(dir core cli views view3d figures ui animation files layers bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
