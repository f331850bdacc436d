// The simulator's ROS layer (landing_sim_node runs it): thin over landing_sim_core. Owns /clock,
// speaks mavros' topics and services, publishes the rendered camera (stamped at capture, delivered
// latency_s later), UWB ranges, tf, ground truth, rviz markers and the landing result. Lockstep
// protocol and time conventions: docs/integration.md.
#include "landing_sim/ros/sim_node.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <image_transport/image_transport.h>
#include <landing_msgs/LandingResult.h>
#include <landing_msgs/TagDetectionArray.h>
#include <landing_msgs/UwbRangeArray.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/ExtendedState.h>
#include <mavros_msgs/SetMode.h>
#include <mavros_msgs/State.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "landing_common/ros/camera_info.h"
#include "landing_sim/camera_sensor.h"
#include "landing_sim/ros/sim_node_params.h"
#include "landing_sim/simulation.h"

namespace landing_sim {
namespace {

// tf2_eigen has no Vector3 overload that returns its message.
geometry_msgs::Vector3 toVector(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  return tf2::toMsg(v, m);
}

geometry_msgs::TransformStamped transform(const ros::Time& stamp, const std::string& parent,
                                          const std::string& child, const Eigen::Vector3d& t,
                                          const Eigen::Quaterniond& q) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation = toVector(t);
  m.transform.rotation = tf2::toMsg(q);
  return m;
}

geometry_msgs::TransformStamped transform(const ros::Time& stamp, const std::string& parent,
                                          const std::string& child, const vpHomogeneousMatrix& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  }
  return transform(stamp, parent, child, Eigen::Vector3d(m[0][3], m[1][3], m[2][3]),
                   Eigen::Quaterniond(r));
}

// Fires at multiples of 1 / rate of simulated time.
class RateGate {
 public:
  explicit RateGate(double rate_hz) : period_(1.0 / rate_hz) {}
  bool due(double t) {
    if (t + 1e-9 < next_) return false;
    next_ = (std::floor((t + 1e-9) / period_) + 1.0) * period_;
    return true;
  }

 private:
  double period_;
  double next_ = 0.0;
};

class SimNode {
 public:
  ~SimNode() {
    for (std::thread& t : operator_calls_) t.join();
  }
  SimNode(ros::NodeHandle& nh, const SimNodeParams& params, const Scenario& scenario)
      : nh_(nh),
        scenario_(scenario),
        physics_rate_hz_(params.physics_rate_hz),
        sim_(scenario, physics_rate_hz_),
        camera_(scenario, sim_.faults()),
        it_(nh) {
    real_time_factor_ = params.real_time_factor;
    lockstep_ = params.lockstep;
    publish_clock_ = params.publish_clock;
    if (!publish_clock_ && lockstep_) {
      ROS_INFO("~publish_clock is false: following /clock, so lockstep is off");
      lockstep_ = false;
    }
    lockstep_timeout_s_ = params.lockstep_timeout_s;
    control_rate_hz_ = params.control_rate_hz;
    exit_on_result_ = params.exit_on_result;
    wait_for_stack_s_ = params.wait_for_stack_s;
    linger_s_ = params.linger_s;
    clock_start_s_ = params.clock_start_s;
    imu_gate_ = RateGate(params.imu_rate_hz);
    telemetry_gate_ = RateGate(params.telemetry_rate_hz);
    marker_gate_ = RateGate(params.marker_rate_hz);

    if (publish_clock_) {
      clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);  // global by definition
    }
    state_pub_ = nh_.advertise<mavros_msgs::State>("mavros/state", 10, true);
    extended_pub_ = nh_.advertise<mavros_msgs::ExtendedState>("mavros/extended_state", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("mavros/imu/data", 50);
    pose_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("mavros/local_position/pose", 20);
    velocity_pub_ =
        nh_.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 20);
    range_pub_ = nh_.advertise<sensor_msgs::Range>("mavros/distance_sensor/rangefinder", 20);
    uwb_pub_ = nh_.advertise<landing_msgs::UwbRangeArray>("uwb/ranges", 20);
    pad_uwb_pub_ = nh_.advertise<landing_msgs::UwbRangeArray>("pad/uwb/ranges", 20);
    marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("sim/markers", 2);
    result_pub_ = nh_.advertise<landing_msgs::LandingResult>("sim/landing_result", 1, true);
    camera_pub_ = it_.advertiseCamera("camera/image_raw", 5);
    // The camera publisher counts max(image, camera_info) subscribers: a recorder that has
    // the images but not yet camera_info passes that count, and its bag then lacks
    // camera_info for the first seconds (a replay of it detects tags without a pose; seen
    // 2026-12-20: 28 of 66 infos). Handles on the same two topics count each one; they
    // share the camera publisher's publications and never publish.
    image_count_pub_ = nh_.advertise<sensor_msgs::Image>(camera_pub_.getTopic(), 5);
    info_count_pub_ = nh_.advertise<sensor_msgs::CameraInfo>(camera_pub_.getInfoTopic(), 5);
    setpoint_sub_ = nh_.subscribe("mavros/setpoint_velocity/cmd_vel", 20, &SimNode::onSetpoint,
                                  this, ros::TransportHints().tcpNoDelay());
    detections_sub_ = nh_.subscribe("tag_servo/detections", 20, &SimNode::onDetections, this,
                                    ros::TransportHints().tcpNoDelay());
    arming_srv_ = nh_.advertiseService("mavros/cmd/arming", &SimNode::onArming, this);
    mode_srv_ = nh_.advertiseService("mavros/set_mode", &SimNode::onSetMode, this);
    setSubscriberWaits(params.wait_for_subscribers);
    publishStaticTransforms();
    diagnostics_.setHardwareID("landing_sim");
    diagnostics_.add("simulator", this, &SimNode::diagnose);
  }

  int run() {
    waitForStack();
    while (ros::ok() && !sim_.finished()) {
      ros::getGlobalCallbackQueue()->callAvailable();
      if (!publish_clock_ && !waitForClock(sim_.time() + sim_.dt())) break;
      sim_.step();
      const double t = sim_.time();
      publishClock(t);
      logAutopilotEvents();
      callOperatorServices();
      // Telemetry (IMU) first: a frame captured now with no latency must not reach
      // tag_servo before the attitude it is rotated with.
      publishTelemetry(t);
      publishSensors(t);
      waitForDetections();
      waitForControl(t);
      diagnostics_.update();
      pace(t);
    }
    if (!ros::ok()) return 0;
    publishResult();
    linger();
    return 0;
  }

 private:
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    const double wall = (ros::WallTime::now() - run_start_).toSec();
    const double rtf = wall > 0.0 ? sim_.time() / wall : 0.0;
    const int new_timeouts = lockstep_timeouts_ - reported_timeouts_;
    reported_timeouts_ = lockstep_timeouts_;
    if (new_timeouts > 0) {
      stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                    "%d lockstep timeout(s) since the last report", new_timeouts);
    } else if (real_time_factor_ > 0.0 && rtf < 0.8 * real_time_factor_) {
      stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                    "running at %.2fx, below the requested %.2fx", rtf, real_time_factor_);
    } else {
      stat.summary(diagnostic_updater::DiagnosticStatusWrapper::OK,
                   sim_.finished() ? "trial finished" : "running");
    }
    stat.add("sim time (s)", sim_.time());
    stat.add("real time factor (measured)", rtf);
    stat.add("lockstep timeouts", lockstep_timeouts_);
    stat.add("frames delivered", frames_delivered_);
    stat.add("mode", sim_.autopilot().mode());
    stat.add("armed", sim_.autopilot().armed());
  }

  // Sleeps to keep the real-time factor. As fast as possible means lockstep, which
  // only engages with the first setpoint; until then the simulation runs at real
  // time, so that a starting stack's first setpoints (and its OFFBOARD handshake)
  // are not minutes of simulated time late.
  void pace(double t) {
    if (!publish_clock_) return;  // the foreign clock paces a follower
    double rtf = real_time_factor_;
    if (rtf == 0.0 && lockstep_ && last_setpoint_stamp_.isZero()) rtf = 1.0;
    if (rtf != pace_rtf_) {
      pace_rtf_ = rtf;
      pace_wall_ = ros::WallTime::now();
      pace_sim_ = t;
    }
    if (rtf <= 0.0) return;
    const ros::WallTime target = pace_wall_ + ros::WallDuration((t - pace_sim_) / rtf);
    const ros::WallDuration ahead = target - ros::WallTime::now();
    if (ahead > ros::WallDuration(0)) ahead.sleep();
  }

  // ~wait_for_subscribers maps some of our topics to the number of subscribers to
  // wait for (e.g. a rosbag recorder on top of the stack): in lockstep a whole trial can
  // be over before a late recorder has connected, and its bag would miss the start.
  void setSubscriberWaits(const std::map<std::string, int>& waits) {
    const std::map<std::string, std::function<std::uint32_t()>> counts = {
        {"camera/image_raw",  // the image and its camera_info, each
         [this] {
           return std::min(image_count_pub_.getNumSubscribers(),
                           info_count_pub_.getNumSubscribers());
         }},
        {"sim/landing_result", [this] { return result_pub_.getNumSubscribers(); }},
        {"mavros/state", [this] { return state_pub_.getNumSubscribers(); }},
        {"uwb/ranges", [this] { return uwb_pub_.getNumSubscribers(); }},
        {"pad/uwb/ranges", [this] { return pad_uwb_pub_.getNumSubscribers(); }},
    };
    for (const auto& [topic, wanted] : waits) {  // names checked by loadSimNodeParams
      subscriber_waits_.push_back({topic, static_cast<std::uint32_t>(wanted), counts.at(topic)});
    }
  }

  // The first awaited topic that still lacks subscribers, or nullptr.
  const char* missingSubscribers() const {
    for (const auto& w : subscriber_waits_)
      if (w.count() < w.wanted) return w.topic.c_str();
    return nullptr;
  }

  // Holds the clock at the start until a setpoint publisher (the stack) appears and the
  // ~wait_for_subscribers are connected, so that start-up time is not flown as hover
  // time and recorders see the whole trial; gives up after wait_for_stack_s.
  void waitForStack() {
    const ros::WallTime start = ros::WallTime::now();
    if (!publish_clock_) startOnForeignClock();
    publishState(stamp(0.0));
    while (ros::ok() && (setpoint_sub_.getNumPublishers() == 0 || missingSubscribers())) {
      if ((ros::WallTime::now() - start).toSec() >= wait_for_stack_s_) {
        if (setpoint_sub_.getNumPublishers() == 0)
          ROS_WARN("no publisher on mavros/setpoint_velocity/cmd_vel after %.0f s; starting anyway",
                   wait_for_stack_s_);
        else
          ROS_WARN(
              "%s has fewer subscribers than ~wait_for_subscribers asks after %.0f s; "
              "starting anyway",
              missingSubscribers(), wait_for_stack_s_);
        break;
      }
      publishClock(0.0);
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    }
    publishClock(0.0);
    if (!publish_clock_) startOnForeignClock();  // the clock ran on while we waited
    run_start_ = ros::WallTime::now();
  }

  // A second simulator on the same roscore (another vehicle) cannot own /clock: it
  // follows the first one's, and its simulated t = 0 is the ROS time it starts at.
  void startOnForeignClock() {
    while (ros::ok() && ros::Time::now().isZero()) {
      ROS_INFO_THROTTLE(5.0, "~publish_clock is false: waiting for /clock");
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    }
    clock_start_s_ = ros::Time::now().toSec();
  }

  // Steps only once the foreign clock has reached the next step; false on shutdown.
  bool waitForClock(double t_next) {
    while (ros::ok() && ros::Time::now() < stamp(t_next)) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
    }
    return ros::ok();
  }

  ros::Time stamp(double t) const { return ros::Time(clock_start_s_ + t); }

  void publishClock(double t) {
    if (!publish_clock_) return;
    rosgraph_msgs::Clock c;
    c.clock = stamp(t);
    clock_pub_.publish(c);
  }

  // operator_abort / operator_start faults: the operator's call of the stack's service,
  // on a thread of its own so that the simulation loop (and lockstep) never waits on it.
  void callOperatorServices() {
    for (FaultKind k : sim_.takeOperatorCommands()) {
      const std::string name =
          k == FaultKind::kOperatorAbort ? "landing_fsm/abort" : "landing_fsm/start";
      ROS_INFO("fault %s: calling %s at t=%.2f s", faultKindName(k), name.c_str(), sim_.time());
      const std::string resolved = nh_.resolveName(name);
      operator_calls_.emplace_back([resolved] {
        std_srvs::Trigger call;
        if (!ros::service::waitForService(resolved, ros::Duration(2.0))) {  // bounded
          ROS_WARN("operator call: %s is not advertised", resolved.c_str());
        } else if (ros::service::call(resolved, call)) {
          ROS_INFO("operator call %s: %s (%s)", resolved.c_str(),
                   call.response.success ? "accepted" : "refused", call.response.message.c_str());
        } else {
          ROS_WARN("operator call %s failed", resolved.c_str());
        }
      });
    }
  }

  void logAutopilotEvents() {
    for (const AutopilotEvent& e : sim_.takeAutopilotEvents()) {
      ROS_INFO_STREAM("autopilot: " << e.text << " at t=" << e.time << " s");
      state_changed_ = true;
    }
  }

  void onSetpoint(const geometry_msgs::TwistStamped::ConstPtr& msg) {
    const Eigen::Vector3d v(msg->twist.linear.x, msg->twist.linear.y, msg->twist.linear.z);
    if (!v.allFinite() || !std::isfinite(msg->twist.angular.z)) {
      ROS_WARN_THROTTLE(1.0, "ignoring a non-finite velocity setpoint");
      return;
    }
    sim_.onSetpoint(v, msg->twist.angular.z);
    ROS_DEBUG_NAMED("lockstep", "setpoint stamped %.3f received at t=%.3f",
                    msg->header.stamp.toSec(), sim_.time());
    last_setpoint_stamp_ = std::max(last_setpoint_stamp_, msg->header.stamp);
    control_lockstep_active_ = true;
  }

  void onDetections(const landing_msgs::TagDetectionArray::ConstPtr& msg) {
    last_detection_stamp_ = std::max(last_detection_stamp_, msg->header.stamp);
    detection_lockstep_active_ = true;
  }

  bool onArming(mavros_msgs::CommandBool::Request& req, mavros_msgs::CommandBool::Response& res) {
    std::string why;
    res.success = sim_.requestArming(req.value, &why);
    res.result = res.success ? 0 : 4;  // MAV_RESULT_ACCEPTED / MAV_RESULT_FAILED
    if (!why.empty()) ROS_WARN_STREAM("arming request: " << why);
    logAutopilotEvents();
    return true;
  }

  bool onSetMode(mavros_msgs::SetMode::Request& req, mavros_msgs::SetMode::Response& res) {
    std::string why;
    res.mode_sent = sim_.requestMode(req.custom_mode, &why);
    if (!why.empty()) ROS_WARN_STREAM("set_mode " << req.custom_mode << ": " << why);
    logAutopilotEvents();
    return true;
  }

  // Waits (wall clock) for `done`, serving callbacks; false on timeout.
  template <typename Done>
  bool waitFor(Done done) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(lockstep_timeout_s_);
    while (ros::ok() && !done()) {
      if (ros::WallTime::now() > deadline) return false;
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
    }
    return true;
  }

  // Lockstep (b) of docs/integration.md, relaxed so that the phase of the stack's
  // timer does not matter: at tick k / control_rate_hz, wait for a setpoint stamped
  // at or after the previous tick. A timer of that rate fires exactly once in that window
  // once the clock has reached the tick, so this never waits on a clock that the
  // simulator itself is holding back; a stamp >= tick (the documented rule) passes too.
  void waitForControl(double t) {
    if (!lockstep_ || !control_lockstep_active_) return;
    const double period = 1.0 / control_rate_hz_;
    if (t + 1e-9 < next_control_tick_) return;
    const ros::Time window_start = stamp(std::max(0.0, next_control_tick_ - period));
    const ros::Time tick = stamp(next_control_tick_);
    next_control_tick_ = (std::floor((t + 1e-9) / period) + 1.0) * period;
    if (!waitFor([&] { return last_setpoint_stamp_ >= window_start; })) {
      ROS_WARN_THROTTLE(5.0,
                        "lockstep: at control tick %.3f, no setpoint stamped >= %.3f (the "
                        "previous tick) within %.2f s; not waiting for setpoints until the next "
                        "one arrives",
                        tick.toSec(), window_start.toSec(), lockstep_timeout_s_);
      control_lockstep_active_ = false;
      ++lockstep_timeouts_;
    }
  }

  void publishSensors(double t) {
    if (auto epoch = sim_.takeUwbEpoch()) {
      uwb_pub_.publish(uwbMessage(epoch->time, epoch->vehicle_tag, "uwb_tag"));
      pad_uwb_pub_.publish(uwbMessage(epoch->time, epoch->pad_tag, "pad_uwb_tag"));
    }
    if (auto r = sim_.takeRangefinder()) publishRange(*r);
    if (auto capture = sim_.takeCameraCapture()) camera_.capture(*capture);
    for (const CameraFrame& f : camera_.popDue(t)) publishFrame(f);
  }

  landing_msgs::UwbRangeArray uwbMessage(double t, const std::vector<UwbRangeSample>& samples,
                                         const std::string& frame) const {
    landing_msgs::UwbRangeArray m;
    m.header.stamp = stamp(t);
    m.header.frame_id = frame;
    for (const UwbRangeSample& s : samples) {
      landing_msgs::UwbRange r;
      r.anchor_id = anchorId(s.anchor);
      r.range = s.range;
      r.range_std = scenario_.uwb.range_std;
      r.quality = std::numeric_limits<float>::quiet_NaN();
      m.ranges.push_back(r);
    }
    return m;
  }

  void publishRange(const RangefinderReading& r) {
    sensor_msgs::Range m;
    m.header.stamp = stamp(r.time);
    m.header.frame_id = "rangefinder";
    m.radiation_type = sensor_msgs::Range::INFRARED;
    m.field_of_view = 0.05;
    m.min_range = scenario_.autopilot.rangefinder_min;
    m.max_range = scenario_.autopilot.rangefinder_max;
    m.range = r.range ? *r.range : std::numeric_limits<float>::infinity();  // REP 117: no return
    range_pub_.publish(m);
  }

  void publishFrame(const CameraFrame& f) {
    const ros::Time capture = stamp(f.capture_time);
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = capture;
    img->header.frame_id = "camera_optical_frame";
    img->height = f.image.getHeight();
    img->width = f.image.getWidth();
    img->encoding = "mono8";
    img->step = img->width;
    img->data.assign(f.image.bitmap, f.image.bitmap + f.image.getSize());
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo(cameraInfo()));
    info->header = img->header;
    corrupt(f.capture_time, img.get(), info.get());
    camera_pub_.publish(img, info);
    ++frames_delivered_;
    if (lockstep_ && detection_lockstep_active_ && camera_pub_.getNumSubscribers() > 0 &&
        detections_sub_.getNumPublishers() > 0) {
      awaited_detection_ = std::max(awaited_detection_, capture);
    }
  }

  // Lockstep (a) of docs/integration.md: the clock does not move on until tag_servo has
  // answered the newest frame. tag_servo only processes a frame once an IMU sample at or
  // after its capture has reached it (the attitude is interpolated, never held), so the
  // wait starts once that sample is published: with a latency shorter than the IMU
  // period it is published after the frame.
  void waitForDetections() {
    if (awaited_detection_.isZero() || last_imu_stamp_ < awaited_detection_) return;
    const ros::Time capture = awaited_detection_;
    awaited_detection_ = ros::Time();
    if (!detection_lockstep_active_) return;
    if (!waitFor([&] { return last_detection_stamp_ >= capture; })) {
      ROS_WARN_THROTTLE(5.0,
                        "lockstep: no tag_servo/detections for the image stamped %.3f within "
                        "%.2f s; not waiting for detections until the next one arrives",
                        capture.toSec(), lockstep_timeout_s_);
      detection_lockstep_active_ = false;
      ++lockstep_timeouts_;
    }
  }

  // camera_info_corrupt / image_corrupt faults: what a broken driver or a wrong
  // calibration file delivers.
  void corrupt(double capture_time, sensor_msgs::Image* img, sensor_msgs::CameraInfo* info) const {
    const std::string info_mode = sim_.faults().cameraInfoCorruption(capture_time);
    if (info_mode == "zero_focal") {
      info->K[0] = info->K[4] = 0.0;
      info->P[0] = info->P[5] = 0.0;
    } else if (info_mode == "nan_k") {
      info->K[2] = std::numeric_limits<double>::quiet_NaN();
      info->K[4] = std::numeric_limits<double>::quiet_NaN();
    }
    const std::string image_mode = sim_.faults().imageCorruption(capture_time);
    if (image_mode == "wrong_encoding") {
      img->encoding = "16UC1";  // a depth-camera encoding: same bytes, half the pixels
      img->width /= 2;
      img->step = img->width * 2;
      img->data.resize(img->step * img->height);
    } else if (image_mode == "wrong_size") {
      img->width /= 2;  // camera_info keeps the calibrated size
      img->height /= 2;
      img->step = img->width;
      img->data.resize(img->step * img->height);
    }
  }

  sensor_msgs::CameraInfo cameraInfo() const {
    return landing_common::toCameraInfo(camera_.model().calibrated());
  }

  void publishTelemetry(double t) {
    const ros::Time now = stamp(t);
    const VehicleState& v = sim_.vehicle();
    const Eigen::Quaterniond q = v.orientation();
    if (imu_gate_.due(t)) {
      sensor_msgs::Imu imu;
      imu.header.stamp = now;
      imu.header.frame_id = "base_link";
      imu.orientation = tf2::toMsg(q);
      imu.angular_velocity = toVector(v.angular_velocity);
      imu.linear_acceleration = toVector(v.specificForce());
      for (int i : {0, 4, 8}) {
        imu.orientation_covariance[i] = 1e-6;
        imu.angular_velocity_covariance[i] = 1e-6;
        imu.linear_acceleration_covariance[i] = 1e-4;
      }
      imu_pub_.publish(imu);
      last_imu_stamp_ = now;
    }
    if (telemetry_gate_.due(t)) {
      geometry_msgs::PoseStamped pose;
      pose.header.stamp = now;
      pose.header.frame_id = "map";
      pose.pose.position = tf2::toMsg(sim_.estimator().position());
      pose.pose.orientation = tf2::toMsg(q);
      pose_pub_.publish(pose);
      geometry_msgs::TwistStamped vel;
      vel.header = pose.header;
      vel.twist.linear = toVector(sim_.estimator().velocity());
      vel.twist.angular = toVector(q * v.angular_velocity);
      velocity_pub_.publish(vel);
      const PadState& pad = sim_.pad();
      tf_.sendTransform(
          {transform(now, "map", "base_link", sim_.estimator().position(), q),
           transform(now, "world", "base_link_gt", v.position, q),
           transform(now, "world", "pad_gt", pad.position,
                     Eigen::Quaterniond(Eigen::AngleAxisd(pad.yaw, Eigen::Vector3d::UnitZ())))});
      ++telemetry_count_;
      if (state_changed_ || telemetry_count_ % 3 == 0) publishState(now);  // 10 Hz + on change
    }
    if (marker_gate_.due(t)) publishMarkers(now);
  }

  void publishState(const ros::Time& now) {
    state_changed_ = false;
    mavros_msgs::State s;
    s.header.stamp = now;
    s.connected = true;
    s.armed = sim_.autopilot().armed();
    s.guided = sim_.autopilot().mode() == "OFFBOARD";
    s.manual_input = false;
    s.mode = sim_.autopilot().mode();
    s.system_status = s.armed ? 4 : 3;  // MAV_STATE_ACTIVE / MAV_STATE_STANDBY
    state_pub_.publish(s);
    mavros_msgs::ExtendedState e;
    e.header.stamp = now;
    e.vtol_state = mavros_msgs::ExtendedState::VTOL_STATE_MC;
    e.landed_state = sim_.landed() ? mavros_msgs::ExtendedState::LANDED_STATE_ON_GROUND
                                   : mavros_msgs::ExtendedState::LANDED_STATE_IN_AIR;
    extended_pub_.publish(e);
  }

  void publishStaticTransforms() {
    const ros::Time t0 = stamp(0.0);
    const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
    static_tf_.sendTransform(
        {transform(t0, "world", "uwb", Eigen::Vector3d::Zero(), id),
         transform(t0, "world", "map", scenario_.vehicle.start, id),
         transform(t0, "base_link", "camera_link", camera_.model().baseToCameraLink()),
         transform(t0, "camera_link", "camera_optical_frame", CameraModel::cameraLinkToOptical()),
         // REP 117 ranger frame: x along the beam, here body -z.
         transform(t0, "base_link", "rangefinder", Eigen::Vector3d::Zero(),
                   Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())))});
  }

  void publishMarkers(const ros::Time& now) {
    const VehicleState& v = sim_.vehicle();
    trajectory_.push_back(tf2::toMsg(v.position));
    if (trajectory_.size() > 2000) trajectory_.pop_front();
    visualization_msgs::MarkerArray a;
    auto marker = [&](int id, int type, const std::string& ns) {
      visualization_msgs::Marker m;
      m.header.stamp = now;
      m.header.frame_id = "world";
      m.ns = ns;
      m.id = id;
      m.type = type;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.color.a = 1.0;
      return m;
    };
    const PadState& pad = sim_.pad();
    auto p = marker(0, visualization_msgs::Marker::CUBE, "pad");
    p.pose.position = tf2::toMsg(Eigen::Vector3d(pad.position - Eigen::Vector3d(0, 0, 0.01)));
    p.pose.orientation =
        tf2::toMsg(Eigen::Quaterniond(Eigen::AngleAxisd(pad.yaw, Eigen::Vector3d::UnitZ())));
    p.scale.x = p.scale.y = scenario_.platform.size;
    p.scale.z = 0.02;
    p.color.r = p.color.g = p.color.b = 0.9;
    a.markers.push_back(p);
    auto anchors = marker(1, visualization_msgs::Marker::SPHERE_LIST, "anchors");
    anchors.scale.x = anchors.scale.y = anchors.scale.z = 0.3;
    anchors.color.r = 1.0;
    anchors.color.g = 0.5;
    for (const Eigen::Vector3d& an : scenario_.uwb.anchors)
      anchors.points.push_back(tf2::toMsg(an));
    a.markers.push_back(anchors);
    auto body = marker(2, visualization_msgs::Marker::CUBE, "vehicle");
    body.pose.position = tf2::toMsg(v.position);
    body.pose.orientation = tf2::toMsg(v.orientation());
    body.scale.x = body.scale.y = 0.5;
    body.scale.z = 0.1;
    body.color.b = 1.0;
    a.markers.push_back(body);
    auto trail = marker(3, visualization_msgs::Marker::LINE_STRIP, "trajectory");
    trail.scale.x = 0.03;
    trail.color.g = 1.0;
    trail.points.assign(trajectory_.begin(), trajectory_.end());
    a.markers.push_back(trail);
    marker_pub_.publish(a);
  }

  void publishResult() {
    const LandingOutcome& o = sim_.outcome();
    landing_msgs::LandingResult r;
    r.header.stamp = stamp(o.end_time);
    r.header.frame_id = "pad_gt";
    r.success = o.success;
    r.reason = o.reason;
    r.error_x = o.error_x;
    r.error_y = o.error_y;
    r.touchdown_speed = o.touchdown_speed;
    r.flight_time = o.flight_time;
    r.disarm_height = o.disarm_height;
    r.setpoint_timeouts = sim_.autopilot().setpointTimeouts();
    r.offboard_requests_after_takeover = sim_.autopilot().offboardRequestsAfterTakeover();
    result_pub_.publish(r);
    ROS_INFO("landing result: %s (%s), error (%.3f, %.3f) m, touchdown %.2f m/s, flight %.1f s",
             o.success ? "success" : "failure", o.reason.c_str(), o.error_x, o.error_y,
             o.touchdown_speed, o.flight_time);
  }

  // Keeps the clock (and state) going for linger_s of wall time so that the
  // latched result reaches everyone, then shuts down if asked to.
  void linger() {
    const ros::WallTime start = ros::WallTime::now();
    const double t0 = sim_.time();
    ros::WallRate rate(100.0);
    while (ros::ok()) {
      const double elapsed = (ros::WallTime::now() - start).toSec();
      if (exit_on_result_ && elapsed >= linger_s_) break;
      const double t = publish_clock_ ? t0 + elapsed : ros::Time::now().toSec() - clock_start_s_;
      publishClock(t);
      if (static_cast<int>(elapsed * 100) % 10 == 0) publishState(stamp(t));
      ros::getGlobalCallbackQueue()->callAvailable();
      rate.sleep();
    }
    ros::shutdown();
  }

  ros::NodeHandle nh_;
  Scenario scenario_;
  double physics_rate_hz_;
  Simulation sim_;
  CameraSensor camera_;
  image_transport::ImageTransport it_;
  double real_time_factor_ = 0.0;
  bool lockstep_ = true;
  bool publish_clock_ = true;
  double lockstep_timeout_s_ = 0.5;
  double control_rate_hz_ = 30.0;
  bool exit_on_result_ = true;
  double linger_s_ = 2.0;
  double wait_for_stack_s_ = 30.0;
  double clock_start_s_ = 100.0;
  struct SubscriberWait {
    std::string topic;
    std::uint32_t wanted;
    std::function<std::uint32_t()> count;
  };
  std::vector<SubscriberWait> subscriber_waits_;
  RateGate imu_gate_{100.0}, telemetry_gate_{30.0}, marker_gate_{5.0};
  ros::Publisher clock_pub_, state_pub_, extended_pub_, imu_pub_, pose_pub_, velocity_pub_,
      range_pub_, uwb_pub_, pad_uwb_pub_, marker_pub_, result_pub_;
  image_transport::CameraPublisher camera_pub_;
  ros::Publisher image_count_pub_, info_count_pub_;  // subscriber counts only
  ros::Subscriber setpoint_sub_, detections_sub_;
  ros::ServiceServer arming_srv_, mode_srv_;
  std::vector<std::thread> operator_calls_;  // joined at exit
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Time last_setpoint_stamp_, last_detection_stamp_;
  ros::Time last_imu_stamp_;     // of the newest published IMU sample
  ros::Time awaited_detection_;  // capture stamp of a frame whose answer is awaited; 0 = none
  double pace_rtf_ = -1.0, pace_sim_ = 0.0;
  ros::WallTime pace_wall_;
  bool control_lockstep_active_ = false;  // a setpoint has arrived since the last timeout
  bool detection_lockstep_active_ = true;
  double next_control_tick_ = 0.0;
  bool state_changed_ = true;
  long telemetry_count_ = 0;
  std::deque<geometry_msgs::Point> trajectory_;
  diagnostic_updater::Updater diagnostics_;
  ros::WallTime run_start_;
  int lockstep_timeouts_ = 0, reported_timeouts_ = 0, frames_delivered_ = 0;
};

}  // namespace
}  // namespace landing_sim

namespace landing_sim {

int runSimNode(ros::NodeHandle nh, const ros::NodeHandle& pnh) {
  std::string path;
  if (!pnh.getParam("scenario", path)) {
    ROS_FATAL("~scenario (path of a scenario YAML file) is required");
    return 1;
  }
  try {
    Scenario scenario = loadScenario(path);
    const SimNodeParams params = loadSimNodeParams(pnh, scenario);
    if (params.seed >= 0) scenario.seed = static_cast<std::uint64_t>(params.seed);
    ROS_INFO("landing_sim: scenario %s, seed %llu", path.c_str(),
             static_cast<unsigned long long>(scenario.seed));
    SimNode node(nh, params, scenario);
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("landing_sim: %s", e.what());
    return 1;
  }
}

}  // namespace landing_sim
