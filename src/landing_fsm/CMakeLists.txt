cmake_minimum_required(VERSION 3.10)
project(landing_fsm)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib landing_msgs mavros_msgs geometry_msgs sensor_msgs std_srvs
  diagnostic_updater dynamic_reconfigure landing_common)
# The ROS-free frame conventions (the heading of an attitude), found apart from the catkin
# components.
find_package(landing_geometry REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(VISP REQUIRED COMPONENTS visp_core visp_vs visp_visual_features)

generate_dynamic_reconfigure_options(cfg/LandingFsm.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  CATKIN_DEPENDS roscpp nodelet pluginlib landing_msgs mavros_msgs geometry_msgs sensor_msgs std_srvs
                 diagnostic_updater dynamic_reconfigure landing_geometry
  DEPENDS EIGEN3 VISP)

# The ROS-free core gets no catkin include path: only the ROS layer's targets do (the
# generated LandingFsmConfig.h is in the devel space's include/, which catkin adds).
include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})

# ROS-free core: state machine, PID, ViSP servo law, command limits.
add_library(${PROJECT_NAME}_core
  src/core/command_limiter.cpp
  src/core/detection_rhythm.cpp
  src/core/log_limiter.cpp
  src/core/params.cpp
  src/core/pid.cpp
  src/core/pid_law.cpp
  src/core/guidance_law.cpp
  src/core/state_machine.cpp
  src/core/servo_law.cpp
  src/core/visp_pbvs_law.cpp
  src/core/velocity_disturbance.cpp
  src/core/velocity_response.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${VISP_LIBRARIES})

# Thin ROS layer.
add_library(${PROJECT_NAME}_nodelet
  src/ros/instance_slot.cpp
  src/ros/landing_fsm_nodelet.cpp
  src/ros/ros_params.cpp
  src/ros/service_worker.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_core ${landing_geometry_LIBRARIES}
  ${catkin_LIBRARIES})
target_include_directories(${PROJECT_NAME}_nodelet PRIVATE ${landing_geometry_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME}_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_executable(${PROJECT_NAME}_node src/nodes/landing_fsm_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${catkin_LIBRARIES})
target_include_directories(${PROJECT_NAME}_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

add_executable(${PROJECT_NAME}_bench bench/landing_fsm_bench.cpp)
target_link_libraries(${PROJECT_NAME}_bench ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_include_directories(${PROJECT_NAME}_bench SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(${PROJECT_NAME}_bench ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node ${PROJECT_NAME}_bench
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  catkin_add_gtest(test_landing_fsm_pid test/test_pid.cpp)
  target_link_libraries(test_landing_fsm_pid ${PROJECT_NAME}_core)

  catkin_add_gtest(test_landing_fsm_laws test/test_laws.cpp)
  target_link_libraries(test_landing_fsm_laws ${PROJECT_NAME}_core)

  catkin_add_gtest(test_landing_fsm_state_machine test/test_state_machine.cpp)
  target_link_libraries(test_landing_fsm_state_machine ${PROJECT_NAME}_core)

  catkin_add_gtest(test_landing_fsm_velocity_response test/test_velocity_response.cpp)
  target_link_libraries(test_landing_fsm_velocity_response ${PROJECT_NAME}_core)

  catkin_add_gtest(test_landing_fsm_detection_rhythm test/test_detection_rhythm.cpp)
  target_link_libraries(test_landing_fsm_detection_rhythm ${PROJECT_NAME}_core)

  catkin_add_gtest(test_landing_fsm_velocity_disturbance test/test_velocity_disturbance.cpp)
  target_link_libraries(test_landing_fsm_velocity_disturbance ${PROJECT_NAME}_core)

  catkin_add_gtest(test_landing_fsm_log_limiter test/test_log_limiter.cpp)
  target_link_libraries(test_landing_fsm_log_limiter ${PROJECT_NAME}_core)

  # One live instance per nodelet name (a restart waits for the previous instance).
  catkin_add_gtest(test_landing_fsm_instance_slot test/test_instance_slot.cpp)
  target_link_libraries(test_landing_fsm_instance_slot ${PROJECT_NAME}_nodelet)
  target_include_directories(test_landing_fsm_instance_slot SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

  # Ranges vs the cfg (generated header, no master) and config/landing_fsm.yaml.
  catkin_add_gtest(test_landing_fsm_params test/test_params.cpp)
  target_link_libraries(test_landing_fsm_params ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})
  target_include_directories(test_landing_fsm_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_landing_fsm_params PRIVATE
    LANDING_FSM_CONFIG_YAML="${PROJECT_SOURCE_DIR}/config/landing_fsm.yaml")
  add_dependencies(test_landing_fsm_params ${PROJECT_NAME}_gencfg)

  # Every shipped parameter file (package, tests, launch/config/*) through loadParams.
  add_rostest_gtest(test_landing_fsm_ros_params test/params_check.test test/test_ros_params.cpp)
  target_link_libraries(test_landing_fsm_ros_params ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})
  target_include_directories(test_landing_fsm_ros_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_landing_fsm_ros_params PRIVATE
    LANDING_FSM_CONFIG_YAML="${PROJECT_SOURCE_DIR}/config/landing_fsm.yaml")
  add_dependencies(test_landing_fsm_ros_params ${PROJECT_NAME}_gencfg)

  # One fake-autopilot test executable in simulated time (it publishes /clock), one
  # launch file per scenario: the landing and its failsafes, and the safety cases
  # (out-of-range and in-flight reconfigure, start after DONE, a service-call flood).
  add_rostest_gtest(test_landing_fsm_nodelet test/nominal.test test/test_nodelet.cpp)
  target_link_libraries(test_landing_fsm_nodelet ${catkin_LIBRARIES})
  target_include_directories(test_landing_fsm_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_landing_fsm_nodelet ${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})
  foreach(scenario camera_cut uwb_cut offboard_lost reconfigure_range reconfigure_lock
          service_flood)
    add_rostest(test/${scenario}.test DEPENDENCIES test_landing_fsm_nodelet)
  endforeach()
endif()
