// Test helper: republishes every landing_msgs/UwbRangeArray it receives on
// `ranges_in` as `ranges_out`, adding 1 m to each range, so the rostest proves
// that generated types cross a real roscpp connection in both directions.
#include <landing_msgs/UwbRangeArray.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "landing_msgs_echo");
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<landing_msgs::UwbRangeArray>("ranges_out", 10);
  ros::Subscriber sub = nh.subscribe<landing_msgs::UwbRangeArray>(
      "ranges_in", 10, [&pub](const landing_msgs::UwbRangeArray::ConstPtr& msg) {
        landing_msgs::UwbRangeArray out = *msg;
        for (auto& r : out.ranges) r.range += 1.0;
        pub.publish(out);
      });
  ros::spin();
  return 0;
}
