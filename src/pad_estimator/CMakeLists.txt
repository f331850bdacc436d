cmake_minimum_required(VERSION 3.0.2)
project(pad_estimator)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  landing_common
  landing_msgs
  nodelet
  pluginlib
  roscpp
  tf2_eigen
)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pad_estimator_core
  CATKIN_DEPENDS diagnostic_msgs diagnostic_updater geometry_msgs landing_msgs nodelet pluginlib
    roscpp
  DEPENDS EIGEN3
)

# The ROS-free core gets no catkin include path: only the ROS layer's targets do.
include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR})

# ROS-free core: the filter and the ordering of its inputs.
add_library(pad_estimator_core
  src/core/pad_estimator.cpp
  src/core/target_filter.cpp
)

# Thin ROS layer: the nodelet and a node that loads it.
add_library(pad_estimator_nodelet src/ros/pad_estimator_nodelet.cpp src/ros/pad_estimator_params.cpp)
target_link_libraries(pad_estimator_nodelet pad_estimator_core ${catkin_LIBRARIES})
target_include_directories(pad_estimator_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(pad_estimator_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(pad_estimator_node src/nodes/pad_estimator_node.cpp)
target_link_libraries(pad_estimator_node ${catkin_LIBRARIES})
target_include_directories(pad_estimator_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

install(TARGETS pad_estimator_core pad_estimator_nodelet pad_estimator_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_pad_estimator_filter test/test_target_filter.cpp
    test/test_target_filter_imm.cpp test/test_pad_estimator.cpp)
  target_link_libraries(test_pad_estimator_filter pad_estimator_core ${GTEST_MAIN_LIBRARIES})

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_pad_estimator_nodelet test/pad_estimator_nodelet.test test/test_nodelet.cpp)
  target_link_libraries(test_pad_estimator_nodelet ${catkin_LIBRARIES})
  target_include_directories(test_pad_estimator_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_pad_estimator_nodelet pad_estimator_node pad_estimator_nodelet)
  add_rostest_gtest(test_pad_estimator_params test/params_check.test test/test_params.cpp)
  target_link_libraries(test_pad_estimator_params pad_estimator_nodelet ${catkin_LIBRARIES})
  target_include_directories(test_pad_estimator_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_pad_estimator_params PRIVATE
    PAD_ESTIMATOR_CONFIG_YAML="${PROJECT_SOURCE_DIR}/config/pad_estimator.yaml")

  # The benchmark (built with the tests; `make bench` runs it): the filter on the detection
  # streams tag_servo_bench rendered (test/data/streams).
  add_executable(pad_estimator_bench bench/pad_estimator_bench.cpp)
  target_link_libraries(pad_estimator_bench pad_estimator_core)
  target_compile_definitions(pad_estimator_bench PRIVATE
    PAD_ESTIMATOR_STREAMS_DIR="${PROJECT_SOURCE_DIR}/test/data/streams")
  install(TARGETS pad_estimator_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
