cmake_minimum_required(VERSION 3.10)
project(ode_simulator)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs
  map_processing
  nav_msgs
  roscpp
  rosgraph_msgs
  sensor_msgs
  tf2_ros
  visualization_msgs
  warehouse_geometry
  warehouse_model
  warehouse_msgs
  warehouse_params)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS geometry_msgs map_processing nav_msgs roscpp rosgraph_msgs sensor_msgs tf2_ros visualization_msgs
                 warehouse_geometry warehouse_model warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS} ${ODE_INCLUDE_DIRS})

# The physics world and what the node does with it (Simulation): no ROS (only the map_processing core and ODE).
# World's files, one concern each, share src/world_impl.h.
add_library(${PROJECT_NAME}_core
  src/contacts.cpp
  src/node_params.cpp
  src/odometry.cpp
  src/pallets.cpp
  src/ray_cast.cpp
  src/simulation.cpp
  src/start_poses.cpp
  src/vehicles.cpp
  src/walls.cpp
  src/world.cpp
  src/world_params.cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ODE_CFLAGS_OTHER})
target_link_libraries(${PROJECT_NAME}_core ${map_processing_LIBRARIES} ${warehouse_model_LIBRARIES} ${ODE_LIBRARIES})

# The node: messages in and out.
add_executable(${PROJECT_NAME} src/node_main.cpp src/ode_simulator_ros.cpp)
target_link_libraries(${PROJECT_NAME} ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME} ${catkin_EXPORTED_TARGETS})

# Benchmark: built by `make bench` (target benchmarks), never by the default build.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
add_executable(ode_bench EXCLUDE_FROM_ALL bench/ode_bench.cpp)
target_link_libraries(ode_bench ${PROJECT_NAME}_core)
target_compile_definitions(ode_bench PRIVATE ODE_SIMULATOR_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps")
add_dependencies(benchmarks ode_bench)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test test/simulation_test.cpp test/world_params_test.cpp test/world_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${warehouse_params_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE ODE_SIMULATOR_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps"
                                                          ODE_SIMULATOR_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml")
  add_rostest(test/drive.test)
endif()

install(TARGETS ${PROJECT_NAME} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ode_bench OPTIONAL RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
