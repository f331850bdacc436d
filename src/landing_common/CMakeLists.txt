cmake_minimum_required(VERSION 3.10)
project(landing_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES landing_common)

# ROS-free: no catkin include path.
add_library(landing_common src/stamp_guard.cpp)
target_include_directories(landing_common PUBLIC include)

install(TARGETS landing_common
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_landing_common_stamp_guard test/test_stamp_guard.cpp)
  target_link_libraries(test_landing_common_stamp_guard landing_common ${GTEST_MAIN_LIBRARIES})
endif()
