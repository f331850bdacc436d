// rostests of uwb_localizer_node, run inside a namespace (see the .test files):
// Node.*      a synthetic range stream in, one fix per good message out, nothing for bad input.
// BadConfig.* nodes with malformed parameters exit instead of running.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/UwbRangeArray.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

const std::vector<Eigen::Vector3d> kAnchors = {{-10, -10, 0.2}, {10, -10, 2.5}, {10, 10, 0.2},
                                               {-10, 10, 2.5},  {0, -12, 1.5},  {0, 12, 1.0}};

landing_msgs::UwbRangeArray epoch(const Eigen::Vector3d& tag, const ros::Time& stamp) {
  landing_msgs::UwbRangeArray msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = "pad_uwb_tag";
  for (size_t i = 0; i < kAnchors.size(); ++i) {
    landing_msgs::UwbRange r;
    r.anchor_id = "A" + std::to_string(i);
    r.range = (tag - kAnchors[i]).norm();
    r.range_std = 0.0;  // node default
    r.quality = NAN;
    msg.ranges.push_back(r);
  }
  return msg;
}

// Spins (every period_s) until done() holds or timeout_s of wall time pass.
template <class Done>
bool spinUntil(Done done, double timeout_s, double period_s = 0.05) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!done() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(period_s).sleep();
  }
  return done();
}

class Node : public ::testing::Test {
 protected:
  void SetUp() override {
    pose_sub_ = nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "uwb/pose", 100, [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
          poses_.push_back(*m);
        });
    ranges_pub_ = nh_.advertise<landing_msgs::UwbRangeArray>("uwb/ranges", 100);
    spinUntil(
        [&] { return ranges_pub_.getNumSubscribers() > 0 && pose_sub_.getNumPublishers() > 0; },
        20.0);
    ASSERT_GT(ranges_pub_.getNumSubscribers(), 0u) << "node not on " << ranges_pub_.getTopic();
    ASSERT_GT(pose_sub_.getNumPublishers(), 0u) << "node not publishing " << pose_sub_.getTopic();
  }

  // Spins until a pose with `stamp` arrives (true) or 5 s pass.
  bool waitForPose(const ros::Time& stamp) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::WallTime::now() < deadline) {
      ros::spinOnce();
      for (const auto& p : poses_) {
        if (p.header.stamp == stamp) return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  // Stamps strictly after every stamp used so far.
  ros::Time nextStamp() {
    ros::Time t = ros::Time::now();
    if (t <= last_stamp_) t = last_stamp_ + ros::Duration(0.001);
    last_stamp_ = t;
    return t;
  }

  ros::NodeHandle nh_;
  ros::Subscriber pose_sub_;
  ros::Publisher ranges_pub_;
  std::vector<geometry_msgs::PoseWithCovarianceStamped> poses_;
  ros::Time last_stamp_;
};

TEST_F(Node, RelativeNamesResolveInsideTheNamespace) {
  EXPECT_EQ(pose_sub_.getTopic(), "/pad/uwb/pose");
  EXPECT_EQ(ranges_pub_.getTopic(), "/pad/uwb/ranges");
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  for (const auto& t : topics) EXPECT_NE(t.name, "/uwb/pose") << "node used an absolute name";
}

TEST_F(Node, AnchorsAreLatchedAsMarkers) {
  visualization_msgs::MarkerArray::ConstPtr markers;
  ros::Subscriber sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "uwb/anchors", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& m) { markers = m; });
  spinUntil([&] { return markers != nullptr; }, 10.0, 0.02);
  ASSERT_TRUE(markers);
  ASSERT_EQ(markers->markers.size(), 2 * kAnchors.size());  // a sphere and a label each
  EXPECT_EQ(markers->markers[0].header.frame_id, "uwb");
}

TEST_F(Node, OneUnsmoothedFixPerMessageStampedWithIt) {
  const Eigen::Vector3d velocity(0.3, 0.0, 0.0);
  std::vector<ros::Time> stamps;
  std::vector<Eigen::Vector3d> truths;
  for (int k = 0; k < 10; ++k) {
    truths.push_back(Eigen::Vector3d(-8, 6, 4) + velocity * k);
    stamps.push_back(nextStamp());
    ranges_pub_.publish(epoch(truths.back(), stamps.back()));
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_TRUE(waitForPose(stamps.back()));
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();
  ASSERT_EQ(poses_.size(), stamps.size());
  for (size_t k = 0; k < poses_.size(); ++k) {
    const auto& p = poses_[k];
    EXPECT_EQ(p.header.stamp, stamps[k]);
    EXPECT_EQ(p.header.frame_id, "uwb");
    // Exact ranges and no smoothing: the fix is the truth of that very message.
    EXPECT_NEAR(p.pose.pose.position.x, truths[k].x(), 1e-4);
    EXPECT_NEAR(p.pose.pose.position.y, truths[k].y(), 1e-4);
    EXPECT_NEAR(p.pose.pose.position.z, truths[k].z(), 1e-4);
    EXPECT_EQ(p.pose.pose.orientation.w, 1.0);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GT(p.pose.covariance[7 * i], 0.0);
      EXPECT_LT(p.pose.covariance[7 * i], 1.0);  // sigma 0.1 m ranges: sub-metre fix
    }
    // z is the weak axis of these nearly coplanar anchors.
    EXPECT_GT(p.pose.covariance[14], p.pose.covariance[0]);
  }
}

TEST_F(Node, BadMessagesProduceNoFix) {
  const Eigen::Vector3d tag(-3, 2, 4.5);
  std::vector<landing_msgs::UwbRangeArray> bad;
  auto nan = epoch(tag, nextStamp());
  for (auto& r : nan.ranges) r.range = NAN;
  bad.push_back(nan);
  auto negative = epoch(tag, nextStamp());
  for (auto& r : negative.ranges) r.range = -r.range;
  bad.push_back(negative);
  auto absurd = epoch(tag, nextStamp());
  for (auto& r : absurd.ranges) r.range = 1e7;
  bad.push_back(absurd);
  auto unknown = epoch(tag, nextStamp());
  for (auto& r : unknown.ranges) r.anchor_id = "Z" + r.anchor_id;
  bad.push_back(unknown);
  auto bad_std = epoch(tag, nextStamp());
  for (auto& r : bad_std.ranges) r.range_std = -1.0;
  bad.push_back(bad_std);
  auto duplicates = epoch(tag, nextStamp());
  const auto copy = duplicates.ranges;
  duplicates.ranges.insert(duplicates.ranges.end(), copy.begin(), copy.end());
  bad.push_back(duplicates);
  auto two = epoch(tag, nextStamp());
  two.ranges.resize(2);
  bad.push_back(two);
  bad.push_back(epoch(tag, ros::Time(0)));                            // unstamped
  bad.push_back(epoch(tag, ros::Time::now() - ros::Duration(10.0)));  // stale
  landing_msgs::UwbRangeArray empty;
  empty.header.stamp = nextStamp();
  bad.push_back(empty);

  for (const auto& m : bad) {
    ranges_pub_.publish(m);
    ros::WallDuration(0.02).sleep();
  }
  // A good message, then one stamped before it (out of order), then a final good one: only
  // the two good ones may produce a fix, in order.
  const ros::Time first_good = nextStamp();
  ranges_pub_.publish(epoch(tag, first_good));
  ros::WallDuration(0.02).sleep();
  ranges_pub_.publish(epoch(tag, first_good - ros::Duration(0.01)));
  ros::WallDuration(0.02).sleep();
  const ros::Time last_good = nextStamp();
  ranges_pub_.publish(epoch(tag, last_good));
  ASSERT_TRUE(waitForPose(last_good));
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();
  ASSERT_EQ(poses_.size(), 2u);
  EXPECT_EQ(poses_[0].header.stamp, first_good);
  EXPECT_EQ(poses_[1].header.stamp, last_good);
  for (const auto& p : poses_) EXPECT_NEAR(p.pose.pose.position.z, tag.z(), 1e-4);
}

TEST_F(Node, PartlyBadMessageIsSolvedFromItsGoodRanges) {
  const Eigen::Vector3d tag(2, -4, 3.5);
  auto msg = epoch(tag, nextStamp());
  msg.ranges[0].range = NAN;  // dropped as bad input
  landing_msgs::UwbRange unknown = msg.ranges[1];
  unknown.anchor_id = "A9";  // not in ~anchors: dropped
  msg.ranges.push_back(unknown);
  msg.ranges[4].range += 1.5;  // NLOS: rejected by the residual test
  ranges_pub_.publish(msg);
  ASSERT_TRUE(waitForPose(msg.header.stamp));
  const auto& p = poses_.back().pose.pose.position;
  // Four exact ranges are left (A1, A2, A3, A5).
  EXPECT_NEAR(p.x, tag.x(), 1e-3);
  EXPECT_NEAR(p.y, tag.y(), 1e-3);
  EXPECT_NEAR(p.z, tag.z(), 1e-3);
}

TEST(NodeFloor, CoplanarAnchorsTakeTheSideFromTheHeightPriorTopic) {
  ros::NodeHandle nh("/floor");
  std::vector<geometry_msgs::PoseWithCovarianceStamped> poses;
  ros::Subscriber sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "uwb/pose", 10,
      [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) { poses.push_back(*m); });
  ros::Publisher ranges = nh.advertise<landing_msgs::UwbRangeArray>("uwb/ranges", 10);
  ros::Publisher height = nh.advertise<sensor_msgs::Range>("height_prior", 10);
  spinUntil(
      [&] {
        return ranges.getNumSubscribers() > 0 && height.getNumSubscribers() > 0 &&
               sub.getNumPublishers() > 0;
      },
      20.0);
  ASSERT_GT(height.getNumSubscribers(), 0u);
  const std::vector<Eigen::Vector3d> floor = {
      {-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}, {0, -12, 0}};
  const Eigen::Vector3d below(2, -3, -2.5);
  const auto epochTo = [&](const ros::Time& stamp) {
    landing_msgs::UwbRangeArray msg;
    msg.header.stamp = stamp;
    for (size_t i = 0; i < floor.size(); ++i) {
      landing_msgs::UwbRange r;
      r.anchor_id = "F" + std::to_string(i);
      r.range = (below - floor[i]).norm();
      msg.ranges.push_back(r);
    }
    return msg;
  };
  // No prior and assume_above_plane false: ambiguous, so no fix.
  ranges.publish(epochTo(ros::Time::now()));
  ros::WallDuration(0.5).sleep();
  ros::spinOnce();
  EXPECT_TRUE(poses.empty());
  // A rangefinder reading of 2.5 m with offset -5 m puts the tag at z = -2.5 (below).
  sensor_msgs::Range h;
  h.header.stamp = ros::Time::now();
  h.min_range = 0.1;
  h.max_range = 10.0;
  h.range = 2.5;
  height.publish(h);
  ros::WallDuration(0.1).sleep();
  const ros::Time stamp = ros::Time::now();
  ranges.publish(epochTo(stamp));
  spinUntil([&] { return !poses.empty(); }, 5.0, 0.01);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].header.stamp, stamp);
  EXPECT_NEAR(poses[0].pose.pose.position.z, below.z(), 1e-4);
  EXPECT_NEAR(poses[0].pose.pose.position.x, below.x(), 1e-4);
}

TEST(NodeSmooth, SmoothingBlendsAJumpWithThePrediction) {
  ros::NodeHandle nh("/smooth");
  std::vector<geometry_msgs::PoseWithCovarianceStamped> poses;
  ros::Subscriber sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "uwb/pose", 10,
      [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) { poses.push_back(*m); });
  ros::Publisher ranges = nh.advertise<landing_msgs::UwbRangeArray>("uwb/ranges", 10);
  spinUntil([&] { return ranges.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 20.0);
  ASSERT_GT(ranges.getNumSubscribers(), 0u);
  const Eigen::Vector3d first(-8, 6, 4), jumped(-7, 6, 4);  // 1 m in 0.1 s
  const ros::Time t0 = ros::Time::now();
  ranges.publish(epoch(first, t0));
  ros::WallDuration(0.05).sleep();
  ranges.publish(epoch(jumped, t0 + ros::Duration(0.1)));
  spinUntil([&] { return poses.size() >= 2; }, 5.0, 0.01);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_NEAR(poses[0].pose.pose.position.x, first.x(), 1e-4);  // the first fix starts it
  EXPECT_EQ(poses[1].header.stamp, t0 + ros::Duration(0.1));
  // Smoothed: between the prediction (no motion yet) and the new fix, not equal to either.
  EXPECT_GT(poses[1].pose.pose.position.x, first.x() + 0.01);
  EXPECT_LT(poses[1].pose.pose.position.x, jumped.x() - 0.01);
}

// --- BadConfig: see bad_anchors.test.

bool nodeRunning(const std::string& name) {
  ros::V_string nodes;
  if (!ros::master::getNodes(nodes)) return false;
  return std::find(nodes.begin(), nodes.end(), name) != nodes.end();
}

TEST(BadConfig, MalformedParametersMakeTheNodeExit) {
  const std::vector<std::string> bad = {"missing_anchors", "wrong_shape", "not_a_map",
                                        "not_numbers",     "collinear",   "bad_method"};
  // The control instance (valid anchors) proves the nodes had time to start.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!nodeRunning("/bad/control") && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_TRUE(nodeRunning("/bad/control"));
  // Let the others read their parameters and exit.
  bool all_gone = false;
  while (!all_gone && ros::WallTime::now() < deadline) {
    all_gone = std::none_of(bad.begin(), bad.end(),
                            [](const std::string& n) { return nodeRunning("/bad/" + n); });
    ros::WallDuration(0.2).sleep();
  }
  for (const auto& n : bad) EXPECT_FALSE(nodeRunning("/bad/" + n)) << n << " is still running";
  EXPECT_TRUE(nodeRunning("/bad/control"));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_uwb_localizer_node");
  ros::NodeHandle nh;  // keeps the node alive across tests
  return RUN_ALL_TESTS();
}
