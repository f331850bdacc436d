cmake_minimum_required(VERSION 3.10)
project(landing_geometry)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES landing_geometry
  DEPENDS EIGEN3)

# ROS-free: no catkin include path.
add_library(landing_geometry src/core/board.cpp src/core/camera.cpp src/core/frames.cpp)
target_include_directories(landing_geometry PUBLIC include)
target_include_directories(landing_geometry SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_link_libraries(landing_geometry yaml-cpp)

install(TARGETS landing_geometry
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_landing_geometry_board test/test_board.cpp)
  target_link_libraries(test_landing_geometry_board landing_geometry ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_landing_geometry_camera test/test_camera.cpp)
  target_link_libraries(test_landing_geometry_camera landing_geometry ${GTEST_MAIN_LIBRARIES})
endif()
