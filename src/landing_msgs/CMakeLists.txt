cmake_minimum_required(VERSION 3.10)
project(landing_msgs)
# The only executable is a rostest helper, which is never installed.
#catkin_lint: ignore uninstalled_target

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(
  FILES
  BoardVisibility.msg
  EstimatorInnovation.msg
  LandingResult.msg
  LandingStatus.msg
  LandingTarget.msg
  PadMeasurement.msg
  TagDetection.msg
  TagDetectionArray.msg
  UwbRange.msg
  UwbRangeArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roscpp REQUIRED)
  find_package(mavros_msgs REQUIRED)
  include_directories(${catkin_INCLUDE_DIRS} ${roscpp_INCLUDE_DIRS} ${mavros_msgs_INCLUDE_DIRS})
  set(test_libraries ${catkin_LIBRARIES} ${roscpp_LIBRARIES})

  catkin_add_gtest(test_landing_msgs_serialization test/test_serialization.cpp)
  target_link_libraries(test_landing_msgs_serialization ${test_libraries} gtest_main)
  add_dependencies(test_landing_msgs_serialization ${PROJECT_NAME}_generate_messages_cpp)

  catkin_add_gtest(test_mavros_msgs_md5 test/test_mavros_msgs_md5.cpp)
  target_link_libraries(test_mavros_msgs_md5 ${test_libraries} gtest_main)
  add_dependencies(test_mavros_msgs_md5 mavros_msgs_generate_messages_cpp)

  add_executable(landing_msgs_echo_node test/echo_node.cpp)
  target_link_libraries(landing_msgs_echo_node ${test_libraries})
  add_dependencies(landing_msgs_echo_node ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest_gtest(test_landing_msgs_echo test/echo.test test/test_echo.cpp)
  target_link_libraries(test_landing_msgs_echo ${test_libraries})
  add_dependencies(test_landing_msgs_echo landing_msgs_echo_node)
endif()
