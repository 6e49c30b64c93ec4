cmake_minimum_required(VERSION 3.10)
project(task_scheduler)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS goto_protocol map_processing roscpp visualization_msgs warehouse_msgs
                                        warehouse_params)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS goto_protocol map_processing roscpp visualization_msgs warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: resources, fleet state, safety tests, supervisor, routing, the task scheduler and its GoTo side
# (fleet_link.h), and the node's journal (scheduler_journal.h), written in the GoTo wire's text encoding.
add_library(${PROJECT_NAME}_core
  src/banker_safety.cpp
  src/conflict_zones.cpp
  src/fleet_link.cpp
  src/fleet_planner.cpp
  src/fleet_state.cpp
  src/footprint_shapes.cpp
  src/grant_rule.cpp
  src/invariants.cpp
  src/lookahead_safety.cpp
  src/modified_banker_safety.cpp
  src/motion_model.cpp
  src/plan_graph.cpp
  src/report_clock.cpp
  src/request_decision.cpp
  src/resource_model.cpp
  src/resource_well_formed.cpp
  src/route_geometry.cpp
  src/safety_test.cpp
  src/scheduler_journal.cpp
  src/scheduler_params.cpp
  src/sequential_completion.cpp
  src/supervisor.cpp
  src/task_scheduler.cpp
  src/task_scheduler_breakdown.cpp
  src/timed_planner.cpp
  src/tpg_rule.cpp
  src/vehicle_metrics.cpp
  src/verdict.cpp)
target_link_libraries(${PROJECT_NAME}_core ${goto_protocol_LIBRARIES} ${map_processing_LIBRARIES} ${warehouse_params_LIBRARIES})

# The resources of a floorplan from the command line: counts, well-formedness, endpoints without room of their own.
add_executable(resource_tool src/resource_tool.cpp)
target_link_libraries(resource_tool ${PROJECT_NAME}_core)

add_executable(${PROJECT_NAME}_node src/route_markers.cpp src/task_scheduler_journal.cpp src/task_scheduler_node.cpp
                                  src/task_scheduler_ros.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

# Benchmarks: built by `make bench` (target benchmarks), never by the default build.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
foreach(bench supervisor_bench supervisor_stress)
  add_executable(${bench} EXCLUDE_FROM_ALL bench/${bench}.cpp)
  target_include_directories(${bench} PRIVATE test)
  target_link_libraries(${bench} ${PROJECT_NAME}_core)
  target_compile_definitions(${bench} PRIVATE TASK_SCHEDULER_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps")
  add_dependencies(benchmarks ${bench})
endforeach()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/banker_safety_test.cpp
    test/conflict_zones_test.cpp
    test/exhaustive_verification_test.cpp
    test/fleet_link_test.cpp
    test/fleet_planner_test.cpp
    test/fleet_state_test.cpp
    test/plan_graph_test.cpp
    test/planner_sync_test.cpp
    test/report_clock_test.cpp
    test/resource_model_test.cpp
    test/scheduler_commands_test.cpp
    test/scheduler_journal_test.cpp
    test/scheduler_params_test.cpp
    test/stress_test.cpp
    test/supervisor_test.cpp
    test/tpg_verification_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    TASK_SCHEDULER_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml"
    TASK_SCHEDULER_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps" TASK_SCHEDULER_STRESS_SETS=10000)
  # The whole exhaustive verification of tpg (minutes, gigabytes): a benchmark, run by `make bench`.
  add_executable(tpg_verification_bench EXCLUDE_FROM_ALL test/tpg_verification_test.cpp)
  target_include_directories(tpg_verification_bench PRIVATE test)
  target_link_libraries(tpg_verification_bench ${PROJECT_NAME}_core GTest::gtest_main)
  target_compile_definitions(tpg_verification_bench PRIVATE TPG_VERIFICATION_FULL=1)
  add_dependencies(benchmarks tpg_verification_bench)
  catkin_add_gtest(${PROJECT_NAME}_markers_test src/route_markers.cpp test/route_markers_test.cpp)
  target_link_libraries(${PROJECT_NAME}_markers_test ${PROJECT_NAME}_core ${catkin_LIBRARIES} GTest::gtest_main)
  add_dependencies(${PROJECT_NAME}_markers_test ${catkin_EXPORTED_TARGETS})
endif()

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS resource_tool ${PROJECT_NAME}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS supervisor_bench supervisor_stress tpg_verification_bench OPTIONAL RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
