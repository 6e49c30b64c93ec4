cmake_minimum_required(VERSION 3.10)
project(warehouse_bringup)

find_package(catkin REQUIRED)
catkin_package()

catkin_install_python(PROGRAMS scripts/vehicle_fleet DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# System-level rostests and scenario checks live in the repository's top-level tests/, linked
# here as tests/. Registered by their path inside the package, so every one has its own result
# file whatever the checkout's path (rostest names results up to the path's first dot).
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB SYSTEM_TESTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.test)
  foreach(system_test ${SYSTEM_TESTS})
    add_rostest(${system_test})
  endforeach()
endif()

