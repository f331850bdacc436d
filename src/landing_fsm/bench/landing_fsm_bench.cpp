// landing_fsm_bench: latency from a pad_estimator/target message to the
// mavros/setpoint_velocity/cmd_vel it causes, in process (the nodelet loaded by a
// nodelet::Loader in this process, intra-process transport), median and p99.
//
// "Caused by": targets alternate between x = +0.5 m and x = -0.5 m (the FSM stays in
// TRACKING); each tick publishes cmd_vel and then landing_fsm/status with the same
// stamp, and the status' error_x shows which target that tick used. The latency of
// target k is the receipt time of the first cmd_vel, after k was published, whose
// tick used target k, minus the publish time of k.
//   run 1: control_on_target: true  (immediate control update on arrival)
//   run 2: control_on_target: false (baseline: the 30 Hz timer alone)
// Also times LandingStateMachine::update() alone. Starts its own rosmaster on a
// free port (no ROS environment needed beyond the built workspace).
//   usage: landing_fsm_bench [targets_per_run (default 400)]
#include <arpa/inet.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <landing_msgs/LandingStatus.h>
#include <landing_msgs/LandingTarget.h>
#include <mavros_msgs/State.h>
#include <netinet/in.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "landing_fsm/state_machine.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

int freePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  close(fd);
  return ntohs(addr.sin_port);
}

pid_t startMaster(int port) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string p = std::to_string(port);
    execlp("rosmaster", "rosmaster", "--core", "-p", p.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

struct Stats {
  double median = 0, p99 = 0, max = 0;
  size_t n = 0, missed = 0;
};

Stats summarise(std::vector<double> v, size_t sent) {
  Stats s;
  s.n = v.size();
  s.missed = sent - v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<size_t>(0.99 * v.size()))];
  s.max = v.back();
  return s;
}

class Run {
 public:
  Run(const std::string& name, bool control_on_target, int targets)
      : name_(name), on_target_(control_on_target), targets_(targets) {}

  Stats execute(nodelet::Loader& loader) {
    ros::NodeHandle nh;
    const std::string fsm = "/" + name_;
    ros::param::set(fsm + "/auto_start", true);
    ros::param::set(fsm + "/control_on_target", on_target_);
    ros::param::set(fsm + "/rate_hz", 30.0);
    // UWB is fresh in the targets themselves (LandingTarget.uwb_age 0): landing_fsm reads
    // UWB only through the estimate.
    ros::param::set(fsm + "/track_tolerance", 0.05);  // +-0.5 m keeps it in TRACKING

    ros::Subscriber cmd_sub = nh.subscribe<geometry_msgs::TwistStamped>(
        "mavros/setpoint_velocity/cmd_vel", 100,
        [this](const geometry_msgs::TwistStamped::ConstPtr& m) {
          const auto t = Clock::now();
          std::lock_guard<std::mutex> lock(mutex_);
          cmd_receipts_.push_back({m->header.stamp, t});
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    ros::Subscriber status_sub = nh.subscribe<landing_msgs::LandingStatus>(
        "landing_fsm/status", 100, [this](const landing_msgs::LandingStatus::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (m->state == "TRACKING") tick_sign_[m->header.stamp] = m->error_x > 0 ? 1 : -1;
        });
    ros::Publisher target_pub =
        nh.advertise<landing_msgs::LandingTarget>("pad_estimator/target", 10);
    ros::Publisher state_pub = nh.advertise<mavros_msgs::State>("mavros/state", 10);
    ros::Publisher pose_pub =
        nh.advertise<geometry_msgs::PoseStamped>("mavros/local_position/pose", 10);
    ros::Publisher vel_pub =
        nh.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 10);
    ros::Publisher uwb_pub = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("uwb/pose", 10);

    nodelet::M_string remap;
    nodelet::V_string argv;
    if (!loader.load(fsm, "landing_fsm/LandingFsmNodelet", remap, argv)) {
      std::fprintf(stderr, "cannot load landing_fsm/LandingFsmNodelet (workspace sourced?)\n");
      std::exit(1);
    }

    // Autopilot and vehicle inputs at 50 Hz from a thread of their own.
    bool stop = false;
    std::thread inputs([&] {
      while (!stop) {
        const ros::Time now = ros::Time::now();
        mavros_msgs::State s;
        s.header.stamp = now;
        s.connected = s.armed = true;
        s.mode = "OFFBOARD";
        state_pub.publish(s);
        geometry_msgs::PoseStamped pose;
        pose.header.stamp = now;
        pose.header.frame_id = "map";
        pose.pose.position.z = 2.0;
        pose.pose.orientation.w = 1.0;
        pose_pub.publish(pose);
        geometry_msgs::TwistStamped vel;
        vel.header = pose.header;
        vel_pub.publish(vel);
        geometry_msgs::PoseWithCovarianceStamped fix;
        fix.header.stamp = now;
        fix.header.frame_id = "uwb";
        fix.pose.pose.position.z = 2.0;
        fix.pose.pose.orientation.w = 1.0;
        uwb_pub.publish(fix);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });

    // Wait for TRACKING (first targets make it leave UWB_GUIDANCE).
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> jitter_us(0, 20000);
    std::vector<Clock::time_point> published;
    std::vector<int> signs;
    for (int k = -20; k < targets_; ++k) {
      const int sign = (k & 1) ? 1 : -1;
      landing_msgs::LandingTarget t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = "map";
      t.position_valid = true;
      t.visible = true;
      t.height_valid = true;
      t.height = 2.0;
      t.age = 0.0;
      t.position.x = 0.5 * sign;
      t.position.z = -2.0;
      const auto when = Clock::now();
      target_pub.publish(t);
      if (k >= 0) {
        published.push_back(when);
        signs.push_back(sign);
      }
      // 25 ms + up to 20 ms, so targets arrive at every phase of the timer.
      std::this_thread::sleep_for(std::chrono::microseconds(25000 + jitter_us(rng)));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;
    inputs.join();
    loader.unload(fsm);

    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<double> latencies;
    for (size_t k = 0; k < published.size(); ++k) {
      const auto end = k + 1 < published.size() ? published[k + 1] : Clock::time_point::max();
      for (const auto& c : cmd_receipts_) {
        if (c.second < published[k] || c.second >= end) continue;
        const auto it = tick_sign_.find(c.first);
        if (it != tick_sign_.end() && it->second == signs[k]) {
          latencies.push_back(ms(c.second - published[k]));
          break;
        }
      }
    }
    return summarise(latencies, published.size());
  }

 private:
  std::string name_;
  bool on_target_;
  int targets_;
  std::mutex mutex_;
  std::vector<std::pair<ros::Time, Clock::time_point>> cmd_receipts_;
  std::map<ros::Time, int> tick_sign_;
};

// LandingStateMachine::update() alone, in TRACKING, in microseconds.
Stats coreUpdate(landing_fsm::ControllerType controller) {
  landing_fsm::Params p;
  p.controller = controller;
  p.track_tolerance = 0.05;
  landing_fsm::LandingStateMachine machine(p);
  landing_fsm::Inputs in;
  in.autopilot = {true, 0.0, true, true, "OFFBOARD"};
  in.pose.received = in.velocity.received = true;
  in.target.received = in.target.valid = in.target.visible = in.target.height_valid = true;
  in.target.height = 2.0;
  in.target.uwb_age = 0.0;
  std::string why;
  machine.start(0.0, &why);
  std::vector<double> us;
  for (int k = 0; k < 20000; ++k) {
    in.now = k / 30.0;
    in.autopilot.stamp = in.pose.stamp = in.velocity.stamp = in.target.stamp = in.now;
    in.target.position = Eigen::Vector3d((k & 1) ? 0.5 : -0.5, 0.1, -2.0);
    const auto t0 = Clock::now();
    machine.update(in);
    us.push_back(ms(Clock::now() - t0) * 1000.0);
  }
  return summarise(us, us.size());
}

}  // namespace

int main(int argc, char** argv) {
  const int targets = argc > 1 ? std::max(20, std::atoi(argv[1])) : 400;
  const int port = freePort();
  const pid_t master = startMaster(port);
  const std::string uri = "http://127.0.0.1:" + std::to_string(port) + "/";
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  int ros_argc = 1;
  ros::init(ros_argc, argv, "landing_fsm_bench", ros::init_options::NoSigintHandler);
  for (int i = 0; i < 100 && !ros::master::check(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (!ros::master::check()) {
    std::fprintf(stderr, "rosmaster did not come up on port %d\n", port);
    kill(master, SIGTERM);
    waitpid(master, nullptr, 0);
    return 1;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();

  int status = 0;
  {
    nodelet::Loader loader;
    Run immediate("bench_fsm_on_target", true, targets);
    const Stats a = immediate.execute(loader);
    Run timer_only("bench_fsm_timer_only", false, targets);
    const Stats b = timer_only.execute(loader);
    const Stats pid = coreUpdate(landing_fsm::ControllerType::kPid);
    const Stats pbvs = coreUpdate(landing_fsm::ControllerType::kVispPbvs);

    std::printf("target_to_cmd_vel_median: %.3f ms\n", a.median);
    std::printf("target_to_cmd_vel_p99: %.3f ms\n", a.p99);
    std::printf("target_to_cmd_vel_max: %.3f ms\n", a.max);
    std::printf("target_to_cmd_vel_samples: %zu (unmatched %zu)\n", a.n, a.missed);
    std::printf("baseline_timer_only_median: %.3f ms\n", b.median);
    std::printf("baseline_timer_only_p99: %.3f ms\n", b.p99);
    std::printf("baseline_timer_only_samples: %zu (unmatched %zu)\n", b.n, b.missed);
    std::printf("core_update_pid_median: %.2f us\n", pid.median);
    std::printf("core_update_pid_p99: %.2f us\n", pid.p99);
    std::printf("core_update_visp_pbvs_median: %.2f us\n", pbvs.median);
    std::printf("core_update_visp_pbvs_p99: %.2f us\n", pbvs.p99);
    std::printf("target_p99_below_2ms: %s\n", a.n > 0 && a.p99 < 2.0 ? "yes" : "no");
    status = a.n > 0 ? 0 : 1;
  }
  spinner.stop();
  ros::shutdown();
  kill(master, SIGTERM);
  waitpid(master, nullptr, 0);
  return status;
}
