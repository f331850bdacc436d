// The mavros_msgs types this stack speaks must be wire-identical to mavros 1.21.0:
// a real mavros rejects a connection whose md5sum differs. The expected sums are
// what genmsg computes for mavros 1.21.0's own definitions (constants included).
#include <gtest/gtest.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/CommandTOL.h>
#include <mavros_msgs/ExtendedState.h>
#include <mavros_msgs/PositionTarget.h>
#include <mavros_msgs/SetMode.h>
#include <mavros_msgs/State.h>
#include <ros/message_traits.h>
#include <ros/service_traits.h>

#include <string>

TEST(MavrosCompat, MessageMd5sumsMatchMavros1210) {
  EXPECT_EQ(std::string(ros::message_traits::md5sum<mavros_msgs::State>()),
            "65cd0a9fff993b062b91e354554ec7e9");
  EXPECT_EQ(std::string(ros::message_traits::md5sum<mavros_msgs::ExtendedState>()),
            "ae780b1800fe17b917369d21b90058bd");
  EXPECT_EQ(std::string(ros::message_traits::md5sum<mavros_msgs::PositionTarget>()),
            "dedb0081aaf8cb20209737746bb49117");
}

TEST(MavrosCompat, ServiceMd5sumsMatchMavros1210) {
  EXPECT_EQ(std::string(ros::service_traits::md5sum<mavros_msgs::CommandBool>()),
            "e09abbb4e5bae6b558e5010966eb6e9e");
  EXPECT_EQ(std::string(ros::service_traits::md5sum<mavros_msgs::SetMode>()),
            "e4f18fa93379f9ff1780d270ce110203");
  EXPECT_EQ(std::string(ros::service_traits::md5sum<mavros_msgs::CommandTOL>()),
            "93ff4eaa9907f58c0e7a909cddce23e2");
}

TEST(MavrosCompat, DataTypeNamesMatch) {
  EXPECT_EQ(std::string(ros::message_traits::datatype<mavros_msgs::State>()), "mavros_msgs/State");
  EXPECT_EQ(std::string(ros::service_traits::datatype<mavros_msgs::SetMode>()),
            "mavros_msgs/SetMode");
  EXPECT_EQ(mavros_msgs::State::MODE_PX4_OFFBOARD, "OFFBOARD");
}
