# core: the physics and numerics of the paper. Plain C++17 + Eigen, no Qt.
file(GLOB STICKSLIP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_core STATIC ${STICKSLIP_CORE_SOURCES})
target_include_directories(stickslip_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(stickslip_core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
if(TARGET stickslip_warnings)
  target_link_libraries(stickslip_core PRIVATE stickslip_warnings)
endif()
set_target_properties(stickslip_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The map's AVX-512 lanes (core/rk4_batch_kernel.h), called only where the processor has
# AVX-512F (chosen at run time). Elsewhere the file compiles to nothing.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/rk4_batch_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
