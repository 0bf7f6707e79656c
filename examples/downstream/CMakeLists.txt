# A project of its own that uses an installed ibis:
#   cmake --install build --prefix /opt/ibis
#   cmake -S examples/downstream -B build-downstream -DCMAKE_PREFIX_PATH=/opt/ibis && cmake --build build-downstream
#   build-downstream/cautious_ibis            # runs the paper world with its own speed sub-behaviour
cmake_minimum_required(VERSION 3.16)
project(ibis_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ibis 0.1 REQUIRED)

add_executable(cautious_ibis cautious_ibis.cpp)
target_link_libraries(cautious_ibis PRIVATE ibis::ibis)
# The installed experiment files (worlds, robot, controllers) that the example runs by default.
target_compile_definitions(cautious_ibis PRIVATE IBIS_DATA_DIR="${ibis_DATA_DIR}")
