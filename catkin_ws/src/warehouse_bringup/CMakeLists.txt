cmake_minimum_required(VERSION 3.10)
project(warehouse_bringup)

find_package(catkin REQUIRED)
catkin_package()

catkin_install_python(PROGRAMS scripts/vehicle_fleet DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# System-level rostests and scenario checks live in the repository's top-level tests/, linked
# here as tests/. Registered by their path inside the package, so every one has its own result
# file whatever the checkout's path (rostest names results up to the path's first dot).
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB SYSTEM_TESTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.test)
  foreach(system_test ${SYSTEM_TESTS})
    add_rostest(${system_test})
  endforeach()
  # S1 across hosts made of network namespaces (tests/netns_s1.py, root only, else skipped): not a
  # rostest, as it starts the master itself, on a host of its own. run_tests_warehouse_bringup_netns_s1.
  set(NETNS_RESULT ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/netns-s1.xml)
  # One string: run_tests.py hands each command to the shell.
  catkin_run_tests_target(netns s1 netns-s1.xml
    COMMAND "${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/netns_s1.py --xunit ${NETNS_RESULT}")
endif()

