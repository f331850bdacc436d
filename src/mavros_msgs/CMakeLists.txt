cmake_minimum_required(VERSION 3.10)
project(mavros_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES ExtendedState.msg PositionTarget.msg State.msg)
add_service_files(FILES CommandBool.srv CommandTOL.srv SetMode.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)
