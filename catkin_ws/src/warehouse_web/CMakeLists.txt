cmake_minimum_required(VERSION 3.10)
project(warehouse_web)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS goto_protocol nav_msgs roscpp roslib warehouse_msgs warehouse_params)
find_package(Boost REQUIRED COMPONENTS system)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS goto_protocol nav_msgs roscpp roslib warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})

# ROS-free core: the server (Boost.Beast), its routes and the live state the page shows.
add_library(${PROJECT_NAME}_core
  src/http_routes.cpp
  src/live_state.cpp
  src/web_params.cpp
  src/web_server.cpp)
target_link_libraries(${PROJECT_NAME}_core ${goto_protocol_LIBRARIES} ${Boost_LIBRARIES} nlohmann_json::nlohmann_json Threads::Threads)

# The messages as the page's JSON: plain functions of the message types (no node handle), tested without a master.
add_library(${PROJECT_NAME}_messages src/message_json.cpp)
target_link_libraries(${PROJECT_NAME}_messages nlohmann_json::nlohmann_json)
add_dependencies(${PROJECT_NAME}_messages ${catkin_EXPORTED_TARGETS})

# The thin node: topics in, the planner's services for the page's actions.
add_executable(${PROJECT_NAME}_node src/web_node.cpp src/web_ros.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${PROJECT_NAME}_messages ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/http_routes_test.cpp test/live_state_test.cpp test/web_params_test.cpp
    test/web_server_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${warehouse_params_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    WAREHOUSE_WEB_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml"
    WAREHOUSE_WEB_WWW="${CMAKE_CURRENT_SOURCE_DIR}/www")
  catkin_add_gtest(${PROJECT_NAME}_messages_test test/message_json_test.cpp)
  target_link_libraries(${PROJECT_NAME}_messages_test ${PROJECT_NAME}_messages ${catkin_LIBRARIES} GTest::gtest_main)
  # The page in a real browser on a running warehouse: tests/web_page.test (warehouse_bringup's system tests).
endif()

install(TARGETS ${PROJECT_NAME}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_messages
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch www DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
