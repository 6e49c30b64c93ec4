cmake_minimum_required(VERSION 3.10)
project(goto_bridge)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs goto_protocol roscpp warehouse_msgs warehouse_params)
find_package(Boost REQUIRED COMPONENTS system)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib geometry_msgs goto_protocol roscpp warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})

# ROS-free core: the command queue and reports on goto_protocol's GotoClient.
add_library(${PROJECT_NAME}_core src/bridge.cpp src/bridge_params.cpp)
target_link_libraries(${PROJECT_NAME}_core ${goto_protocol_LIBRARIES} ${warehouse_params_LIBRARIES})

add_executable(${PROJECT_NAME}_node src/bridge_ros.cpp src/node_main.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/bridge_params_test.cpp test/bridge_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${Boost_LIBRARIES} ${warehouse_params_LIBRARIES}
                        GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE GOTO_BRIDGE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml")
endif()

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
