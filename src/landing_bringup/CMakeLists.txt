cmake_minimum_required(VERSION 3.10)
project(landing_bringup)

find_package(catkin REQUIRED)
catkin_package()

catkin_install_python(PROGRAMS scripts/bag_align_clock scripts/check_eval scripts/check_faults scripts/check_landing scripts/check_playback
                      scripts/check_two_vehicles scripts/scenario_params scripts/tf_relay_filter
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/sitl_paper_landing.test)
  add_rostest(test/sitl_static_landing.test)
  add_rostest(test/playback.test)
  add_rostest(test/eval.test)
  add_rostest(test/faults.test)
  add_rostest(test/two_vehicles.test)
  add_rostest(test/two_sitl_vehicles.test)
endif()
