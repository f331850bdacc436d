cmake_minimum_required(VERSION 3.10)
project(landing_bringup)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The gtest node of test/nodelet_unload.test (below) is the only C++ here.
set(test_components "")
if(CATKIN_ENABLE_TESTING)
  set(test_components roscpp nodelet rosgraph_msgs geometry_msgs sensor_msgs std_srvs tf2_ros
    landing_msgs mavros_msgs landing_sim)
endif()
find_package(catkin REQUIRED COMPONENTS ${test_components})
catkin_package()

catkin_install_python(PROGRAMS scripts/bag_align_clock scripts/check_eval scripts/check_faults scripts/check_landing scripts/check_playback scripts/check_random
                      scripts/check_two_vehicles scripts/tf_relay_filter
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/sitl_paper_landing.test)
  add_rostest(test/sitl_static_landing.test)
  add_rostest(test/playback.test)
  add_rostest(test/eval.test)
  add_rostest(test/faults.test)
  add_rostest(test/random_scenarios.test)
  add_rostest(test/two_vehicles.test)
  add_rostest(test/two_sitl_vehicles.test)

  # vehicle.launch's nodelet manager with tag_servo and landing_fsm, unloaded and
  # reloaded while a rendered camera stream (landing_sim's renderer) runs: a gtest node.
  include_directories(SYSTEM ${catkin_INCLUDE_DIRS})
  add_rostest_gtest(test_nodelet_unload test/nodelet_unload.test test/test_nodelet_unload.cpp)
  target_link_libraries(test_nodelet_unload ${catkin_LIBRARIES})
  add_dependencies(test_nodelet_unload ${catkin_EXPORTED_TARGETS})
endif()
