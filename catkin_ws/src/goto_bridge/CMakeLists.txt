cmake_minimum_required(VERSION 3.10)
project(goto_bridge)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES ${PROJECT_NAME}_core)

include_directories(include)

add_library(${PROJECT_NAME}_core src/bridge_params.cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/bridge_params_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core GTest::gtest_main)
endif()

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
