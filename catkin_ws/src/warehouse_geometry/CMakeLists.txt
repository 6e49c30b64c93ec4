cmake_minimum_required(VERSION 3.10)
project(warehouse_geometry)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

# Header-only: the plane's types for every package, the on-vehicle controller included (no library to link).
find_package(catkin REQUIRED)

catkin_package(INCLUDE_DIRS include)

include_directories(include)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/planar_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test GTest::gtest_main)
endif()

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
