// Drives landing_fsm/LandingFsmNodelet with a scripted fake autopilot and world:
// a first-order vehicle that obeys cmd_vel only when armed and in OFFBOARD, serves
// mavros/set_mode and mavros/cmd/arming like PX4 (OFFBOARD refused without a
// setpoint stream), publishes mavros/state, local pose/velocity (yawed by 0.5 rad),
// UWB fixes and an ideal tag_servo/target of a pad moving at 0.3 m/s.
// ~scenario: nominal | camera_cut | uwb_cut | offboard_lost.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/LandingStatus.h>
#include <landing_msgs/LandingTarget.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/SetMode.h>
#include <mavros_msgs/State.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

namespace {

constexpr double kYaw = 0.5;       // rad, vehicle heading (frames must be converted)
constexpr double kPadSpeed = 0.3;  // m/s, east
constexpr double kTau = 0.15;      // s, vehicle velocity response
constexpr double kHalfFov = 40.0 * M_PI / 180.0;
constexpr double kMinVisibleHeight = 0.25;  // m, tag too large below this

struct StatusSample {
  double t;
  std::string state, reason;
  unsigned retries;
};

class FakeWorld {
 public:
  explicit FakeWorld(ros::NodeHandle& nh) {
    cmd_sub_ = nh.subscribe("mavros/setpoint_velocity/cmd_vel", 50, &FakeWorld::onCmd, this);
    status_sub_ = nh.subscribe("landing_fsm/status", 50, &FakeWorld::onStatus, this);
    state_pub_ = nh.advertise<mavros_msgs::State>("mavros/state", 5);
    pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("mavros/local_position/pose", 5);
    vel_pub_ = nh.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 5);
    uwb_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("uwb/pose", 5);
    pad_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pad/uwb/pose", 5);
    target_pub_ = nh.advertise<landing_msgs::LandingTarget>("tag_servo/target", 5);
    mode_srv_ = nh.advertiseService("mavros/set_mode", &FakeWorld::onSetMode, this);
    arm_srv_ = nh.advertiseService("mavros/cmd/arming", &FakeWorld::onArming, this);
    start_client_ = nh.serviceClient<std_srvs::Trigger>("landing_fsm/start");
    ros::param::param("landing_fsm/max_horizontal_speed", max_h_, 2.5);
    ros::param::param("landing_fsm/max_up_speed", max_up_, 1.0);
    ros::param::param("landing_fsm/max_down_speed", max_down_, 1.0);
  }

  double now() const { return (ros::WallTime::now() - t0_).toSec(); }

  // One step of physics and sensors; call at ~200 Hz.
  void step() {
    const double t = now();
    const double dt = std::min(t - last_step_, 0.05);
    last_step_ = t;
    pad_ += Eigen::Vector3d(kPadSpeed, 0.0, 0.0) * dt;
    const bool obeying = armed_ && mode_ == "OFFBOARD" && t - last_cmd_ < 0.5;
    if (!contact_) {
      if (armed_) {
        const Eigen::Vector3d desired = obeying ? cmd_ : Eigen::Vector3d::Zero();
        velocity_ += (desired - velocity_) * std::min(1.0, dt / kTau);
      } else if (started_at >= 0.0) {
        velocity_.z() -= 9.81 * dt;  // motors off in the air: it drops
      }
      position_ += velocity_ * dt;
      if (position_.z() <= pad_.z()) {
        contact_ = true;
        contact_error_ = (position_ - pad_).head<2>();
        contact_time_ = t;
      }
    }
    if (contact_) {  // sits on the moving pad
      position_ = pad_;
      velocity_ = Eigen::Vector3d(kPadSpeed, 0.0, 0.0);
    }
    publishSensors(t);
  }

  bool callStart(std::string* message = nullptr) {
    std_srvs::Trigger srv;
    const bool ok = start_client_.call(srv) && srv.response.success;
    if (message) *message = srv.response.message;
    return ok;
  }

  // Scripted faults.
  bool camera_cut = false, uwb_cut = false;
  void pilotSwitchesMode(const std::string& mode) {
    mode_ = mode;
    pilot_switch_time_ = now();
  }

  // Observations.
  std::vector<double> cmd_times;   // receipt, s since the test started
  std::vector<double> cmd_stamps;  // header stamps, s (the nodelet's clock)
  std::vector<double> set_mode_times, arm_times, disarm_times;
  std::vector<StatusSample> statuses;
  int out_of_limits = 0;
  bool commands_before_start_zero = true;
  Eigen::Vector2d contact_error_ = Eigen::Vector2d::Zero();
  bool contact_ = false;
  double contact_time_ = 0.0;
  double pilot_switch_time_ = -1.0;
  double started_at = -1.0;
  Eigen::Vector3d cmd_ = Eigen::Vector3d::Zero();

  std::string state() const { return statuses.empty() ? "" : statuses.back().state; }
  double height() const { return position_.z() - pad_.z(); }
  bool armed() const { return armed_; }
  // States in order, consecutive duplicates collapsed.
  std::vector<std::string> sequence() const {
    std::vector<std::string> s;
    for (const auto& st : statuses) {
      if (s.empty() || s.back() != st.state) s.push_back(st.state);
    }
    return s;
  }

 private:
  void onCmd(const geometry_msgs::TwistStamped::ConstPtr& msg) {
    const double t = now();
    cmd_times.push_back(t);
    cmd_stamps.push_back(msg->header.stamp.toSec());
    last_cmd_ = t;
    cmd_ = Eigen::Vector3d(msg->twist.linear.x, msg->twist.linear.y, msg->twist.linear.z);
    const bool ok = cmd_.allFinite() && cmd_.head<2>().norm() <= max_h_ + 1e-6 &&
                    cmd_.z() <= max_up_ + 1e-6 && cmd_.z() >= -max_down_ - 1e-6 &&
                    msg->header.frame_id == "map" && !msg->header.stamp.isZero();
    if (!ok) ++out_of_limits;
    if (started_at < 0.0 && !cmd_.isZero()) commands_before_start_zero = false;
  }
  void onStatus(const landing_msgs::LandingStatus::ConstPtr& msg) {
    statuses.push_back({now(), msg->state, msg->reason, msg->retries});
  }
  bool onSetMode(mavros_msgs::SetMode::Request& req, mavros_msgs::SetMode::Response& res) {
    const double t = now();
    set_mode_times.push_back(t);
    res.mode_sent = true;
    // PX4 accepts OFFBOARD only with a live setpoint stream.
    if (req.custom_mode == "OFFBOARD" && cmd_times.size() > 10 && t - last_cmd_ < 0.5) {
      mode_ = "OFFBOARD";
    }
    return true;
  }
  bool onArming(mavros_msgs::CommandBool::Request& req, mavros_msgs::CommandBool::Response& res) {
    (req.value ? arm_times : disarm_times).push_back(now());
    armed_ = req.value;
    res.success = true;
    res.result = 0;
    return true;
  }
  void publishSensors(double t) {
    const ros::Time stamp = ros::Time::now();
    if (t - last_state_ >= 0.1) {
      last_state_ = t;
      mavros_msgs::State s;
      s.header.stamp = stamp;
      s.connected = true;
      s.armed = armed_;
      s.mode = mode_;
      state_pub_.publish(s);
    }
    if (t - last_pose_ >= 0.02) {
      last_pose_ = t;
      geometry_msgs::PoseStamped pose;
      pose.header.stamp = stamp;
      pose.header.frame_id = "map";
      pose.pose.position.x = position_.x();
      pose.pose.position.y = position_.y();
      pose.pose.position.z = position_.z();
      pose.pose.orientation.z = std::sin(kYaw / 2);
      pose.pose.orientation.w = std::cos(kYaw / 2);
      pose_pub_.publish(pose);
      geometry_msgs::TwistStamped vel;
      vel.header = pose.header;
      vel.twist.linear.x = velocity_.x();
      vel.twist.linear.y = velocity_.y();
      vel.twist.linear.z = velocity_.z();
      vel_pub_.publish(vel);
    }
    if (t - last_uwb_ >= 0.1) {
      last_uwb_ = t;
      geometry_msgs::PoseWithCovarianceStamped fix;
      fix.header.stamp = stamp;
      fix.header.frame_id = "uwb";
      fix.pose.pose.orientation.w = 1.0;
      if (!uwb_cut) {
        fix.pose.pose.position.x = position_.x();
        fix.pose.pose.position.y = position_.y();
        fix.pose.pose.position.z = position_.z();
        uwb_pub_.publish(fix);
      }
      fix.pose.pose.position.x = pad_.x();
      fix.pose.pose.position.y = pad_.y();
      fix.pose.pose.position.z = pad_.z();
      pad_pub_.publish(fix);
    }
    if (t - last_target_ >= 1.0 / 15.0) {
      last_target_ = t;
      const Eigen::Matrix2d R_map_bs = Eigen::Rotation2Dd(kYaw).toRotationMatrix();
      const Eigen::Vector2d rel = R_map_bs.transpose() * (pad_ - position_).head<2>();
      const Eigen::Vector2d rel_vel =
          R_map_bs.transpose() * (Eigen::Vector2d(kPadSpeed, 0.0) - velocity_.head<2>());
      const double h = height();
      const bool in_view =
          !camera_cut && !contact_ && h > kMinVisibleHeight && rel.norm() < h * std::tan(kHalfFov);
      if (in_view) last_seen_ = t;
      landing_msgs::LandingTarget target;
      target.header.stamp = stamp;
      target.header.frame_id = "base_stabilized";
      target.visible = in_view;
      target.age = last_seen_ < 0.0 ? 1e3 : t - last_seen_;
      target.position.x = rel.x();
      target.position.y = rel.y();
      target.position.z = -h;
      target.velocity.x = rel_vel.x();
      target.velocity.y = rel_vel.y();
      target_pub_.publish(target);
    }
  }

  ros::Subscriber cmd_sub_, status_sub_;
  ros::Publisher state_pub_, pose_pub_, vel_pub_, uwb_pub_, pad_pub_, target_pub_;
  ros::ServiceServer mode_srv_, arm_srv_;
  ros::ServiceClient start_client_;
  ros::WallTime t0_ = ros::WallTime::now();
  double max_h_ = 2.5, max_up_ = 1.0, max_down_ = 1.0;
  double last_step_ = 0.0, last_cmd_ = -1.0, last_state_ = -1.0, last_pose_ = -1.0,
         last_uwb_ = -1.0, last_target_ = -1.0, last_seen_ = -1.0;
  Eigen::Vector3d position_{-3.0, 2.0, 3.0}, velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pad_ = Eigen::Vector3d::Zero();
  bool armed_ = false;
  std::string mode_ = "POSCTL";
};

// Runs the world until `done` or the wall-clock budget is spent.
template <typename Done>
void run(FakeWorld& world, double budget_s, Done done) {
  const double end = world.now() + budget_s;
  while (ros::ok() && world.now() < end && !done()) {
    ros::spinOnce();
    world.step();
    ros::WallDuration(0.005).sleep();
  }
}

double rateBetween(const std::vector<double>& times, double from, double to) {
  int n = 0;
  for (double t : times) n += (t >= from && t < to) ? 1 : 0;
  return n / (to - from);
}

bool contains(const std::vector<std::string>& seq, const std::vector<std::string>& wanted) {
  size_t i = 0;
  for (const auto& s : seq) {
    if (i < wanted.size() && s == wanted[i]) ++i;
  }
  return i == wanted.size();
}

std::string join(const std::vector<std::string>& seq) {
  std::string s;
  for (const auto& x : seq) s += x + " ";
  return s;
}

// Streams, then starts the landing once the nodelet has been publishing for 1 s.
void startAfterStreaming(FakeWorld& world) {
  run(world, 20.0, [&] { return world.cmd_times.size() > 30; });
  ASSERT_GT(world.cmd_times.size(), 30u) << "no setpoint stream";
  EXPECT_TRUE(world.set_mode_times.empty()) << "mode requested before start";
  EXPECT_TRUE(world.commands_before_start_zero);
  ros::service::waitForService("landing_fsm/start", ros::Duration(10.0));
  world.started_at = world.now();
  ASSERT_TRUE(world.callStart());
}

std::string scenario() {
  std::string s;
  ros::param::param<std::string>("~scenario", s, "nominal");
  return s;
}

void expectCommonInvariants(const FakeWorld& world) {
  EXPECT_EQ(world.out_of_limits, 0) << "setpoints outside the limits or badly stamped";
  // Streamed at >= 20 Hz in every second of the run (the timer runs at 30 Hz; the
  // stamps are the nodelet's own publish times), without a gap mavros would notice.
  const std::vector<double>& stamps = world.cmd_stamps;
  for (double from = stamps.front(); from + 1.0 < stamps.back(); from += 1.0) {
    EXPECT_GE(rateBetween(stamps, from, from + 1.0), 20.0) << "at t = " << from;
  }
  // PX4 leaves OFFBOARD after 0.5 s without a setpoint (COM_OF_LOSS_T); this test runs
  // in wall time, where a loaded 2-core CI machine delays single ticks by ~0.15 s.
  double max_gap = 0.0;
  for (size_t i = 1; i < stamps.size(); ++i) max_gap = std::max(max_gap, stamps[i] - stamps[i - 1]);
  EXPECT_LT(max_gap, 0.25);
  // Handshake: OFFBOARD and arming only after start; OFFBOARD succeeded.
  ASSERT_FALSE(world.set_mode_times.empty());
  EXPECT_GE(world.set_mode_times.front(), world.started_at);
  ASSERT_FALSE(world.arm_times.empty());
  EXPECT_GE(world.arm_times.front(), world.started_at);
}

TEST(LandingFsmNodelet, Scenario) {
  ros::NodeHandle nh;
  FakeWorld world(nh);
  startAfterStreaming(world);
  const std::string which = scenario();

  if (which == "nominal") {
    run(world, 40.0, [&] { return world.state() == "DONE"; });
    run(world, 1.0, [&] { return world.contact_; });  // disarmed just above the pad: drops
    const auto seq = world.sequence();
    EXPECT_TRUE(
        contains(seq, {"IDLE", "UWB_GUIDANCE", "TRACKING", "DESCENDING", "TOUCHDOWN", "DONE"}))
        << join(seq);
    EXPECT_FALSE(contains(seq, {"HOLD"})) << join(seq);
    ASSERT_TRUE(world.contact_);
    EXPECT_LT(world.contact_error_.norm(), 0.05)
        << "contact error " << world.contact_error_.transpose();
    EXPECT_FALSE(world.disarm_times.empty());
    EXPECT_FALSE(world.armed());
    // A stray start on the landed, disarmed vehicle: refused, nothing requested.
    const size_t set_modes = world.set_mode_times.size(), arms = world.arm_times.size();
    std::string message;
    EXPECT_FALSE(world.callStart(&message));
    EXPECT_NE(message.find("DONE"), std::string::npos) << message;
    run(world, 1.5, [] { return false; });
    EXPECT_EQ(world.state(), "DONE");
    EXPECT_EQ(world.set_mode_times.size(), set_modes);
    EXPECT_EQ(world.arm_times.size(), arms);
    EXPECT_FALSE(world.armed());
    std::printf("nominal landing: contact error %.4f m at %.2f s\n", world.contact_error_.norm(),
                world.contact_time_ - world.started_at);
  } else if (which == "camera_cut") {
    // Cut the camera for 1.5 s in the middle of the descent, well above h_touch.
    run(world, 30.0, [&] { return world.state() == "DESCENDING" && world.height() < 1.2; });
    ASSERT_EQ(world.state(), "DESCENDING");
    world.camera_cut = true;
    run(world, 1.5, [] { return false; });
    world.camera_cut = false;
    run(world, 40.0, [&] { return world.state() == "DONE" || world.state() == "HOLD"; });
    run(world, 1.0, [&] { return world.contact_; });
    const auto seq = world.sequence();
    EXPECT_TRUE(contains(
        seq, {"DESCENDING", "UWB_GUIDANCE", "TRACKING", "DESCENDING", "TOUCHDOWN", "DONE"}))
        << join(seq);
    bool saw_tag_lost = false;
    for (const auto& s : world.statuses) {
      if (s.state == "UWB_GUIDANCE" && s.reason == "tag_lost_high" && s.retries == 1) {
        saw_tag_lost = true;
      }
    }
    EXPECT_TRUE(saw_tag_lost);
    EXPECT_TRUE(world.contact_);
  } else if (which == "uwb_cut") {
    // Cut the vehicle's UWB while it is guided by it: HOLD, zero horizontal speed.
    run(world, 20.0, [&] { return world.state() == "UWB_GUIDANCE"; });
    run(world, 0.3, [] { return false; });
    ASSERT_EQ(world.state(), "UWB_GUIDANCE");
    world.uwb_cut = true;
    run(world, 5.0, [&] { return world.state() == "HOLD"; });
    ASSERT_EQ(world.state(), "HOLD");
    EXPECT_EQ(world.statuses.back().reason, "uwb_stale");
    run(world, 1.5, [] { return false; });
    EXPECT_LT(world.cmd_.head<2>().norm(), 1e-9);
    EXPECT_EQ(world.state(), "HOLD");
  } else if (which == "offboard_lost") {
    // The pilot takes over while the vehicle tracks the pad.
    run(world, 30.0, [&] { return world.state() == "TRACKING"; });
    ASSERT_EQ(world.state(), "TRACKING");
    run(world, 0.5, [] { return false; });
    world.pilotSwitchesMode("POSCTL");
    run(world, 2.0, [&] { return world.state() == "HOLD"; });
    ASSERT_EQ(world.state(), "HOLD");
    EXPECT_EQ(world.statuses.back().reason, "offboard_lost");
    run(world, 3.0, [] { return false; });  // and it must not take the vehicle back
    for (double t : world.set_mode_times) EXPECT_LT(t, world.pilot_switch_time_);
    EXPECT_EQ(world.state(), "HOLD");
    EXPECT_LT(world.cmd_.head<2>().norm(), 1e-9);
  } else {
    FAIL() << "unknown ~scenario " << which;
  }
  expectCommonInvariants(world);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_landing_fsm");
  return RUN_ALL_TESTS();
}
