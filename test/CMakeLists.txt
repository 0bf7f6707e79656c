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
  target_include_directories(test_${module} PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${BULLET_INCLUDE_DIRS})
  gtest_discover_tests(test_${module} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

ibis_unit_tests(core ibis_core ibis_io)
ibis_unit_tests(io ibis_io)
ibis_unit_tests(world ibis_world ibis_io)
ibis_unit_tests(robot ibis_robot ibis_io)
ibis_unit_tests(sensors ibis_sensors ibis_io mrpt::topography)
ibis_unit_tests(control ibis_control ibis_io)
ibis_unit_tests(faults ibis_faults ibis_control ibis_io)
ibis_unit_tests(metrics ibis_metrics)
ibis_unit_tests(planning ibis_planning ibis_robot ibis_control ibis_io)
ibis_unit_tests(mrpt ibis_mrpt ibis_io mrpt::obs mrpt::opengl mrpt::nav mrpt::topography ${OCTOMAP_LIBRARIES} ${BULLET_LIBRARIES})
ibis_unit_tests(localisation ibis_localisation ibis_sensors ibis_robot ibis_io mrpt::bayes)
ibis_unit_tests(experiment ibis_experiment ibis_io mrpt::nav)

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
    target_link_libraries(${n} PRIVATE ibis_experiment ibis_planning ibis_io benchmark::benchmark mrpt::nav mrpt::opengl
                          ${BULLET_LIBRARIES})
    target_include_directories(${n} PRIVATE ${BULLET_INCLUDE_DIRS})
    target_compile_definitions(${n} PRIVATE IBIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
