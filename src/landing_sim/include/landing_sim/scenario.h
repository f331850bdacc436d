// A simulated landing trial as described by a scenario YAML file (the schema of
// ARCHITECTURE.md plus the optional keys documented in the package README).
// Parsing is strict: an unknown key or an invalid value throws ScenarioError whose
// message names the offending key (e.g. "vehicle.tau_s: must be > 0, got -1").
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "landing_geometry/board.h"
#include "landing_sim/camera_model.h"  // CameraConfig, validated by the camera model

namespace landing_sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VehicleConfig {
  Eigen::Vector3d start{-8.0, 6.0, 4.0};  // m, world (ENU), vehicle centre
  double yaw_deg = 0.0;                   // initial heading, ENU (0 = east)
  double max_speed = 2.0;                 // m/s, setpoint limit (horizontal norm and |vz|)
  double tau_s = 0.3;                     // s, first-order lag of velocity tracking
  double max_accel = 3.0;                 // m/s^2, limit of the thrust acceleration
  double attitude_tau_s = 0.05;           // s, tilt (horizontal thrust) lags the command
  double gear_height = 0.1;               // m, vehicle centre above the contact surface
  double drag = 0.3;                      // 1/s, linear aerodynamic drag per unit mass
  double wind_reject_tau_s = 1.5;         // s, how fast the autopilot learns steady wind
  double max_touchdown_speed = 2.0;       // m/s, faster vertical contact = failed landing
};

enum class PlatformMotionKind { kStatic, kLine, kCircle, kSine };

struct PlatformConfig {
  PlatformMotionKind motion = PlatformMotionKind::kLine;
  double speed = 0.3;               // m/s along the path
  double heading_deg = 0.0;         // initial direction of travel, ENU
  double radius = 0.0;              // m, circle
  double amplitude = 0.0;           // m, sine: lateral sway
  double period_s = 0.0;            // s, sine
  double height = 0.0;              // m, pad top above ground
  Eigen::Vector2d start{0.0, 0.0};  // m, pad centre at t = 0, world
  double size = 1.0;                // m, edge of the square pad surface
};

// The contract's single tag (ARCHITECTURE.md), centred on the pad. A scenario gives either
// this or a `board:` block; Scenario::board holds the result either way.
struct TagConfig {
  std::string family = "tag36h11";
  int id = 0;          // centred on the pad
  double size = 0.38;  // m, black-square edge
};

struct UwbConfig {
  std::vector<Eigen::Vector3d> anchors{{-10, -10, 0.2}, {10, -10, 2.5}, {10, 10, 0.2},
                                       {-10, 10, 2.5},  {0, -12, 1.5},  {0, 12, 1.0}};
  double rate_hz = 10.0;
  double range_std = 0.10;  // m
  double nlos_prob = 0.0;
  double nlos_bias = 0.0;  // m
  double dropout_prob = 0.0;
};

struct WindConfig {
  Eigen::Vector2d mean{0.0, 0.0};  // m/s, ENU
  double gust_std = 0.0;           // m/s per axis
  double gust_tau_s = 2.0;         // s, correlation time of the gusts
};

// The emulated autopilot and its optical-flow-like state estimate.
struct AutopilotConfig {
  std::string start_mode = "POSCTL";
  double offboard_stream_s = 1.0;    // setpoints must stream this long before OFFBOARD
  double setpoint_timeout_s = 0.5;   // OFFBOARD left for AUTO.LOITER after this silence
  double hold_gain = 1.0;            // 1/s, position-hold P gain
  double land_speed = 0.5;           // m/s, AUTO.LAND descent
  double drift_std = 0.01;           // m/s, steady std of the horizontal velocity bias
  double drift_tau_s = 30.0;         // s, correlation time of that bias
  double velocity_noise_std = 0.02;  // m/s, white noise on the velocity estimate
  double rangefinder_std = 0.01;     // m
  double rangefinder_min = 0.05;     // m
  double rangefinder_max = 8.0;      // m
};

enum class FaultKind {
  kCameraBlackout,     // no frames delivered
  kFrozenFrames,       // frames keep coming with new stamps but the last image's pixels
  kUwbAnchorDropout,   // the listed anchors return no ranges
  kNlosBurst,          // the listed anchors (all if none listed) carry a positive bias
  kLatencySpike,       // camera latency grows by extra_latency_s
  kOffboardReject,     // the autopilot refuses OFFBOARD requests
  kCameraInfoCorrupt,  // camera_info unusable (mode: zero_focal | nan_k)
  kImageCorrupt,       // images unusable (mode: wrong_encoding | wrong_size)
  kPadUwbDropout,      // the pad's UWB tag returns no ranges
  kPilotTakeover,      // the pilot switches the autopilot to `mode` (default POSCTL) once
  kArmingReject,       // the autopilot refuses arming and disarming commands
  kPositionJump,       // the autopilot's local position estimate jumps by `offset` once (reset)
  kWindGust,           // extra wind `velocity` (m/s, ENU xy)
  kPadManeuver,        // the pad accelerates along its heading (`accel`) and turns (`yaw_rate_deg`)
  kOperatorAbort,      // the operator calls landing_fsm/abort once
  kOperatorStart,      // the operator calls landing_fsm/start once (e.g. a second time)
};

// Active on [start, start + duration_s), start = at_s, or with at_height the first time
// at or after at_s that the vehicle centre is at most at_height above the pad top (so a
// fault can hit a phase of the landing, e.g. the final descent, whatever its timing).
// One-shot kinds (pilot_takeover, position_jump, operator_*) act at the start.
struct Fault {
  FaultKind kind = FaultKind::kCameraBlackout;
  double at_s = 0.0;
  double at_height = -1.0;  // m above the pad top; < 0 = not height-triggered
  double duration_s = 0.0;
  std::vector<int> anchors;      // uwb_anchor_dropout, nlos_burst (indices into uwb.anchors)
  double bias = 0.0;             // nlos_burst, m
  double extra_latency_s = 0.0;  // latency_spike, s
  std::string mode;              // camera_info_corrupt, image_corrupt, pilot_takeover
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();    // position_jump, m (map axes)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // wind_gust, m/s
  double accel = 0.0;                                  // pad_maneuver, m/s^2 along the heading
  double yaw_rate_deg = 0.0;                           // pad_maneuver, deg/s
  bool heightTriggered() const { return at_height >= 0.0; }
  // For a time-triggered fault (FaultSchedule tracks height-triggered starts).
  bool activeAt(double t) const { return !heightTriggered() && t >= at_s && t < at_s + duration_s; }
};

struct Scenario {
  std::uint64_t seed = 1;
  double duration_s = 120.0;
  VehicleConfig vehicle;
  PlatformConfig platform;
  // The `tag:` block; with a `board:` block, the board's largest tag.
  TagConfig tag;
  // The landing board the simulator renders and the stack is given: the `board:` block in
  // landing_geometry's one schema (board.h; pad_size 0 = the platform's size), or the
  // `tag:` block's tag alone at the pad's centre.
  landing_geometry::Board board{"tag36h11", {{0, 0.38, 0.0, 0.0}}, 1.0};  // tag and platform's
  CameraConfig camera;
  UwbConfig uwb;
  WindConfig wind;
  AutopilotConfig autopilot;
  std::vector<Fault> faults;
};

// Throws ScenarioError (YAML syntax errors included) naming the key at fault.
Scenario parseScenario(const std::string& yaml_text);
Scenario loadScenario(const std::string& path);

// "A0", "A1", ... in the order of uwb.anchors (docs/integration.md).
std::string anchorId(std::size_t index);

const char* faultKindName(FaultKind kind);

}  // namespace landing_sim
