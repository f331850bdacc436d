// ROS layer of the landing state machine: collects the inputs, runs
// LandingStateMachine from a timer (and on every new target), streams the velocity
// setpoint, publishes the status, and performs the mavros requests it asks for.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <landing_msgs/BoardVisibility.h>
#include <landing_msgs/LandingTarget.h>
#include <mavros_msgs/State.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <std_srvs/Trigger.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "landing_fsm/LandingFsmConfig.h"
#include "landing_fsm/log_limiter.h"
#include "landing_fsm/ros/instance_slot.h"
#include "landing_fsm/ros/ros_params.h"
#include "landing_fsm/ros/service_worker.h"
#include "landing_fsm/state_machine.h"

namespace landing_fsm {

class LandingFsmNodelet : public nodelet::Nodelet {
 public:
  ~LandingFsmNodelet() override;

 private:
  void onInit() override;

  void onTarget(const landing_msgs::LandingTarget::ConstPtr& msg);
  void onState(const mavros_msgs::State::ConstPtr& msg);
  void onPose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onVelocity(const geometry_msgs::TwistStamped::ConstPtr& msg);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onBoardVisibility(const landing_msgs::BoardVisibility::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  bool onStart(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onAbort(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void onReconfigure(LandingFsmConfig& config, uint32_t level);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  // Runs the state machine once and publishes; callers hold mutex_.
  void tick(const ros::Time& now);
  void requestMode(const std::string& mode);  // mavros/set_mode, on the service worker
  void requestArming(bool arm);
  // Message stamp as seconds: zero -> receive time; older than the previous one
  // of the same input -> rejected (false). Counts and warns (throttled) on rejection.
  bool acceptStamp(const std::string& input, const ros::Time& stamp, double previous, bool received,
                   double* seconds);
  // Counts a dropped message of `input`; `kind` groups the reasons for the log
  // limiter ("frame", "non-finite", ...), `why` is the text.
  void reject(const std::string& input, const std::string& kind, const std::string& why);
  // Everything logged per message, per service call or per request goes through
  // here: the first message of each `kind` is logged, then at most one every
  // kLogPeriodS (ROS time), with the count of those held back; all are counted in
  // the diagnostics. Thread-safe (the service worker logs too).
  void logLimited(ros::console::levels::Level level, const std::string& kind,
                  const std::string& text);

  // First, so destroyed last: a restart's onInit waits until this instance, its
  // services and its threads are gone (see instance_slot.h).
  InstanceSlot slot_;
  std::mutex mutex_;
  Params params_;
  NodeOptions options_;
  std::string params_error_;  // non-empty: bad parameters, the landing cannot start
  LandingStateMachine machine_;
  Inputs inputs_;
  Output last_output_;
  double logged_lead_ = -1.0;  // s, the lead last logged
  bool auto_start_pending_ = false;
  ros::Time last_target_receipt_, last_uwb_receipt_;
  std::map<std::string, unsigned> rejected_;
  // s (ROS time) between two log lines of one kind.
  static constexpr double kLogPeriodS = 2.0;
  LogLimiter logs_{kLogPeriodS};

  ros::Publisher cmd_pub_, status_pub_;
  ros::Subscriber target_sub_, state_sub_, pose_sub_, velocity_sub_, imu_sub_, board_sub_;
  ros::ServiceServer start_srv_, abort_srv_;
  ros::ServiceClient set_mode_client_, arming_client_;
  ros::Timer timer_;
  std::unique_ptr<ServiceWorker> worker_;
  // Declared before the server that locks it, so that it outlives the server.
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<LandingFsmConfig>> reconfigure_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace landing_fsm
