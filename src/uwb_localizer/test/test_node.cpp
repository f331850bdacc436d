// rostests of uwb_localizer_node, run inside a namespace (see the .test files):
// Node.*      a synthetic range stream in, one fix per good message out, nothing for bad input.
// BadConfig.* nodes with malformed parameters exit instead of running.
// SimClock.*  simulated time published by this test (sim_clock.test): future stamps, the
//             clock going back, a flood of unknown anchor ids and the size of the logs.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/UwbRangeArray.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Range.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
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

// --- SimClock: see sim_clock.test. This node publishes /clock, so every stamp relative to
// the uwb_localizer's ros::Time::now() is exact whatever the load; the waits below are wall
// time and only bound how long a message may take to travel.

class SimClock : public ::testing::Test {
 protected:
  using Values = std::map<std::string, std::string>;

  void SetUp() override {
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    pose_sub_ = nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "uwb/pose", 100, [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
          pose_stamps_.push_back(m->header.stamp);
          pose_x_.push_back(m->pose.pose.position.x);
        });
    ranges_pub_ = nh_.advertise<landing_msgs::UwbRangeArray>("uwb/ranges", 100);
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& status : m->status) {
            if (status.name != "sim/uwb_localizer: UWB fix") continue;
            diag_stamp_ = m->header.stamp;
            diag_.clear();
            for (const auto& kv : status.values) diag_[kv.key] = kv.value;
          }
        });
    rosout_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 1000,
                                                    [this](const rosgraph_msgs::Log::ConstPtr& m) {
                                                      if (m->name == "/sim/uwb_localizer")
                                                        logs_.push_back(*m);
                                                    });
    // 20 s: the node and the master may start slowly on a loaded machine.
    ASSERT_TRUE(spinUntil(
        [&] {
          return ranges_pub_.getNumSubscribers() > 0 && pose_sub_.getNumPublishers() > 0 &&
                 clock_pub_.getNumSubscribers() > 0 && diag_sub_.getNumPublishers() > 0;
        },
        20.0))
        << "uwb_localizer not connected in ns /sim";
  }

  void setClock(const ros::Time& t) {
    rosgraph_msgs::Clock c;
    c.clock = t;
    clock_pub_.publish(c);
    now_ = t;
  }

  // Advances the clock from `from` in 0.1 s steps until the node's diagnostics are stamped at
  // or after `from` and at most 0.15 s before the newest clock sent. That proves the node's
  // clock is within 0.15 s of this test's (so the next message, 0.05 s later, is no more than
  // 0.2 s ahead of it, less than max_future_stamp) and that every message sent before was
  // handled; returns their values. At most 80 steps (8 simulated s; the node publishes
  // diagnostics every simulated second) and 20 s of wall time.
  Values diagnosticsAfter(const ros::Time& from) {
    setClock(from);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    const auto current = [&] {
      return diag_stamp_ >= from && diag_stamp_ + ros::Duration(0.15) >= now_;
    };
    for (int step = 0; step < 80 && ros::WallTime::now() < deadline; ++step) {
      if (spinUntil(current, 0.25, 0.01)) return diag_;
      setClock(now_ + ros::Duration(0.1));
    }
    ADD_FAILURE() << "no diagnostics from /sim/uwb_localizer stamped >= " << from;
    return {};
  }

  static std::string value(const Values& v, const std::string& key) {
    const auto it = v.find(key);
    return it == v.end() ? std::string() : it->second;
  }

  static unsigned long counter(const Values& v, const std::string& key) {
    const auto it = v.find(key);
    return it == v.end() ? 0 : std::stoul(it->second);
  }

  // Sends a message stamped `stamp` with exact ranges and waits (5 s wall) for its fix.
  bool sendAndWaitForFix(const landing_msgs::UwbRangeArray& msg) {
    ranges_pub_.publish(msg);
    return waitForFix(msg.header.stamp, 5.0);
  }

  bool waitForFix(const ros::Time& stamp, double timeout_s) {
    return spinUntil(
        [&] {
          return std::find(pose_stamps_.begin(), pose_stamps_.end(), stamp) != pose_stamps_.end();
        },
        timeout_s, 0.005);
  }

  ros::NodeHandle nh_;  // in ns /sim (the test runs there)
  ros::Publisher clock_pub_, ranges_pub_;
  ros::Subscriber pose_sub_, diag_sub_, rosout_sub_;
  std::vector<ros::Time> pose_stamps_;
  std::vector<double> pose_x_;
  std::vector<rosgraph_msgs::Log> logs_;
  Values diag_;
  ros::Time diag_stamp_, now_;
};

// The reported fault: a message stamped now + 0.9 s every 0.5 s (within max_stamp_age) was
// taken, and every real message after it was then out of order until the clock caught up.
// Each test starts at its own time base, later than the previous test's (so the node's
// diagnostics timer is never ahead of the clock).
TEST_F(SimClock, FutureStampedMessagesDoNotBlockRealOnes) {
  const ros::Time base(1000.0);
  const Values before = diagnosticsAfter(base);
  ASSERT_FALSE(before.empty());
  // The future-stamped messages put the tag 6 m away from the real ones (their stamps
  // coincide with later real ones), so that a fix from one shows.
  const Eigen::Vector3d tag(1, 2, 4), elsewhere(7, 2, 4);
  int future_sent = 0;
  ros::Time t = now_;
  for (int k = 1; k <= 60; ++k) {  // 3 s of 20 Hz ranging
    t += ros::Duration(0.05);
    setClock(t);
    if (k % 10 == 0) {  // every 0.5 s
      ranges_pub_.publish(epoch(elsewhere, t + ros::Duration(0.9)));
      ++future_sent;
    }
    // The same connection delivers in order: this fix also proves the future one was handled.
    ASSERT_TRUE(sendAndWaitForFix(epoch(tag, t))) << "no fix for the real message at " << t;
  }
  EXPECT_EQ(pose_stamps_.size(), 60u);
  for (size_t i = 0; i < pose_x_.size(); ++i) {
    EXPECT_NEAR(pose_x_[i], tag.x(), 1e-3)
        << "a fix from a future-stamped message at " << pose_stamps_[i];
  }
  const Values after = diagnosticsAfter(t + ros::Duration(0.1));
  EXPECT_EQ(counter(after, "messages dropped (stamp in the future)") -
                counter(before, "messages dropped (stamp in the future)"),
            static_cast<unsigned long>(future_sent));
  EXPECT_EQ(counter(after, "clock went back (timeline resets)"),
            counter(before, "clock went back (timeline resets)"));
  // Each anchor's range bias is on diagnostics (the calibrated 0 m: estimation is off here),
  // with what was done with the height and the covariance's noise factor (exact ranges: 1).
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(value(after, "range bias A" + std::to_string(i)), "0.000 m (calibrated)") << i;
  }
  EXPECT_EQ(value(after, "height used"), "no");
  EXPECT_EQ(value(after, "range noise variance factor"), "1");
}

// The clock goes back by 0.8 s (more than max_future_stamp, less than max_stamp_age): the
// node resets its timeline at once instead of dropping every message as out of order until
// the clock has caught up with the last stamp.
TEST_F(SimClock, ClockJumpBackRecoversAtOnce) {
  const ros::Time base(2000.0);
  const Values before = diagnosticsAfter(base);
  ASSERT_FALSE(before.empty());
  const Eigen::Vector3d tag(-2, 3, 5);
  ros::Time t = now_;
  for (int k = 0; k < 10; ++k) {
    t += ros::Duration(0.05);
    setClock(t);
    ASSERT_TRUE(sendAndWaitForFix(epoch(tag, t)));
  }
  t -= ros::Duration(0.8);
  setClock(t);
  t += ros::Duration(0.05);
  // The /clock and ranges topics are separate connections, so the node may see this first
  // message before the jump: it is resent (same stamp) until fixed. Before the jump it is
  // out of order for any rule; after it only the reset lets it through.
  const landing_msgs::UwbRangeArray first = epoch(tag, t);
  bool fixed = false;
  for (int attempt = 0; attempt < 20 && !fixed; ++attempt) {
    ranges_pub_.publish(first);
    fixed = waitForFix(t, 0.25);
  }
  ASSERT_TRUE(fixed) << "no fix after the clock went back to " << t;
  for (int k = 0; k < 10; ++k) {  // still before the last stamp before the jump
    t += ros::Duration(0.05);
    setClock(t);
    ASSERT_TRUE(sendAndWaitForFix(epoch(tag, t))) << "no fix at " << t;
  }
  const Values after = diagnosticsAfter(t + ros::Duration(0.1));
  EXPECT_EQ(counter(after, "clock went back (timeline resets)") -
                counter(before, "clock went back (timeline resets)"),
            1u);
  EXPECT_EQ(counter(after, "messages dropped (stamp in the future)"),
            counter(before, "messages dropped (stamp in the future)"));
}

// 10,000 ranges with unknown anchor ids in each message once gave a 457,779-character warning.
// Every log line of the node stays short, the warnings are throttled, and the good ranges in
// the same messages still give fixes.
TEST_F(SimClock, UnknownIdFloodKeepsLogsShortAndFew) {
  const ros::Time base(3000.0);
  ASSERT_FALSE(diagnosticsAfter(base).empty());
  // Make sure this node receives the uwb_localizer's /rosout: a zero-stamped message draws a
  // (throttled, 5 simulated s) warning; the clock moves on 6 s between tries.
  landing_msgs::UwbRangeArray zero = epoch(Eigen::Vector3d(0, 0, 3), ros::Time(0));
  const auto heard = [&] {
    return std::any_of(logs_.begin(), logs_.end(), [](const rosgraph_msgs::Log& l) {
      return l.msg.find("zero stamp") != std::string::npos;
    });
  };
  for (int attempt = 0; attempt < 10 && !heard(); ++attempt) {
    setClock(now_ + ros::Duration(6.0));
    ranges_pub_.publish(zero);
    spinUntil(heard, 1.0, 0.01);
  }
  ASSERT_TRUE(heard()) << "no /rosout from /sim/uwb_localizer";
  const size_t first_log = logs_.size();

  const Eigen::Vector3d tag(4, -1, 3);
  ros::Time t = now_;
  for (int k = 0; k < 20; ++k) {  // 2 simulated s
    t += ros::Duration(0.1);
    setClock(t);
    landing_msgs::UwbRangeArray msg = epoch(tag, t);
    landing_msgs::UwbRange unknown = msg.ranges[0];
    for (int i = 0; i < 10000; ++i) {
      unknown.anchor_id = "U" + std::to_string(k) + "_" + std::to_string(i);
      msg.ranges.push_back(unknown);
    }
    ASSERT_TRUE(sendAndWaitForFix(msg)) << "no fix from the 6 good ranges at " << t;
  }
  const Values diag = diagnosticsAfter(t + ros::Duration(0.1));
  const std::string dropped = value(diag, "ranges dropped (bad input)");
  EXPECT_LT(dropped.size(), 1000u) << dropped.substr(0, 200);
  EXPECT_NE(dropped.find("10000 unknown anchor id"), std::string::npos) << dropped.substr(0, 200);
  // The node's log messages travel asynchronously: wait (up to 5 s) for the flood's warning,
  // then 1 s more for any later one.
  const auto flood_warnings = [&] {
    return std::count_if(logs_.begin() + first_log, logs_.end(), [](const rosgraph_msgs::Log& l) {
      return l.msg.find("unknown anchor id") != std::string::npos;
    });
  };
  spinUntil([&] { return flood_warnings() > 0; }, 5.0, 0.01);
  spinUntil([] { return false; }, 1.0, 0.05);
  const long warnings = flood_warnings();
  EXPECT_GE(warnings, 1);
  EXPECT_LE(warnings, 1) << "20 messages in 2 simulated s, throttled to one per 5 s";
  const size_t node_logs = logs_.size() - first_log;
  EXPECT_LE(node_logs, 3u);
  for (size_t i = first_log; i < logs_.size(); ++i) {
    EXPECT_LT(logs_[i].msg.size(), 1000u) << logs_[i].msg.substr(0, 200);
    if (logs_[i].msg.find("unknown anchor id") != std::string::npos) {
      EXPECT_NE(logs_[i].msg.find("dropped 10000 of 10006 ranges"), std::string::npos)
          << logs_[i].msg.substr(0, 200);
    }
  }
}

// --- BadConfig: see bad_anchors.test.

bool nodeRunning(const std::string& name) {
  ros::V_string nodes;
  if (!ros::master::getNodes(nodes)) return false;
  return std::find(nodes.begin(), nodes.end(), name) != nodes.end();
}

TEST(BadConfig, MalformedParametersMakeTheNodeExit) {
  const std::vector<std::string> bad = {"missing_anchors", "wrong_shape", "not_a_map",
                                        "not_numbers",     "collinear",   "bad_method",
                                        "bad_future_stamp"};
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
