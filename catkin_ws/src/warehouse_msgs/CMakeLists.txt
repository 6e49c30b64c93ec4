cmake_minimum_required(VERSION 3.10)
project(warehouse_msgs)

find_package(catkin REQUIRED COMPONENTS actionlib_msgs geometry_msgs message_generation std_msgs)

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
add_action_files(DIRECTORY action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS actionlib_msgs geometry_msgs message_runtime std_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/migration_rules.test)
endif()

catkin_install_python(PROGRAMS test/migration_rules_test.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY migration_rules DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
