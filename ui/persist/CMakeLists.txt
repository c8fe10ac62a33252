# stickslip_session: the session file's reader and writer on QtCore and the core only (no
# widgets, no Qwt), for the explorer (stickslip_ui links it) and for tests/fuzz.
add_library(stickslip_session STATIC session_file.cpp session_file.h file_writer.cpp file_writer.h)
set_target_properties(stickslip_session PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_include_directories(stickslip_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stickslip_session PUBLIC stickslip_core stickslip_files Qt6::Core)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip_session PRIVATE stickslip_warnings)
endif()
