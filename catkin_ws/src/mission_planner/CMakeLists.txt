cmake_minimum_required(VERSION 3.10)
project(mission_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS map_processing roscpp warehouse_msgs warehouse_params)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED tinyxml2)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_conversion
               CATKIN_DEPENDS map_processing roscpp warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS} ${TINYXML2_INCLUDE_DIRS})

# ROS-free core: orders, missions, loading order, assignment strategies.
add_library(${PROJECT_NAME}_core
  src/accepted_orders.cpp
  src/annealing.cpp
  src/assignment_problem.cpp
  src/assignment_strategy.cpp
  src/baseline_strategies.cpp
  src/cost_file.cpp
  src/linear_assignment.cpp
  src/mission.cpp
  src/mission_planner.cpp
  src/optimal_strategies.cpp
  src/order_book.cpp
  src/order_stream.cpp
  src/planner_params.cpp
  src/truck_order.cpp)
target_link_libraries(${PROJECT_NAME}_core ${map_processing_LIBRARIES} ${warehouse_params_LIBRARIES} ${TINYXML2_LIBRARIES})

# Missions to and from their message (the node's and warehouse_status's one conversion).
add_library(${PROJECT_NAME}_conversion src/mission_conversion.cpp)
target_link_libraries(${PROJECT_NAME}_conversion ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversion ${catkin_EXPORTED_TARGETS})

add_executable(${PROJECT_NAME}_node src/mission_planner_node.cpp src/mission_planner_ros.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_conversion ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

# Truck orders over time, submitted as a user would (lifelong runs through the ROS graph).
add_executable(order_stream src/order_stream_node.cpp)
target_link_libraries(order_stream ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(order_stream ${catkin_EXPORTED_TARGETS})

foreach(tool assign_tool order_tool)
  add_executable(${tool} src/${tool}.cpp)
  target_link_libraries(${tool} ${PROJECT_NAME}_core ${Boost_LIBRARIES})
endforeach()

# Benchmarks: built by `make bench` (target benchmarks), never by the default build.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
add_executable(munkres_bench EXCLUDE_FROM_ALL bench/munkres_bench.cpp)
target_link_libraries(munkres_bench ${PROJECT_NAME}_core)
target_compile_definitions(munkres_bench PRIVATE
  MUNKRES_BENCH_SCIPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/bench/scipy_lsa.py")
add_dependencies(benchmarks munkres_bench)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/cost_file_test.cpp
    test/linear_assignment_test.cpp
    test/mission_test.cpp
    test/order_book_test.cpp
    test/order_stream_test.cpp
    test/planner_params_test.cpp
    test/planner_test.cpp
    test/recovery_test.cpp
    test/strategy_test.cpp
    test/submit_order_test.cpp
    test/truck_order_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${warehouse_params_LIBRARIES} GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_conversion_test test/mission_conversion_test.cpp)
  target_link_libraries(${PROJECT_NAME}_conversion_test ${PROJECT_NAME}_conversion GTest::gtest_main)
  find_package(rostest REQUIRED)
  add_rostest(test/node.test)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    MISSION_PLANNER_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml"
    MISSION_PLANNER_ORDERS="${CMAKE_CURRENT_SOURCE_DIR}/../../../orders"
    MISSION_PLANNER_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps")
endif()

install(TARGETS ${PROJECT_NAME}_conversion ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
catkin_install_python(PROGRAMS scripts/submit_order DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node order_stream RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS assign_tool order_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS munkres_bench OPTIONAL RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
