# libibis: one static library per module, so the linker enforces the data flow
#   world -> robot -> sensors -> (faults) -> control -> robot
# The controller library (ibis_control) links only ibis_core: it cannot see ground truth.
# MRPT is confined to the targets that need it (ibis_sensors for WGS-84, ibis_mrpt for
# observations/rawlogs/scenes/navigator); its headers never appear in ibis_core/world/control headers.

function(ibis_module name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

ibis_module(ibis_core core)
target_link_libraries(ibis_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_definitions(ibis_core PRIVATE IBIS_VERSION="${PROJECT_VERSION}" IBIS_GIT_REVISION="${IBIS_GIT_REVISION}")

ibis_module(ibis_io io)
target_link_libraries(ibis_io PUBLIC ibis_core yaml-cpp)

ibis_module(ibis_world world)
target_link_libraries(ibis_world PUBLIC ibis_core PRIVATE ibis_io)

ibis_module(ibis_robot robot)
target_link_libraries(ibis_robot PUBLIC ibis_world PRIVATE ibis_io)

ibis_module(ibis_sensors sensors)
target_link_libraries(ibis_sensors PUBLIC ibis_world ibis_robot PRIVATE ibis_io mrpt::topography)

ibis_module(ibis_control control)
target_link_libraries(ibis_control PUBLIC ibis_core PRIVATE ibis_io)

# Fault vocabulary, injector (between the ideal sensors and the controller), detection scoring.
ibis_module(ibis_faults faults)
target_link_libraries(ibis_faults PUBLIC ibis_core ibis_sensors PRIVATE ibis_io)

# GPS/INS EKF (mrpt::bayes), GPS integrity monitor, operator models, localisation metrics.
ibis_module(ibis_localisation localisation)
target_link_libraries(ibis_localisation PUBLIC ibis_core ibis_sensors ibis_control
                      PRIVATE ibis_io mrpt::bayes mrpt::topography)

# OMPL reference planners, the exact optimum (visibility graph) and plan reports. OMPL headers stay
# inside libibis/src/planning.
ibis_module(ibis_planning planning)
target_include_directories(ibis_planning PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ibis_planning PUBLIC ibis_world PRIVATE ${OMPL_LIBRARIES} ibis_io)

ibis_module(ibis_metrics metrics)
target_link_libraries(ibis_metrics PUBLIC ibis_core)

# Everything that speaks MRPT/OctoMap/Bullet types: observations, rawlogs, 3D scenes,
# OctoMap export, the MRPT navigator adapter.
ibis_module(ibis_mrpt mrpt)
target_include_directories(ibis_mrpt PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${BULLET_INCLUDE_DIRS})
target_link_libraries(ibis_mrpt PUBLIC ibis_sensors ibis_control
                      PRIVATE mrpt::obs mrpt::opengl mrpt::topography mrpt::nav mrpt::kinematics mrpt::io mrpt::maps
                              ${OCTOMAP_LIBRARIES} ${BULLET_LIBRARIES})

ibis_module(ibis_experiment experiment)
target_compile_definitions(ibis_experiment PRIVATE IBIS_VERSION="${PROJECT_VERSION}" IBIS_GIT_REVISION="${IBIS_GIT_REVISION}")
target_link_libraries(ibis_experiment PUBLIC ibis_sensors ibis_control ibis_metrics ibis_mrpt ibis_faults ibis_localisation ibis_planning
                      PRIVATE ibis_io yaml-cpp mrpt::nav mrpt::io mrpt::maps mrpt::kinematics Ceres::ceres)
