# QtTest suites for the core library (no GUI).
foreach(name tst_papertables tst_formulations tst_geometry tst_simulation tst_parameter_table tst_engine
    tst_cycle tst_sweep tst_atlas tst_rk4_batch tst_parallel)
  add_executable(${name} ${name}.cpp tolerances.h test_scale.h)
  target_link_libraries(${name} PRIVATE stickslip_core Qt6::Test stickslip_warnings)
  add_test(NAME ${name} COMMAND ${name})
endforeach()
set_tests_properties(tst_papertables tst_engine PROPERTIES TIMEOUT 900)
