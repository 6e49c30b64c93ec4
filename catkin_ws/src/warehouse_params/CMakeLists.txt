cmake_minimum_required(VERSION 3.10)
project(warehouse_params)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

# Parameters declared once: each params struct's visitFields is read strictly by its node (strict_reader.h,
# ros_source.h), held to its config yaml by a test (config_check.h), and set from flat files (flat_yaml.h).
find_package(catkin REQUIRED COMPONENTS roscpp)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME} CATKIN_DEPENDS roscpp)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free: flat yaml files. ros_source.h, header-only, is the one part that needs roscpp.
add_library(${PROJECT_NAME} src/flat_yaml.cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/params_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} GTest::gtest_main)
  # ros_source.h against a parameter server.
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_rostest test/ros_source.test test/ros_source_rostest.cpp)
  target_link_libraries(${PROJECT_NAME}_rostest ${catkin_LIBRARIES} GTest::gtest)
endif()

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
