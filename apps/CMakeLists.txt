file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ibis ${app_srcs})
target_link_libraries(ibis PRIVATE ibis_experiment ibis_sweep ibis_calibration ibis_inputs ibis_replay ibis_planning ibis_interop ibis_io)
target_compile_options(ibis PRIVATE -Wall -Wextra)
