// rostest of pad_estimator_node: a vehicle flying east at 0.5 m/s over a pad that drives
// north at 0.3 m/s; pad poses 0.2 s late at 10 Hz. Checks the estimate (level frame,
// predicted to its stamp, the pad's own velocity), the innovations topic, and that bad
// poses (NaN, a foreign frame) are refused without disturbing the estimate.
// Wall time: the poses are stamped with the node's clock; only the estimate's own stamps
// and the poses' capture stamps enter the checks, and every wait has a bound.
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/EstimatorInnovation.h>
#include <landing_msgs/LandingTarget.h>
#include <landing_msgs/PadMeasurement.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

namespace {

const Eigen::Vector3d kVehicleVelocity(0.5, 0.0, 0.0);  // m/s, ENU
const Eigen::Vector3d kPadVelocity(0.0, 0.3, 0.0);      // m/s, ENU
constexpr double kLatency = 0.2;                        // s, capture -> publication

class EstimatorNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vel_pub_ =
        nh_.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 50);
    pose_pub_ = nh_.advertise<landing_msgs::PadMeasurement>("tag_servo/pad_measurement", 20);
    target_sub_ = nh_.subscribe("pad_estimator/target", 200, &EstimatorNodeTest::onTarget, this);
    innovation_sub_ =
        nh_.subscribe("pad_estimator/innovations", 200, &EstimatorNodeTest::onInnovation, this);
    spinner_.start();
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while ((vel_pub_.getNumSubscribers() == 0 || pose_pub_.getNumSubscribers() == 0 ||
            target_sub_.getNumPublishers() == 0 || innovation_sub_.getNumPublishers() == 0) &&
           ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_GT(pose_pub_.getNumSubscribers(), 0u) << "pad_estimator did not connect";
    start_ = ros::Time::now();
  }

  // Pad minus vehicle at t (s since start_).
  Eigen::Vector3d relative(double t) const {
    return Eigen::Vector3d(2.0, -1.0, -2.5) + (kPadVelocity - kVehicleVelocity) * t;
  }

  landing_msgs::PadMeasurement poseAt(double t) const {
    landing_msgs::PadMeasurement m;
    m.header.stamp = start_ + ros::Duration(t);
    m.header.frame_id = "map";
    const Eigen::Vector3d p = relative(t);
    m.position.x = p.x();
    m.position.y = p.y();
    m.position.z = p.z();
    for (int i = 0; i < 3; ++i) m.covariance[4 * i] = 1e-4;
    m.tags = 1;
    return m;
  }

  // Streams velocity at 50 Hz and poses at 10 Hz (each kLatency late) for `duration` s of
  // wall time; `bad(k)` may replace the k-th pose.
  template <typename Bad>
  void stream(double duration, Bad bad) {
    const ros::Time end = ros::Time::now() + ros::Duration(duration);
    double next_pose = std::max(0.0, (ros::Time::now() - start_).toSec() - kLatency);
    int k = 0;
    while (ros::Time::now() < end) {
      const double t = (ros::Time::now() - start_).toSec();
      geometry_msgs::TwistStamped v;
      v.header.stamp = ros::Time::now();
      v.header.frame_id = "map";
      v.twist.linear.x = kVehicleVelocity.x();
      vel_pub_.publish(v);
      if (t >= next_pose + kLatency) {
        landing_msgs::PadMeasurement m = poseAt(next_pose);
        bad(k++, &m);
        pose_pub_.publish(m);
        next_pose += 0.1;
      }
      ros::WallDuration(0.02).sleep();
    }
  }

  void onTarget(const landing_msgs::LandingTarget& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    targets_.push_back(msg);
  }
  void onInnovation(const landing_msgs::EstimatorInnovation& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    innovations_.push_back(msg);
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  ros::Publisher vel_pub_, pose_pub_;
  ros::Subscriber target_sub_, innovation_sub_;
  ros::Time start_;
  std::mutex mutex_;
  std::vector<landing_msgs::LandingTarget> targets_;
  std::vector<landing_msgs::EstimatorInnovation> innovations_;
};

TEST_F(EstimatorNodeTest, EstimatesThePadAndReportsEveryPose) {
  stream(3.0, [](int k, landing_msgs::PadMeasurement* m) {
    if (k == 12) m->covariance[0] = std::numeric_limits<double>::quiet_NaN();  // refused
    if (k == 15) m->header.frame_id = "base_stabilized";                       // refused
  });
  std::vector<landing_msgs::LandingTarget> targets;
  std::vector<landing_msgs::EstimatorInnovation> innovations;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    targets = targets_;
    innovations = innovations_;
  }
  ASSERT_GT(targets.size(), 20u);
  const landing_msgs::LandingTarget& last = targets.back();
  ASSERT_TRUE(last.position_valid);
  EXPECT_TRUE(last.visible);
  EXPECT_EQ(last.header.frame_id, "map");
  EXPECT_EQ(last.source, landing_msgs::LandingTarget::SOURCE_TAG);
  const Eigen::Vector3d truth = relative((last.header.stamp - start_).toSec());
  EXPECT_NEAR(last.position.x, truth.x(), 0.03);
  EXPECT_NEAR(last.position.y, truth.y(), 0.03);
  EXPECT_NEAR(last.position.z, truth.z(), 0.03);
  EXPECT_NEAR(last.pad_velocity.x, kPadVelocity.x(), 0.05);
  EXPECT_NEAR(last.pad_velocity.y, kPadVelocity.y(), 0.05);
  EXPECT_NEAR(last.velocity.x, kPadVelocity.x() - kVehicleVelocity.x(), 0.05);
  EXPECT_TRUE(last.height_valid);
  EXPECT_NEAR(last.height, -truth.z(), 0.03);
  // The last pose's latency plus up to one pose period (0.1 s) and the timer's; wall time
  // on a loaded machine may add to it.
  EXPECT_GE(last.age, kLatency - 0.02);
  EXPECT_LE(last.age, kLatency + 0.6);

  // One innovation per pose that reached the filter (the foreign-frame one did not): the
  // start, the fused ones with a NIS, and the NaN one refused as invalid.
  int fused = 0, invalid = 0, started = 0;
  for (const auto& i : innovations) {
    EXPECT_EQ(i.source, landing_msgs::LandingTarget::SOURCE_TAG);
    EXPECT_EQ(i.dof, 3u);
    if (i.result == "fused") {
      ++fused;
      ASSERT_EQ(i.innovation.size(), 3u);
      EXPECT_TRUE(std::isfinite(i.nis));
      EXPECT_LE(i.nis, i.gate);
    }
    invalid += i.result == "invalid";
    started += i.result == "started";
  }
  EXPECT_EQ(started, 1);
  EXPECT_EQ(invalid, 1);
  EXPECT_GE(fused, 20);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_pad_estimator_nodelet");
  return RUN_ALL_TESTS();
}
