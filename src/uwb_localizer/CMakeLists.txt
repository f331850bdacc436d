cmake_minimum_required(VERSION 3.10)
project(uwb_localizer)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib landing_common landing_msgs geometry_msgs sensor_msgs visualization_msgs
  diagnostic_updater tf2_eigen)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS nodelet
  DEPENDS EIGEN3)

include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: no ros headers, Eigen only.
add_library(${PROJECT_NAME}_core
  src/core/anchor_geometry.cpp
  src/core/constant_velocity_smoother.cpp
  src/core/dilution_of_precision.cpp
  src/core/fix_pipeline.cpp
  src/core/linear_multilateration.cpp
  src/core/localizer.cpp
  src/core/ml_refinement.cpp
  src/core/node_parameters.cpp
  src/core/range_bias_estimator.cpp
  src/core/range_check.cpp)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)

# Thin ROS layer (a library so that its parameter checks are tested) and the node.
add_library(${PROJECT_NAME}_ros
  src/ros/uwb_localizer_ros.cpp
  src/ros/xmlrpc_param_value.cpp)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
add_executable(${PROJECT_NAME}_node src/nodes/uwb_localizer_node.cpp)
target_include_directories(${PROJECT_NAME}_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})
# The same as a nodelet, for a stack in one manager (launch/stack.launch).
add_library(${PROJECT_NAME}_nodelet src/ros/uwb_localizer_nodelet.cpp)
target_include_directories(${PROJECT_NAME}_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

add_executable(${PROJECT_NAME}_bench bench/uwb_localizer_bench.cpp)
target_link_libraries(${PROJECT_NAME}_bench ${PROJECT_NAME}_core)

# ROS-free tools on the node's code path: replay a range log, calibrate the range biases.
add_library(${PROJECT_NAME}_tools
  src/tools/replay_input.cpp
  src/tools/yaml_param_value.cpp)
target_include_directories(${PROJECT_NAME}_tools PUBLIC src)
target_link_libraries(${PROJECT_NAME}_tools ${PROJECT_NAME}_core yaml-cpp)
add_executable(${PROJECT_NAME}_replay src/tools/uwb_localizer_replay.cpp)
target_link_libraries(${PROJECT_NAME}_replay ${PROJECT_NAME}_tools)
add_executable(${PROJECT_NAME}_calibrate src/tools/uwb_localizer_calibrate.cpp)
target_link_libraries(${PROJECT_NAME}_calibrate ${PROJECT_NAME}_tools)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_tools
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node ${PROJECT_NAME}_bench ${PROJECT_NAME}_replay
  ${PROJECT_NAME}_calibrate
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  catkin_add_gtest(test_uwb_localizer_solver test/test_solver.cpp)
  target_link_libraries(test_uwb_localizer_solver ${PROJECT_NAME}_core)

  catkin_add_gtest(test_uwb_localizer_geometry test/test_geometry.cpp)
  target_link_libraries(test_uwb_localizer_geometry ${PROJECT_NAME}_core)

  catkin_add_gtest(test_uwb_localizer_fuzz test/test_fuzz.cpp)
  target_link_libraries(test_uwb_localizer_fuzz ${PROJECT_NAME}_core)

  catkin_add_gtest(test_uwb_localizer_pipeline test/test_pipeline.cpp)
  target_link_libraries(test_uwb_localizer_pipeline ${PROJECT_NAME}_core)

  catkin_add_gtest(test_uwb_localizer_smoother test/test_smoother.cpp)
  target_link_libraries(test_uwb_localizer_smoother ${PROJECT_NAME}_core)


  add_rostest_gtest(test_uwb_localizer_node test/uwb_localizer_node.test test/test_node.cpp)
  target_include_directories(test_uwb_localizer_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_uwb_localizer_node ${catkin_LIBRARIES})
  add_dependencies(test_uwb_localizer_node ${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})
  # The same tests against the nodelet in a manager.
  add_rostest(test/uwb_localizer_nodelet.test DEPENDENCIES test_uwb_localizer_node
    ${PROJECT_NAME}_nodelet)
  add_rostest(test/bad_anchors.test DEPENDENCIES test_uwb_localizer_node)
  add_rostest(test/sim_clock.test DEPENDENCIES test_uwb_localizer_node)
  # Real ranges (the planar trolley dataset in ../shared) through the replay tool.
  add_rostest(test/trolley_replay.test
    DEPENDENCIES ${PROJECT_NAME}_replay ${PROJECT_NAME}_calibrate)
  # Every shipped parameter set validates, broken ones are refused naming the key.
  add_rostest_gtest(test_uwb_localizer_params test/params_check.test test/test_params.cpp)
  target_include_directories(test_uwb_localizer_params PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_uwb_localizer_params ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
endif()
