cmake_minimum_required(VERSION 3.10)
project(goto_protocol)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

# ROS-free: the scheduler (task_scheduler, warehousim's batch run) and the vehicles (goto_bridge,
# warehousim's fleet) link this library and nothing of each other.
find_package(catkin REQUIRED)
find_package(Boost REQUIRED COMPONENTS system)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  DEPENDS Boost OPENSSL)

include_directories(include ${Boost_INCLUDE_DIRS})

# The GoTo protocol (README.md): codec, sessions, Boost.Asio server and client, and the vehicles'
# authentication (HMAC-SHA256 and a CSPRNG from OpenSSL's libcrypto).
add_library(${PROJECT_NAME}
  src/auth.cpp
  src/client.cpp
  src/message.cpp
  src/server.cpp
  src/session.cpp)
target_link_libraries(${PROJECT_NAME} ${Boost_LIBRARIES} OpenSSL::Crypto Threads::Threads)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/auth_test.cpp
    test/message_test.cpp
    test/server_test.cpp
    test/session_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} GTest::gtest_main)
endif()

catkin_install_python(PROGRAMS scripts/goto_key DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
