cmake_minimum_required(VERSION 3.10)
project(warehouse_model)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

# ROS-free: the warehouse's domain rules and a run's figures, one copy for both simulators and
# warehouse_status (they depend on this, not on each other).
find_package(catkin REQUIRED COMPONENTS map_processing mission_planner)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME} CATKIN_DEPENDS map_processing mission_planner)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(${PROJECT_NAME}
  src/lift_rules.cpp
  src/loading_order.cpp
  src/lower_bound.cpp
  src/run_metrics.cpp
  src/timing_model.cpp)
target_link_libraries(${PROJECT_NAME} ${catkin_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/domain_rules_test.cpp test/run_metrics_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} GTest::gtest_main)
endif()

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
