cmake_minimum_required(VERSION 3.10)
project(landing_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED)
find_package(VISP REQUIRED COMPONENTS visp_core visp_robot visp_detection)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED apriltag)
# image_u8_destroy() lives in libapriltag's companion utility library.
find_library(APRILTAG_UTILS_LIBRARY apriltag-utils REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES landing_sim_render
  DEPENDS VISP)

include_directories(include ${VISP_INCLUDE_DIRS})

# The simulated camera: pad/tag renderer, intrinsics, noise, mount transforms.
# ROS-free; tag_servo's tests link it too. libapriltag (tag textures) stays private.
add_library(landing_sim_render src/pad_renderer.cpp src/camera_model.cpp)
target_include_directories(landing_sim_render PRIVATE ${APRILTAG_INCLUDE_DIRS})
target_link_libraries(landing_sim_render PUBLIC ${VISP_LIBRARIES} PRIVATE ${APRILTAG_LIBRARIES} ${APRILTAG_UTILS_LIBRARY})

install(TARGETS landing_sim_render
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_landing_sim_pad_renderer test/test_pad_renderer.cpp)
  target_link_libraries(test_landing_sim_pad_renderer landing_sim_render ${VISP_LIBRARIES})

  catkin_add_gtest(test_landing_sim_camera_model test/test_camera_model.cpp)
  target_link_libraries(test_landing_sim_camera_model landing_sim_render ${VISP_LIBRARIES})
endif()
