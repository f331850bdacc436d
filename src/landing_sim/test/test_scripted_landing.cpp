// rostest: drives landing_sim_node through mavros' interface like a landing stack
// would (stream setpoints, OFFBOARD handshake, fly to a chosen point above the pad,
// descend, disarm) and checks the vehicle moved, touchdown was reported, and the
// result's error is the offset it flew to and matches the ground-truth tf.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/LandingResult.h>
#include <landing_msgs/UwbRangeArray.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/SetMode.h>
#include <mavros_msgs/State.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Range.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace {

// Must match test/config/scripted_static.yaml.
constexpr double kStartX = 1.0, kStartY = -0.8;
constexpr double kTargetX = 0.10, kTargetY = -0.06;  // world = pad frame here
constexpr double kGearHeight = 0.1;

class ScriptedPilot {
 public:
  explicit ScriptedPilot(ros::NodeHandle& nh) {
    setpoint_pub_ =
        nh.advertise<geometry_msgs::TwistStamped>("mavros/setpoint_velocity/cmd_vel", 10);
    state_sub_ = nh.subscribe("mavros/state", 10, &ScriptedPilot::onState, this);
    pose_sub_ = nh.subscribe("mavros/local_position/pose", 10, &ScriptedPilot::onPose, this);
    range_sub_ =
        nh.subscribe("mavros/distance_sensor/rangefinder", 10, &ScriptedPilot::onRange, this);
    result_sub_ = nh.subscribe("sim/landing_result", 1, &ScriptedPilot::onResult, this);
    image_sub_ = nh.subscribe("camera/image_raw", 10, &ScriptedPilot::onImage, this);
    info_sub_ = nh.subscribe("camera/camera_info", 10, &ScriptedPilot::onInfo, this);
    uwb_sub_ = nh.subscribe("uwb/ranges", 10, &ScriptedPilot::onUwb, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / 30.0), &ScriptedPilot::onTimer, this);
  }

  std::mutex mutex;
  mavros_msgs::State state;
  bool have_state = false, have_pose = false, have_result = false, low = false;
  geometry_msgs::Point first_pose, pose;
  landing_msgs::LandingResult result;
  std::atomic<bool> descend{false};
  std::atomic<bool> streaming{false};  // setpoints are published only once this is set
  ros::Time first_setpoint;            // when streaming started
  ros::Time offboard_since;            // stamp (the simulator's clock) of the first OFFBOARD state
  std::vector<double> image_lags, image_stamps;  // s: receive time - stamp; stamp
  sensor_msgs::Image last_image;
  sensor_msgs::CameraInfo last_info;
  landing_msgs::UwbRangeArray last_uwb;

 private:
  void onState(const mavros_msgs::State& s) {
    std::lock_guard<std::mutex> l(mutex);
    state = s;
    have_state = true;
    if (s.mode == "OFFBOARD" && offboard_since.isZero()) offboard_since = s.header.stamp;
  }
  void onPose(const geometry_msgs::PoseStamped& p) {
    std::lock_guard<std::mutex> l(mutex);
    if (!have_pose) first_pose = p.pose.position;
    pose = p.pose.position;
    have_pose = true;
  }
  void onRange(const sensor_msgs::Range& r) {
    std::lock_guard<std::mutex> l(mutex);
    if (std::isfinite(r.range) && r.range < kGearHeight + 0.03) low = true;
  }
  void onResult(const landing_msgs::LandingResult& r) {
    std::lock_guard<std::mutex> l(mutex);
    result = r;
    have_result = true;
  }
  void onImage(const sensor_msgs::Image& m) {
    std::lock_guard<std::mutex> l(mutex);
    image_lags.push_back((ros::Time::now() - m.header.stamp).toSec());
    image_stamps.push_back(m.header.stamp.toSec());
    last_image = m;
  }
  void onInfo(const sensor_msgs::CameraInfo& m) {
    std::lock_guard<std::mutex> l(mutex);
    last_info = m;
  }
  void onUwb(const landing_msgs::UwbRangeArray& m) {
    std::lock_guard<std::mutex> l(mutex);
    last_uwb = m;
  }
  void onTimer(const ros::TimerEvent&) {
    if (!streaming) return;
    geometry_msgs::TwistStamped cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.header.frame_id = "map";
    {
      std::lock_guard<std::mutex> l(mutex);
      if (have_pose) {
        // map origin = vehicle start (world -> map is a pure translation).
        const double ex = kTargetX - (pose.x + kStartX), ey = kTargetY - (pose.y + kStartY);
        cmd.twist.linear.x = 1.0 * ex;
        cmd.twist.linear.y = 1.0 * ey;
        if (std::hypot(ex, ey) < 0.02) descend = true;
        cmd.twist.linear.z = descend ? -0.4 : 0.0;
      }
    }
    setpoint_pub_.publish(cmd);
    std::lock_guard<std::mutex> l(mutex);
    if (first_setpoint.isZero()) first_setpoint = cmd.header.stamp;
  }

  ros::Publisher setpoint_pub_;
  ros::Subscriber state_sub_, pose_sub_, range_sub_, result_sub_, image_sub_, info_sub_, uwb_sub_;
  ros::Timer timer_;
};

template <typename Pred>
bool waitWall(Pred pred, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (pred()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return pred();
}

TEST(ScriptedLanding, FliesOntoThePadAndReportsTheError) {
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ASSERT_TRUE(ros::service::waitForService("mavros/set_mode", ros::Duration(20.0)));
  ASSERT_TRUE(ros::service::waitForService("mavros/cmd/arming", ros::Duration(5.0)));
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  ScriptedPilot pilot(nh);
  ASSERT_TRUE(waitWall(
      [&] {
        std::lock_guard<std::mutex> l(pilot.mutex);
        return pilot.have_state;
      },
      20.0));
  {
    std::lock_guard<std::mutex> l(pilot.mutex);
    EXPECT_TRUE(pilot.state.armed);
    EXPECT_EQ(pilot.state.mode, "POSCTL");
  }
  ros::ServiceClient set_mode = nh.serviceClient<mavros_msgs::SetMode>("mavros/set_mode");
  mavros_msgs::SetMode offboard;
  offboard.request.custom_mode = "OFFBOARD";

  // Before any setpoint OFFBOARD is refused (mavros still reports it sent); a stack
  // streams, retries, and it is accepted once setpoints have streamed for 1 s (checked
  // on the simulator's stamps below). The refusal is asked for before streaming starts:
  // "right after the first setpoint" raced the test thread against the simulator's
  // clock and lost under load (the call came > 1 s of simulated time later, accepted).
  ASSERT_TRUE(set_mode.call(offboard));
  EXPECT_TRUE(offboard.response.mode_sent);
  const ros::Time first_call = ros::Time::now();
  ASSERT_TRUE(waitWall(
      [&] {
        std::lock_guard<std::mutex> l(pilot.mutex);
        return pilot.state.header.stamp > first_call;
      },
      10.0));
  {
    std::lock_guard<std::mutex> l(pilot.mutex);
    EXPECT_EQ(pilot.state.mode, "POSCTL");
  }
  pilot.streaming = true;
  ASSERT_TRUE(waitWall(
      [&] {
        std::lock_guard<std::mutex> l(pilot.mutex);
        return !pilot.first_setpoint.isZero();
      },
      10.0));
  ASSERT_TRUE(waitWall(
      [&] {
        {
          std::lock_guard<std::mutex> l(pilot.mutex);
          if (pilot.state.mode == "OFFBOARD") return true;
        }
        ros::Duration(0.2).sleep();  // simulated time
        set_mode.call(offboard);
        return false;
      },
      15.0));
  {
    std::lock_guard<std::mutex> l(pilot.mutex);
    // Both instants on the simulator's clock side: first_setpoint is this node's clock
    // at the first publication, which can only lag the simulator's (so the simulator
    // received it no earlier), and offboard_since is stamped by the simulator. Reading
    // this node's clock at the accepting call instead compared two clocks and failed
    // under load (0.34 s measured). The upper bound: retries every 0.2 s plus slack.
    const double streamed = (pilot.offboard_since - pilot.first_setpoint).toSec();
    EXPECT_GE(streamed, 1.0 - 0.01);
    EXPECT_LE(streamed, 2.5);
  }

  // Disarm just above the pad.
  ASSERT_TRUE(waitWall(
      [&] {
        std::lock_guard<std::mutex> l(pilot.mutex);
        return pilot.low;
      },
      40.0));
  EXPECT_TRUE(pilot.descend);
  ros::ServiceClient arming = nh.serviceClient<mavros_msgs::CommandBool>("mavros/cmd/arming");
  mavros_msgs::CommandBool disarm;
  disarm.request.value = false;
  ASSERT_TRUE(arming.call(disarm));
  EXPECT_TRUE(disarm.response.success);

  ASSERT_TRUE(waitWall(
      [&] {
        std::lock_guard<std::mutex> l(pilot.mutex);
        return pilot.have_result;
      },
      20.0));
  std::lock_guard<std::mutex> l(pilot.mutex);
  EXPECT_TRUE(pilot.result.success) << pilot.result.reason;
  EXPECT_EQ(pilot.result.reason, "landed");
  EXPECT_NEAR(pilot.result.error_x, kTargetX, 0.03);
  EXPECT_NEAR(pilot.result.error_y, kTargetY, 0.03);
  EXPECT_GT(pilot.result.touchdown_speed, 0.0);
  EXPECT_LT(pilot.result.touchdown_speed, 1.0);
  EXPECT_GT(pilot.result.flight_time, 2.0);
  // It moved from its start to the target.
  EXPECT_GT(std::hypot(pilot.pose.x - pilot.first_pose.x, pilot.pose.y - pilot.first_pose.y), 1.0);
  EXPECT_LT(pilot.pose.z - pilot.first_pose.z, -1.5);
  // Camera: mono8 at the scenario size, stamped at capture (the 8 Hz grid from the
  // clock start, 100 s) and delivered latency_s = 0.37 s later.
  ASSERT_GT(pilot.image_lags.size(), 20u);
  EXPECT_EQ(pilot.last_image.encoding, "mono8");
  EXPECT_EQ(pilot.last_image.width, 320u);
  EXPECT_EQ(pilot.last_image.height, 240u);
  EXPECT_EQ(pilot.last_image.header.frame_id, "camera_optical_frame");
  EXPECT_EQ(pilot.last_info.width, 320u);
  EXPECT_GT(pilot.last_info.K[0], 0.0);
  for (double stamp : pilot.image_stamps) {
    const double k = (stamp - 100.0) * 8.0;
    EXPECT_NEAR(k, std::round(k), 1e-6);
  }
  std::vector<double> lags = pilot.image_lags;
  std::nth_element(lags.begin(), lags.begin() + lags.size() / 2, lags.end());
  // Received no earlier than latency_s after capture; later by however long this
  // test's threads take to get to the callback while the clock moves on.
  EXPECT_GT(lags[lags.size() / 2], 0.365);
  EXPECT_LT(lags[lags.size() / 2], 0.6);
  // UWB: one range per anchor A0..A5 from the vehicle's tag.
  ASSERT_EQ(pilot.last_uwb.ranges.size(), 6u);
  EXPECT_EQ(pilot.last_uwb.header.frame_id, "uwb_tag");
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(pilot.last_uwb.ranges[i].anchor_id, "A" + std::to_string(i));
    EXPECT_GT(pilot.last_uwb.ranges[i].range, 5.0);  // anchors are 10-15 m away
    EXPECT_DOUBLE_EQ(pilot.last_uwb.ranges[i].range_std, 0.10);
  }
  // The result agrees with the ground truth on tf (the vehicle rests where it landed).
  const auto base = tf.lookupTransform("world", "base_link_gt", ros::Time(0), ros::Duration(2.0));
  const auto pad = tf.lookupTransform("world", "pad_gt", ros::Time(0), ros::Duration(2.0));
  EXPECT_NEAR(base.transform.translation.x - pad.transform.translation.x, pilot.result.error_x,
              0.01);
  EXPECT_NEAR(base.transform.translation.y - pad.transform.translation.y, pilot.result.error_y,
              0.01);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_scripted_landing");
  return RUN_ALL_TESTS();
}
