cmake_minimum_required(VERSION 3.10)
project(landing_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS roscpp xmlrpcpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES landing_common landing_common_ros
  CATKIN_DEPENDS roscpp xmlrpcpp)

# ROS-free: no catkin include path.
add_library(landing_common src/core/stamp_guard.cpp)
target_include_directories(landing_common PUBLIC include)

# The ROS layer's helpers (parameter reading).
add_library(landing_common_ros src/ros/param.cpp)
target_include_directories(landing_common_ros PUBLIC include)
target_include_directories(landing_common_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(landing_common_ros ${catkin_LIBRARIES})

install(TARGETS landing_common landing_common_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_landing_common_stamp_guard test/test_stamp_guard.cpp)
  target_link_libraries(test_landing_common_stamp_guard landing_common ${GTEST_MAIN_LIBRARIES})

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_landing_common_param test/param.test test/test_param.cpp)
  target_link_libraries(test_landing_common_param landing_common_ros ${catkin_LIBRARIES})
endif()
