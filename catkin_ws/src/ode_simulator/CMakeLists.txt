cmake_minimum_required(VERSION 3.10)
project(ode_simulator)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS map_processing)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME}_core CATKIN_DEPENDS map_processing)

include_directories(include ${catkin_INCLUDE_DIRS} ${ODE_INCLUDE_DIRS})

# The physics world: no ROS.
add_library(${PROJECT_NAME}_core src/world.cpp src/world_params.cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ODE_CFLAGS_OTHER})
target_link_libraries(${PROJECT_NAME}_core ${map_processing_LIBRARIES} ${ODE_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/world_params_test.cpp test/world_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE ODE_SIMULATOR_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps")
endif()

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
