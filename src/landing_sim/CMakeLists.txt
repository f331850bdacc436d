cmake_minimum_required(VERSION 3.10)
project(landing_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# roscpp & co. are for landing_sim_node only; both libraries are ROS-free.
find_package(catkin REQUIRED COMPONENTS
  roscpp rosgraph_msgs std_msgs geometry_msgs sensor_msgs visualization_msgs
  image_transport tf2_eigen tf2_ros diagnostic_updater landing_common landing_msgs mavros_msgs std_srvs)
# The ROS-free board model, found apart from the catkin components: the core libraries get
# its include path without catkin's.
find_package(landing_geometry REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(VISP REQUIRED COMPONENTS visp_core visp_robot visp_detection)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED apriltag)
# image_u8_destroy() lives in libapriltag's companion utility library.
find_library(APRILTAG_UTILS_LIBRARY apriltag-utils REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES landing_sim_render landing_sim_core
  CATKIN_DEPENDS roscpp rosgraph_msgs std_msgs geometry_msgs sensor_msgs visualization_msgs
    landing_geometry landing_msgs mavros_msgs std_srvs
  DEPENDS VISP)

# The ROS-free libraries get no catkin include path: only the ROS layer's targets do.
include_directories(include ${landing_geometry_INCLUDE_DIRS})
include_directories(SYSTEM ${VISP_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The simulated camera: pad/tag renderer, intrinsics, noise, mount transforms.
# ROS-free; tag_servo's tests link it too. libapriltag (tag textures) stays private.
add_library(landing_sim_render src/core/pad_renderer.cpp src/core/camera_model.cpp
  src/core/lens_warp.cpp)
target_include_directories(landing_sim_render PRIVATE ${APRILTAG_INCLUDE_DIRS})
target_link_libraries(landing_sim_render PUBLIC ${landing_geometry_LIBRARIES} ${VISP_LIBRARIES}
  PRIVATE ${APRILTAG_LIBRARIES} ${APRILTAG_UTILS_LIBRARY})

# Render cost per frame beside vpImageSimulator's on the same texture (make bench).
add_executable(landing_sim_render_bench bench/render_bench.cpp)
target_link_libraries(landing_sim_render_bench landing_sim_render)
# Writes one rendered frame to an image file, to look at what the camera sees.
add_executable(landing_sim_render_demo src/tools/render_demo.cpp)
target_link_libraries(landing_sim_render_demo landing_sim_render)

install(TARGETS landing_sim_render landing_sim_render_bench landing_sim_render_demo
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The simulated world: scenario parsing, vehicle and autopilot emulation, UWB,
# rangefinder, faults, landing judge, and the camera sensor built on the renderer.
add_library(landing_sim_core
  src/core/scenario.cpp src/core/wind_model.cpp src/core/vehicle.cpp src/core/platform_motion.cpp
  src/core/uwb_model.cpp src/core/fault_schedule.cpp src/core/autopilot.cpp
  src/core/local_position_estimator.cpp src/core/world_surface.cpp src/core/rangefinder.cpp
  src/core/landing_judge.cpp src/core/simulation.cpp src/core/camera_sensor.cpp src/core/stack_params.cpp)
target_link_libraries(landing_sim_core PUBLIC landing_sim_render PRIVATE yaml-cpp)
# The stack's parameters from a scenario, through parseScenario (sitl.launch, playback.launch).
add_executable(scenario_params src/tools/scenario_params.cpp)
target_link_libraries(scenario_params landing_sim_core)

# Simulated seconds per wall second with rendering (make bench).
add_executable(landing_sim_bench bench/landing_sim_bench.cpp)
target_link_libraries(landing_sim_bench landing_sim_core)
# The scenario files are the simulator's own (launch/config/scenarios links to them).
set(landing_sim_scenario_dir ${PROJECT_SOURCE_DIR}/config/scenarios)
target_compile_definitions(landing_sim_bench PRIVATE
  LANDING_SIM_PAPER_SCENARIO="${landing_sim_scenario_dir}/paper.yaml")

# The ROS layer: /clock, mavros interface, camera, UWB, tf, markers, result.
add_library(landing_sim_ros src/ros/sim_node.cpp src/ros/sim_node_params.cpp)
add_dependencies(landing_sim_ros ${catkin_EXPORTED_TARGETS})
target_include_directories(landing_sim_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(landing_sim_ros landing_sim_core ${catkin_LIBRARIES})
add_executable(landing_sim_node src/nodes/landing_sim_node.cpp)
target_include_directories(landing_sim_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(landing_sim_node landing_sim_ros landing_sim_core ${catkin_LIBRARIES})
add_dependencies(landing_sim_node ${catkin_EXPORTED_TARGETS})

install(TARGETS landing_sim_core landing_sim_ros landing_sim_bench landing_sim_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS scenario_params RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_landing_sim_pad_renderer test/test_pad_renderer.cpp)
  target_link_libraries(test_landing_sim_pad_renderer landing_sim_render ${VISP_LIBRARIES})

  catkin_add_gtest(test_landing_sim_camera_model test/test_camera_model.cpp)
  target_link_libraries(test_landing_sim_camera_model landing_sim_render ${VISP_LIBRARIES})
endif()

if(CATKIN_ENABLE_TESTING)
  # Tests of landing_sim_core.
  foreach(what dynamics scenario uwb_model autopilot landing_judge simulation camera_sensor
      stack_params)
    catkin_add_gtest(test_landing_sim_${what} test/test_${what}.cpp)
    target_link_libraries(test_landing_sim_${what} landing_sim_core ${GTEST_MAIN_LIBRARIES})
  endforeach()
  target_compile_definitions(test_landing_sim_scenario PRIVATE
    LANDING_SIM_SCENARIO_DIR="${landing_sim_scenario_dir}")

  # The node driven through mavros' interface by a scripted pilot.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_landing_sim_scripted_landing test/scripted_landing.test
    test/test_scripted_landing.cpp)
  target_link_libraries(test_landing_sim_scripted_landing ${catkin_LIBRARIES})
  target_include_directories(test_landing_sim_scripted_landing SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_landing_sim_scripted_landing landing_sim_node ${catkin_EXPORTED_TARGETS})
  # Every shipped parameter set validates, broken ones are refused naming the key.
  add_rostest_gtest(test_landing_sim_params test/params_check.test test/test_params.cpp)
  target_link_libraries(test_landing_sim_params landing_sim_ros ${catkin_LIBRARIES})
  target_include_directories(test_landing_sim_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_landing_sim_params PRIVATE
    LANDING_SIM_SCENARIO_DIR="${landing_sim_scenario_dir}"
    LANDING_SIM_CONFIG_YAML="${PROJECT_SOURCE_DIR}/config/landing_sim.yaml")
endif()
