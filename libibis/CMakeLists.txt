# libibis: one static library per module, libibis/<module>/{include/ibis/<module>,src}.
#
# Each module sees only its own headers and those of the modules it links: the include
# directories follow the link graph, so a controller source cannot even include a world or
# robot header (test/isolation proves it with a compile that must fail). Data flows one way:
#   world -> robot -> sensors -> faults -> (localisation) -> control -> wheel commands -> robot
# MRPT, OMPL, OctoMap and Bullet headers stay inside the modules that speak their types.
#
#   module        role
#   core          geometry, random streams, errors, sensor descriptions and readings, the sensor registry
#   io            strict YAML (file:line: key.path errors)
#   world         worlds, their loader, exact ray casting, body contact and clearance
#   robot         the skid-steer platform
#   sensors       the robot file and the simulated sensor suite
#   faults        the fault vocabulary, the injector, detection scoring
#   control       the IBIS algorithm (links only core, io and MRPT's grid map and planner: it cannot see ground truth)
#   teleop        teleoperation: scripted commands and operator models
#   localisation  GPS/INS EKF, GPS integrity monitor, localisation metrics
#   planning      reference paths (the only OMPL user)
#   worldgen      generated worlds of nine kinds, solvable by the exact planner, with difficulty metrics
#   metrics       the study's quality indices
#   navigation    the IBIS controller and the baselines as MRPT navigators
#   interop       MRPT observations, rawlogs, 3D scenes, OctoMap export
#   sim           the simulated robot in its world
#   experiment    experiment files, the closed-loop runner, drives, comparisons, provenance
#   sweep         sensitivity sweeps
#   calibration   least-squares fit of the unpublished gains (Ceres)
#   replay        MRPT rawlogs read into sensor frames, open-loop replay of the controller, fault injection into logs
#   inputs        every kind of user file, recognised and validated (ibis validate)

function(ibis_module name)
  cmake_parse_arguments(M "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  add_library(ibis_${name} STATIC ${srcs})
  add_library(ibis::${name} ALIAS ibis_${name})
  target_include_directories(ibis_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
                                                 $<INSTALL_INTERFACE:include>)
  target_link_libraries(ibis_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  target_compile_options(ibis_${name} PRIVATE -Wall -Wextra)
  set_target_properties(ibis_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY IBIS_MODULES ibis_${name})
  install(TARGETS ibis_${name} EXPORT ibisTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

ibis_module(core PUBLIC Eigen3::Eigen)
target_compile_definitions(ibis_core PRIVATE IBIS_VERSION="${PROJECT_VERSION}" IBIS_GIT_REVISION="${IBIS_GIT_REVISION}")
# core/data_files.h: where the shipped maps/ and experiments/ are found (installed or source tree).
target_compile_definitions(ibis_core PRIVATE IBIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           IBIS_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}" IBIS_INSTALL_FULL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}")
ibis_module(io PUBLIC ibis_core yaml-cpp PRIVATE ZLIB::ZLIB)
ibis_module(world PUBLIC ibis_core PRIVATE ibis_io)
ibis_module(robot PUBLIC ibis_world PRIVATE ibis_io)
ibis_module(sensors PUBLIC ibis_world ibis_robot PRIVATE ibis_io mrpt::topography)
# The IBIS robot file built into the library (`ibis defaults robot`, sensors::defaultRobot).
set(IBIS_ROBOT_FILE ${PROJECT_SOURCE_DIR}/experiments/robots/ibis.yaml)
file(READ ${IBIS_ROBOT_FILE} IBIS_DEFAULT_ROBOT_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${IBIS_ROBOT_FILE})
configure_file(sensors/src/default_robot.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_robot.cpp @ONLY)
target_sources(ibis_sensors PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/default_robot.cpp)
ibis_module(control PUBLIC ibis_core PRIVATE ibis_io mrpt::nav mrpt::maps)
ibis_module(teleop PUBLIC ibis_core PRIVATE ibis_io)
ibis_module(faults PUBLIC ibis_core PRIVATE ibis_sensors ibis_io)
ibis_module(localisation PUBLIC ibis_core ibis_robot PRIVATE ibis_sensors ibis_io mrpt::bayes mrpt::topography)
ibis_module(planning PUBLIC ibis_world PRIVATE ${OMPL_LIBRARIES} ibis_io)
target_include_directories(ibis_planning PRIVATE ${OMPL_INCLUDE_DIRS})
ibis_module(worldgen PUBLIC ibis_world PRIVATE ibis_planning ibis_io)
ibis_module(metrics PUBLIC ibis_core)
ibis_module(navigation PUBLIC ibis_control ibis_robot mrpt::nav
                       PRIVATE ibis_sensors ibis_io mrpt::kinematics mrpt::maps)
ibis_module(interop PUBLIC ibis_sensors
                    PRIVATE ibis_io mrpt::obs mrpt::opengl mrpt::topography mrpt::io mrpt::maps ${OCTOMAP_LIBRARIES})
target_include_directories(ibis_interop PRIVATE ${OCTOMAP_INCLUDE_DIRS})
ibis_module(sim PUBLIC ibis_world ibis_robot ibis_sensors)
ibis_module(experiment PUBLIC ibis_sim ibis_control ibis_teleop ibis_metrics ibis_faults ibis_localisation
                              ibis_planning ibis_navigation ibis_interop
                       PRIVATE ibis_io mrpt::nav mrpt::io mrpt::maps mrpt::kinematics)
target_compile_definitions(ibis_experiment PRIVATE IBIS_VERSION="${PROJECT_VERSION}" IBIS_GIT_REVISION="${IBIS_GIT_REVISION}")
ibis_module(sweep PUBLIC ibis_experiment PRIVATE ibis_worldgen ibis_io)
ibis_module(calibration PUBLIC ibis_experiment PRIVATE ibis_sweep ibis_io Ceres::ceres)
find_package(ZLIB REQUIRED)
ibis_module(replay PUBLIC ibis_experiment
                   PRIVATE ibis_io mrpt::obs mrpt::io mrpt::nav mrpt::kinematics mrpt::maps ZLIB::ZLIB)
ibis_module(inputs PUBLIC ibis_core PRIVATE ibis_calibration ibis_sweep ibis_experiment ibis_teleop ibis_replay ibis_io)

# ibis::ibis: every module, for downstream projects (find_package(ibis); examples/downstream/).
get_property(ibis_all_modules GLOBAL PROPERTY IBIS_MODULES)
add_library(ibis_library INTERFACE)
add_library(ibis::ibis ALIAS ibis_library)
target_link_libraries(ibis_library INTERFACE ${ibis_all_modules})
set_target_properties(ibis_library PROPERTIES EXPORT_NAME ibis)
install(TARGETS ibis_library EXPORT ibisTargets)
install(EXPORT ibisTargets NAMESPACE ibis:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ibis)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ibisConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/ibisConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ibis PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ibisConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ibisConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ibisConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ibis)
