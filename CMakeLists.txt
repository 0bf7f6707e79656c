cmake_minimum_required(VERSION 3.16)
project(ibis VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(IBIS_BUILD_TESTS "Build unit tests and benchmarks" ON)
include(GNUInstallDirs)

# --- third-party libraries (Debian 12 packages, installed by scripts/setup.sh)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)         # io: checks that a gzip output (rawlog, navlog, scene) is complete
find_package(CLI11 QUIET)            # header-only; /usr/include/CLI
find_package(Bullet REQUIRED)
find_package(octomap REQUIRED)
find_package(mrpt-poses REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-opengl REQUIRED)
find_package(mrpt-topography REQUIRED)
find_package(mrpt-nav REQUIRED)
find_package(mrpt-kinematics REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(ompl REQUIRED)         # planning module only: ${OMPL_INCLUDE_DIRS}, ${OMPL_LIBRARIES}
find_package(mrpt-bayes REQUIRED)
find_package(Ceres REQUIRED)       # ibis calibrate: least-squares fit of the controller gains

# Revision baked into provenance.json
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE IBIS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT IBIS_GIT_REVISION)
  set(IBIS_GIT_REVISION "unknown")
endif()

add_subdirectory(libibis)
add_subdirectory(apps)
# The shipped worlds, robots, controllers and experiments, beside the installed library and app.
install(DIRECTORY maps experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/ibis)

if(IBIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
