cmake_minimum_required(VERSION 3.10)
project(warehouse_status)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs
  map_processing
  mission_planner
  roscpp
  std_msgs
  visualization_msgs
  warehouse_model
  warehouse_msgs
  warehouse_params)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS geometry_msgs map_processing mission_planner roscpp std_msgs visualization_msgs warehouse_model
                 warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

# ROS-free core: the state kept from events, the live metrics, the progress line and the report.
add_library(${PROJECT_NAME}_core
  src/status_params.cpp
  src/status_report.cpp
  src/warehouse_state.cpp)
target_link_libraries(${PROJECT_NAME}_core ${map_processing_LIBRARIES} ${mission_planner_LIBRARIES} ${warehouse_model_LIBRARIES}
                      ${warehouse_params_LIBRARIES} ${YAML_CPP_LIBRARIES})

# The thin node: messages in, status, metrics and markers out.
add_executable(${PROJECT_NAME}_node src/node_main.cpp src/status_markers.cpp src/status_ros.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/analyze_bag test/bag_check.py test/analyze_bag_test.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/status_params_test.cpp test/status_report_test.cpp
    test/warehouse_state_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${warehouse_params_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    WAREHOUSE_STATUS_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml")
  # The markers are the node's (they need roscpp's time and visualization_msgs), tested beside it.
  catkin_add_gtest(${PROJECT_NAME}_markers_test test/status_markers_test.cpp src/status_markers.cpp)
  target_link_libraries(${PROJECT_NAME}_markers_test ${PROJECT_NAME}_core ${catkin_LIBRARIES} GTest::gtest_main)
  find_package(rostest REQUIRED)
  add_rostest(test/bag_replay.test)
  add_rostest(test/analyze_bag.test)
endif()

install(TARGETS ${PROJECT_NAME}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
