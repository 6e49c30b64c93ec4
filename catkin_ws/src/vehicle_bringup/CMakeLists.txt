cmake_minimum_required(VERSION 3.10)
project(vehicle_bringup)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

# One vehicle's on-board stack under roslaunch (launch/vehicle.launch: agv_controller and goto_bridge), kept
# apart so that neither of the two depends on the other. The C++ is the rostest's only.
find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs goto_protocol move_base_msgs nav_msgs roscpp tf2_ros
                                        warehouse_msgs)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  # One vehicle end to end under roslaunch: launch/vehicle.launch over a kinematic stand-in driver, the test
  # node playing the scheduler with goto_protocol's GotoServer.
  find_package(rostest REQUIRED)
  include_directories(${catkin_INCLUDE_DIRS})
  add_rostest_gtest(${PROJECT_NAME}_rostest test/vehicle.test test/vehicle_rostest.cpp)
  target_link_libraries(${PROJECT_NAME}_rostest ${catkin_LIBRARIES} GTest::gtest)
  add_dependencies(${PROJECT_NAME}_rostest ${catkin_EXPORTED_TARGETS})
endif()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
