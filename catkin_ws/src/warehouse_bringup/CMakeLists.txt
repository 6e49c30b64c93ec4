cmake_minimum_required(VERSION 3.10)
project(warehouse_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# System-level rostests and scenario checks live in the repository's top-level tests/.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  get_filename_component(SYSTEM_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../../tests ABSOLUTE)
  file(GLOB SYSTEM_TESTS ${SYSTEM_TESTS_DIR}/*.test)
  foreach(system_test ${SYSTEM_TESTS})
    add_rostest(${system_test})
  endforeach()
endif()

