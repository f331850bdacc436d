cmake_minimum_required(VERSION 3.10)
project(landing_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs xmlrpcpp)
# The ROS-free camera model, found apart from the catkin components: the core gets its
# include path without catkin's.
find_package(landing_geometry REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES landing_common landing_common_ros
  CATKIN_DEPENDS landing_geometry roscpp sensor_msgs xmlrpcpp)

# ROS-free: no catkin include path.
add_library(landing_common src/core/stamp_guard.cpp)
target_include_directories(landing_common PUBLIC include)

# The ROS layer's helpers (parameter reading, camera_info <-> the camera model).
add_library(landing_common_ros src/ros/param.cpp src/ros/camera_info.cpp)
target_include_directories(landing_common_ros PUBLIC include)
target_include_directories(landing_common_ros PRIVATE ${landing_geometry_INCLUDE_DIRS})
target_include_directories(landing_common_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(landing_common_ros ${landing_geometry_LIBRARIES} yaml-cpp ${catkin_LIBRARIES})
add_dependencies(landing_common_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS landing_common landing_common_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_landing_common_stamp_guard test/test_stamp_guard.cpp)
  target_link_libraries(test_landing_common_stamp_guard landing_common ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_landing_common_camera_info test/test_camera_info.cpp)
  target_link_libraries(test_landing_common_camera_info landing_common_ros ${GTEST_MAIN_LIBRARIES})
  target_include_directories(test_landing_common_camera_info PRIVATE ${landing_geometry_INCLUDE_DIRS})
  target_include_directories(test_landing_common_camera_info SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_landing_common_param test/param.test test/test_param.cpp)
  target_link_libraries(test_landing_common_param landing_common_ros ${catkin_LIBRARIES})
endif()
