cmake_minimum_required(VERSION 3.10)
project(agv_controller)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs move_base_msgs nav_msgs roscpp tf2_ros warehouse_geometry warehouse_msgs
                                        warehouse_params)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib geometry_msgs move_base_msgs nav_msgs roscpp tf2_ros warehouse_geometry warehouse_msgs warehouse_params
  DEPENDS EIGEN3)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: localisation, path following, move_base's planning, lift answers.
add_library(${PROJECT_NAME}_core
  src/controller.cpp
  src/controller_params.cpp
  src/ekf.cpp
  src/grid_planner.cpp
  src/lift_tracker.cpp
  src/odom_history.cpp
  src/path_follower.cpp)

add_executable(${PROJECT_NAME}_node src/controller_ros.cpp src/node_main.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/controller_params_test.cpp
    test/ekf_test.cpp
    test/follower_test.cpp
    test/grid_planner_test.cpp
    test/lift_tracker_test.cpp
    test/odom_history_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${warehouse_params_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    AGV_CONTROLLER_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml")
endif()

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
