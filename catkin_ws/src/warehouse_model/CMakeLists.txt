cmake_minimum_required(VERSION 3.10)
project(warehouse_model)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

# The warehouse's domain rules and a run's figures, one copy for both simulators and warehouse_status
# (they depend on this, not on each other): a ROS-free library, and the figures' message conversion apart.
find_package(catkin REQUIRED COMPONENTS map_processing mission_planner warehouse_msgs)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME} ${PROJECT_NAME}_conversion
               CATKIN_DEPENDS map_processing mission_planner warehouse_msgs)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(${PROJECT_NAME}
  src/lifelong_metrics.cpp
  src/lift_rules.cpp
  src/loading_order.cpp
  src/lower_bound.cpp
  src/run_metrics.cpp
  src/timing_model.cpp)
target_link_libraries(${PROJECT_NAME} ${map_processing_LIBRARIES} ${mission_planner_LIBRARIES})

# The row as its message (ROS: warehouse_msgs), apart from the ROS-free library.
add_library(${PROJECT_NAME}_conversion src/metrics_conversion.cpp)
target_link_libraries(${PROJECT_NAME}_conversion ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversion ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/domain_rules_test.cpp test/lifelong_metrics_test.cpp test/run_metrics_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_conversion_test test/metrics_conversion_test.cpp)
  target_link_libraries(${PROJECT_NAME}_conversion_test ${PROJECT_NAME}_conversion GTest::gtest_main)
endif()

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_conversion
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
