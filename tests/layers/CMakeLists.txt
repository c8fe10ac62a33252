# The layer check of the build (cmake/check_layers.cmake) on a fixture of three folders: an
# include outside a layer's table is refused with the file, the header and the allowed layers;
# the same tree with the use in its table passes.
set(_fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
add_test(NAME layers_refuse_a_forbidden_include
  COMMAND ${CMAKE_COMMAND} -DTABLE=${_fixture}/broken.txt -DROOT=${_fixture}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers_refuse_a_forbidden_include PROPERTIES
  PASS_REGULAR_EXPRESSION "fix/other/c.h: includes fix/high/b.h \\(layer high\\), but layer other may use only: low"
  FAIL_REGULAR_EXPRESSION "keeps to its table")
add_test(NAME layers_accept_the_table
  COMMAND ${CMAKE_COMMAND} -DTABLE=${_fixture}/clean.txt -DROOT=${_fixture}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers_accept_the_table PROPERTIES PASS_REGULAR_EXPRESSION "keeps to its table")
