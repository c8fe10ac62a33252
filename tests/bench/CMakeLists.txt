# Google Benchmark targets: speed is measured here, never asserted in a test.
if(NOT STICKSLIP_BUILD_BENCHMARKS)
  return()
endif()
add_executable(bench_core bench_core.cpp)
# stickslip_cli: the samples CSV's number formatting (app/stickslip/number_format.h).
target_link_libraries(bench_core PRIVATE stickslip_core stickslip_cli benchmark::benchmark stickslip_warnings)
add_executable(bench_analyses bench_analyses.cpp)
target_link_libraries(bench_analyses PRIVATE stickslip_core benchmark::benchmark stickslip_warnings)
