cmake_minimum_required(VERSION 3.0.2)
project(tag_servo)
# tag_servo_bench (with tag_servo_scene, the rendered scenes of the tests) is linked against
# the simulator: a flight package does not install it.
#catkin_lint: ignore uninstalled_target

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  cv_bridge
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  image_transport
  landing_common
  landing_msgs
  nodelet
  pluginlib
  roscpp
  sensor_msgs
  tf2
  tf2_eigen
  tf2_ros
)
# The ROS-free board model, found apart from the catkin components: the core gets its
# include path without catkin's.
find_package(landing_geometry REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(VISP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED apriltag)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tag_servo_core
  CATKIN_DEPENDS cv_bridge diagnostic_msgs diagnostic_updater geometry_msgs image_transport
    landing_geometry landing_msgs nodelet pluginlib roscpp sensor_msgs tf2 tf2_ros
  DEPENDS EIGEN3 OpenCV VISP
)

# The ROS-free core gets no catkin include path: only the ROS layer's targets do.
include_directories(include ${landing_geometry_INCLUDE_DIRS})
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})

# ROS-free core: detection, pose, frames.
add_library(tag_servo_core
  src/core/attitude_history.cpp
  src/core/frames.cpp
  src/core/level_measurement.cpp
  src/core/image_convert.cpp
  src/core/json_output.cpp
  src/core/pad_board.cpp
  src/core/board_visibility.cpp
  src/core/pad_pose.cpp
  src/core/missing_tags.cpp
  src/core/pad_detector.cpp
  src/core/roi_predictor.cpp
  src/core/tag_detector.cpp
)
target_link_libraries(tag_servo_core ${landing_geometry_LIBRARIES} ${VISP_LIBRARIES}
  ${OpenCV_LIBRARIES})

add_executable(tag_servo_detect src/tools/tag_servo_detect.cpp)
target_link_libraries(tag_servo_detect tag_servo_core)

# Thin ROS layer: the nodelet and a node that loads it.
add_library(tag_servo_nodelet src/ros/tag_servo_nodelet.cpp src/ros/tag_servo_params.cpp)
target_link_libraries(tag_servo_nodelet tag_servo_core ${catkin_LIBRARIES})
target_include_directories(tag_servo_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(tag_servo_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(tag_servo_node src/nodes/tag_servo_node.cpp)
target_link_libraries(tag_servo_node ${catkin_LIBRARIES})
target_include_directories(tag_servo_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

install(TARGETS tag_servo_core tag_servo_detect tag_servo_nodelet tag_servo_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_tag_servo_geometry test/test_geometry.cpp)
  target_link_libraries(test_tag_servo_geometry tag_servo_core ${GTEST_MAIN_LIBRARIES})

  # Rendered scenes (landing_sim's renderer, a test_depend) for the image tests and
  # the benchmark (tag_servo_bench, built with the tests; `make bench` runs it).
  find_package(landing_sim REQUIRED)
  include_directories(SYSTEM ${landing_sim_INCLUDE_DIRS} ${APRILTAG_INCLUDE_DIRS})
  add_library(tag_servo_scene src/tools/rendered_scene.cpp)
  target_link_libraries(tag_servo_scene tag_servo_core ${landing_sim_LIBRARIES})
  target_include_directories(tag_servo_scene PUBLIC src/tools)
  # Not installed: a flight package ships nothing linked against the simulator (the
  # benchmark runs from the devel space, `make bench`).
  add_executable(tag_servo_bench bench/tag_servo_bench.cpp)
  target_link_libraries(tag_servo_bench tag_servo_scene ${APRILTAG_LIBRARIES})

  catkin_add_gtest(test_tag_servo_detection test/test_detection.cpp)
  target_link_libraries(test_tag_servo_detection tag_servo_scene ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_tag_servo_cli test/test_cli.cpp)
  target_link_libraries(test_tag_servo_cli tag_servo_scene ${OpenCV_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_tag_servo_cli PRIVATE
    TAG_SERVO_DETECT="$<TARGET_FILE:tag_servo_detect>")
  add_dependencies(test_tag_servo_cli tag_servo_detect)

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_tag_servo_nodelet test/tag_servo_nodelet.test test/test_nodelet.cpp)
  target_link_libraries(test_tag_servo_nodelet tag_servo_scene ${catkin_LIBRARIES})
  target_include_directories(test_tag_servo_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_tag_servo_nodelet tag_servo_node tag_servo_nodelet)
  # The same test binary with the estimator's heading states on.
  add_rostest(test/tag_servo_heading.test DEPENDENCIES test_tag_servo_nodelet)
  add_rostest_gtest(test_tag_servo_params test/params_check.test test/test_params.cpp)
  target_link_libraries(test_tag_servo_params tag_servo_nodelet ${catkin_LIBRARIES})
  target_include_directories(test_tag_servo_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_tag_servo_params PRIVATE
    TAG_SERVO_CONFIG_YAML="${PROJECT_SOURCE_DIR}/config/tag_servo.yaml")
endif()
