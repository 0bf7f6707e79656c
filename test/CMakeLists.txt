find_package(GTest REQUIRED)
find_package(benchmark QUIET)
include(GoogleTest)

# One GoogleTest executable per module: test/unit/<module>/*.cpp -> test_<module>.
# Each links only the libraries of its module, so a module's tests build without the rest.
function(ibis_unit_tests module)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${module} ${srcs})
  target_link_libraries(test_${module} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${module} PRIVATE IBIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             IBIS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # test/ itself, for the shared test helpers: #include "support/temp_dir.h"
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OCTOMAP_INCLUDE_DIRS} ${BULLET_INCLUDE_DIRS})
  gtest_discover_tests(test_${module} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# Test support: independent oracles (Bullet contact) and shared fixtures, test/support/.
add_library(ibis_test_support STATIC support/bullet_world.cpp)
target_include_directories(ibis_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(ibis_test_support PUBLIC ibis_world PRIVATE ${BULLET_LIBRARIES})

ibis_unit_tests(core ibis_core ibis_io)
ibis_unit_tests(io ibis_io)
ibis_unit_tests(world ibis_world ibis_io)
ibis_unit_tests(robot ibis_robot ibis_io)
ibis_unit_tests(sensors ibis_sensors ibis_io mrpt::topography)
ibis_unit_tests(control ibis_control ibis_io)
ibis_unit_tests(teleop ibis_teleop ibis_localisation ibis_io)
ibis_unit_tests(faults ibis_faults ibis_sensors ibis_control ibis_io)
ibis_unit_tests(metrics ibis_metrics)
ibis_unit_tests(planning ibis_planning ibis_robot ibis_control ibis_io)
ibis_unit_tests(worldgen ibis_worldgen ibis_planning ibis_io)
ibis_unit_tests(navigation ibis_navigation ibis_sensors ibis_io mrpt::nav mrpt::kinematics mrpt::maps)
ibis_unit_tests(interop ibis_interop ibis_io mrpt::obs mrpt::opengl mrpt::topography mrpt::io ${OCTOMAP_LIBRARIES})
ibis_unit_tests(oracles ibis_world ibis_sensors ibis_interop ibis_test_support ibis_io mrpt::opengl ${BULLET_LIBRARIES})
ibis_unit_tests(localisation ibis_localisation ibis_sensors ibis_robot ibis_io mrpt::bayes)
ibis_unit_tests(sim ibis_sim ibis_io)
ibis_unit_tests(experiment ibis_experiment ibis_sweep ibis_io mrpt::nav)
ibis_unit_tests(sweep ibis_sweep ibis_io)
ibis_unit_tests(calibration ibis_calibration ibis_io)
ibis_unit_tests(replay ibis_replay ibis_experiment ibis_io mrpt::obs mrpt::io mrpt::nav)
# Seeded mutation fuzzing of every loader through inputs::validateFile (IBIS_FUZZ_ITERATIONS).
ibis_unit_tests(fuzz ibis_inputs ibis_io ZLIB::ZLIB)

# Module isolation: the controller's include path holds only core and io (and what they use), so
# a controller source cannot include the world, the robot, the simulated sensors or the fault
# schedule: what it cannot include, it cannot read. Each test compiles test/isolation/probe.cpp
# with ibis_control's include directories and expects "No such file" for the forbidden header.
foreach(forbidden world/world.h robot/platform.h sensors/sensor_suite.h faults/fault_spec.h sim/simulation.h
                  localisation/gps_ins_ekf.h metrics/indices.h)
  string(REPLACE "/" "." tname ${forbidden})
  add_test(NAME isolation.control_cannot_include.${tname}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
                   "-I$<JOIN:$<TARGET_PROPERTY:ibis_control,INCLUDE_DIRECTORIES>,;-I>"
                   "-DPROBE_OWN_HEADER=\"ibis/control/ibis_controller.h\""
                   "-DPROBE_FORBIDDEN_HEADER=\"ibis/${forbidden}\"" ${CMAKE_CURRENT_SOURCE_DIR}/isolation/probe.cpp
           COMMAND_EXPAND_LISTS)
  set_tests_properties(isolation.control_cannot_include.${tname} PROPERTIES
                       PASS_REGULAR_EXPRESSION "ibis/${forbidden}: No such file"
                       FAIL_REGULAR_EXPRESSION "ibis/control/ibis_controller.h: No such file")
endforeach()

# No function in libibis/ or apps/ longer than 100 lines (scripts/dev/function_lengths.py exits 1
# and names each offender).
add_test(NAME lint.function_lengths COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/dev/function_lengths.py libibis apps
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Command-line tests (exit codes, error messages) live in test/cli/*.sh
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:ibis> ${PROJECT_SOURCE_DIR})
endforeach()

# Benchmarks (Google Benchmark): built, not run by ctest. See README "Speed".
if(benchmark_FOUND)
  file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(b ${bench_srcs})
    get_filename_component(n ${b} NAME_WE)
    add_executable(${n} ${b})
    target_link_libraries(${n} PRIVATE ibis_experiment ibis_replay ibis_planning ibis_io ibis_test_support benchmark::benchmark mrpt::nav
                          mrpt::opengl ${BULLET_LIBRARIES})
    target_include_directories(${n} PRIVATE ${BULLET_INCLUDE_DIRS})
    target_compile_definitions(${n} PRIVATE IBIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
