# stickslip_options: what both command lines share, plain C++ on the core (no Qt): strict option
# values and the model options read through the parameter table, with the same messages.
add_library(stickslip_options STATIC
  model_options.cpp
  model_options.h
  option_values.cpp
  option_values.h
  usage_error.h
)
set_target_properties(stickslip_options PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_include_directories(stickslip_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stickslip_options PUBLIC stickslip_core)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip_options PRIVATE stickslip_warnings)
endif()

# stickslip_files: the one all-or-nothing writer of both programs (atomic_file.h), plain POSIX
# C++ with no Qt, and the interrupt cleanup of its temporary files. The command line's outputs,
# the explorer's sessions, autosave and exports all go through it.
add_library(stickslip_files STATIC atomic_file.cpp atomic_file.h)
set_target_properties(stickslip_files PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_include_directories(stickslip_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip_files PRIVATE stickslip_warnings)
endif()
