cmake_minimum_required(VERSION 3.10)
project(warehousim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS goto_protocol map_processing mission_planner roscpp rosgraph_msgs task_scheduler warehouse_model warehouse_msgs warehouse_params)
find_package(Boost REQUIRED COMPONENTS program_options)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME}_core CATKIN_DEPENDS goto_protocol map_processing mission_planner roscpp rosgraph_msgs task_scheduler warehouse_model warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(${PROJECT_NAME}_core
  src/batch_run.cpp
  src/command_line.cpp
  src/footprint.cpp
  src/hall_check.cpp
  src/lock_step.cpp
  src/monitor.cpp
  src/sim_params.cpp
  src/sim_world.cpp
  src/vehicle_faults.cpp)
target_link_libraries(${PROJECT_NAME}_core ${goto_protocol_LIBRARIES} ${map_processing_LIBRARIES} ${mission_planner_LIBRARIES}
                      ${task_scheduler_LIBRARIES} ${warehouse_model_LIBRARIES} ${warehouse_params_LIBRARIES} ${Boost_LIBRARIES})

add_executable(${PROJECT_NAME} src/warehousim_main.cpp)
target_link_libraries(${PROJECT_NAME} ${PROJECT_NAME}_core)

# The fleet behind the GoTo port, under roslaunch.
add_executable(${PROJECT_NAME}_node src/fleet_node.cpp src/fleet_ros.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

# Benchmarks: built by `make bench` (target benchmarks), never by the default build.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
# scale_benchmark (make bench-scale) is long: built with them, but not named *_bench, so make bench leaves it out.
foreach(bench batch_bench hall_bench mapd_bench scale_benchmark)
  add_executable(${bench} EXCLUDE_FROM_ALL bench/${bench}.cpp)
  target_include_directories(${bench} PRIVATE test)
  target_link_libraries(${bench} ${PROJECT_NAME}_core)
  target_compile_definitions(${bench} PRIVATE
    WAREHOUSIM_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps"
    WAREHOUSIM_ORDERS="${CMAKE_CURRENT_SOURCE_DIR}/../../../orders")
  add_dependencies(benchmarks ${bench})
endforeach()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/batch_run_test.cpp
    test/lifelong_test.cpp
    test/command_line_test.cpp
    test/lock_step_test.cpp
    test/mapd_test.cpp
    test/lower_bound_test.cpp
    test/sim_params_test.cpp
    test/sim_world_test.cpp
    test/vehicle_faults_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    WAREHOUSIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml"
    WAREHOUSIM_CALIBRATED="${CMAKE_CURRENT_SOURCE_DIR}/config/ode_calibrated.yaml"
    WAREHOUSIM_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps"
    WAREHOUSIM_ORDERS="${CMAKE_CURRENT_SOURCE_DIR}/../../../orders")
  # The generated-hall suite: maps/generate.py's halls for fixed seeds, and the sample halls.
  catkin_add_gtest(${PROJECT_NAME}_halls_test test/hall_suite_test.cpp)
  target_link_libraries(${PROJECT_NAME}_halls_test ${PROJECT_NAME}_core GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_halls_test PRIVATE
    WAREHOUSIM_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps"
    WAREHOUSIM_ORDERS="${CMAKE_CURRENT_SOURCE_DIR}/../../../orders")
endif()

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS batch_bench hall_bench mapd_bench scale_benchmark OPTIONAL RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
