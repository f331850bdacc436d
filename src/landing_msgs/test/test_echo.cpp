// A UwbRangeArray sent to the echo node comes back on its output topic, inside
// the launch file's namespace, with every range shifted by exactly 1 m.
#include <gtest/gtest.h>
#include <landing_msgs/UwbRangeArray.h>
#include <ros/ros.h>

TEST(Echo, RangesComeBackShifted) {
  ros::NodeHandle nh;
  landing_msgs::UwbRangeArray::ConstPtr received;
  ros::Subscriber sub = nh.subscribe<landing_msgs::UwbRangeArray>(
      "ranges_out", 1, [&](const landing_msgs::UwbRangeArray::ConstPtr& m) { received = m; });
  ros::Publisher pub = nh.advertise<landing_msgs::UwbRangeArray>("ranges_in", 1);

  landing_msgs::UwbRangeArray msg;
  msg.header.stamp = ros::Time(100, 0);
  landing_msgs::UwbRange r;
  r.anchor_id = "A0";
  r.range = 4.25;
  msg.ranges.push_back(r);

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!received && ros::WallTime::now() < deadline) {
    pub.publish(msg);
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(received) << "no message on " << sub.getTopic();
  EXPECT_EQ(sub.getTopic(), "/vehicle/ranges_out");
  ASSERT_EQ(received->ranges.size(), 1u);
  EXPECT_EQ(received->ranges[0].anchor_id, "A0");
  EXPECT_DOUBLE_EQ(received->ranges[0].range, 5.25);
  EXPECT_EQ(received->header.stamp, ros::Time(100, 0));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_landing_msgs_echo");
  return RUN_ALL_TESTS();
}
