# Google Benchmark targets: speed is measured here, never asserted in a test.
if(NOT STICKSLIP_BUILD_BENCHMARKS)
  return()
endif()
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE stickslip_core benchmark::benchmark stickslip_warnings)
add_executable(bench_analyses bench_analyses.cpp)
target_link_libraries(bench_analyses PRIVATE stickslip_core benchmark::benchmark stickslip_warnings)
