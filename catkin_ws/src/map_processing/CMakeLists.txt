cmake_minimum_required(VERSION 3.10)
project(map_processing)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS geometry_msgs nav_msgs roscpp visualization_msgs warehouse_geometry warehouse_msgs warehouse_params)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED cairo)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS geometry_msgs nav_msgs roscpp visualization_msgs warehouse_geometry warehouse_msgs warehouse_params)

include_directories(include ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS} ${CAIRO_INCLUDE_DIRS})

# ROS-free core: reader, floorplan, lane generation, graph queries, export and drawing.
add_library(${PROJECT_NAME}_core
  src/clearance_grid.cpp
  src/explicit_lanes.cpp
  src/floorplan_reader.cpp
  src/geometry.cpp
  src/graph_export.cpp
  src/graph_params.cpp
  src/lane_builder.cpp
  src/lane_extraction.cpp
  src/lane_graph.cpp
  src/lane_network.cpp
  src/map_render.cpp
  src/mid_reader.cpp
  src/mif_lexer.cpp
  src/mif_reader.cpp
  src/movingai.cpp
  src/network_cleanup.cpp
  src/open_area_roadmap.cpp
  src/path_cache.cpp
  src/polyline_simplify.cpp
  src/rectangle.cpp
  src/skeleton.cpp
  src/spur.cpp
  src/station_attachment.cpp
  src/two_lane_aisles.cpp
  src/well_formed.cpp)
target_link_libraries(${PROJECT_NAME}_core ${CAIRO_LIBRARIES} yaml-cpp)

# Message conversions and the node wrapper; other packages link the conversions.
add_library(${PROJECT_NAME}_ros src/graph_conversion.cpp src/map_processing_ros.cpp)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_executable(${PROJECT_NAME}_node src/map_processing_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros)

add_executable(map_tool src/map_tool.cpp)
target_link_libraries(map_tool ${PROJECT_NAME}_core ${Boost_LIBRARIES})

# Benchmarks: built by `make bench` (target benchmarks), never by the default build.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
foreach(bench graph_query_bench lane_builder_bench)
  add_executable(${bench} EXCLUDE_FROM_ALL bench/${bench}.cpp)
  target_link_libraries(${bench} ${PROJECT_NAME}_core)
  target_compile_definitions(${bench} PRIVATE MAP_PROCESSING_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps")
  add_dependencies(benchmarks ${bench})
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/clearance_grid_test.cpp
    test/floorplan_reader_test.cpp
    test/geometry_test.cpp
    test/graph_conversion_test.cpp
    test/lane_builder_test.cpp
    test/lane_graph_test.cpp
    test/load_footprint_test.cpp
    test/map_test.cpp
    test/mif_reader_test.cpp
    test/movingai_test.cpp
    test/node_params_test.cpp
    test/open_area_roadmap_test.cpp
    test/two_lane_aisles_test.cpp
    test/random_floorplan_test.cpp
    test/rectangle_test.cpp
    test/well_formed_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_ros ${warehouse_params_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    MAP_PROCESSING_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml"
    MAP_PROCESSING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    MAP_PROCESSING_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../../../maps")
  add_rostest(test/node.test)
endif()

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node map_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS graph_query_bench lane_builder_bench OPTIONAL RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
