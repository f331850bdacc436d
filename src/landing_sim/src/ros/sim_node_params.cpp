#include "landing_sim/ros/sim_node_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "landing_common/ros/param.h"

namespace landing_sim {
namespace {

namespace param = landing_common::param;

// The parameter server stores {camera/image_raw: 2} as nested maps.
void readWaits(const XmlRpc::XmlRpcValue& v, const std::string& topic,
               std::map<std::string, int>* waits) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      readWaits(it->second, topic.empty() ? it->first : topic + "/" + it->first, waits);
    }
    return;
  }
  const bool known =
      std::find_if(std::begin(kWaitableTopics), std::end(kWaitableTopics),
                   [&](const char* t) { return topic == t; }) != std::end(kWaitableTopics);
  if (!known) {
    throw std::invalid_argument(
        "~wait_for_subscribers: '" + topic +
        "' is not one of camera/image_raw, sim/landing_result, mavros/state, uwb/ranges, "
        "pad/uwb/ranges");
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt || static_cast<int>(v) < 0) {
    throw std::invalid_argument("~wait_for_subscribers/" + topic +
                                " must be a subscriber count >= 0");
  }
  (*waits)[topic] = static_cast<int>(v);
}

}  // namespace

SimNodeParams loadSimNodeParams(const ros::NodeHandle& pnh, const Scenario& scenario) {
  SimNodeParams p;
  param::read<int>(
      pnh, "seed", &p.seed, [](const int& v) { return v >= -1; }, "must be >= -1");
  // 1000x real time is beyond what any host runs the physics at; above it is a typo.
  param::read(pnh, "real_time_factor", &p.real_time_factor, param::inRange(0.0, 1000.0),
              "must be in [0, 1000] (0 = as fast as possible)");
  param::read(pnh, "physics_rate_hz", &p.physics_rate_hz, param::inRange(50.0, 5000.0),
              "must be in [50, 5000] (Hz)");
  param::read(pnh, "lockstep", &p.lockstep, param::any<bool>(), "bool");
  param::read(pnh, "lockstep_timeout_s", &p.lockstep_timeout_s, param::inRange(0.01, 60.0),
              "must be in [0.01, 60] (s)");
  param::read(pnh, "wait_for_stack_s", &p.wait_for_stack_s, param::inRange(0.0, 3600.0),
              "must be in [0, 3600] (s)");
  param::read(pnh, "publish_clock", &p.publish_clock, param::any<bool>(), "bool");
  param::read(pnh, "clock_start_s", &p.clock_start_s, param::inRange(1.0, 1e9),
              "must be in [1, 1e9] (s)");
  param::read(pnh, "exit_on_result", &p.exit_on_result, param::any<bool>(), "bool");
  param::read(pnh, "linger_s", &p.linger_s, param::inRange(0.0, 3600.0),
              "must be in [0, 3600] (s)");

  // Every rate is a whole number of physics steps at most one step apart: a rate above
  // the physics rate would silently run at the physics rate.
  std::ostringstream up_to;
  up_to << "must be in (0, ~physics_rate_hz = " << p.physics_rate_hz << "] (Hz)";
  const std::string rate_rule = up_to.str();
  const auto rate = [&](const double& v) { return v > 0.0 && v <= p.physics_rate_hz; };
  param::read<double>(pnh, "control_rate_hz", &p.control_rate_hz, rate, rate_rule.c_str());
  param::read<double>(pnh, "imu_rate_hz", &p.imu_rate_hz, rate, rate_rule.c_str());
  param::read<double>(pnh, "telemetry_rate_hz", &p.telemetry_rate_hz, rate, rate_rule.c_str());
  param::read<double>(pnh, "marker_rate_hz", &p.marker_rate_hz, rate, rate_rule.c_str());
  for (const auto& [what, hz] : {std::make_pair("camera.rate_hz", scenario.camera.rate_hz),
                                 std::make_pair("uwb.rate_hz", scenario.uwb.rate_hz)}) {
    if (hz > p.physics_rate_hz) {
      std::ostringstream s;
      s << "~physics_rate_hz = " << p.physics_rate_hz << " Hz is below the scenario's " << what
        << " = " << hz << " Hz";
      throw std::invalid_argument(s.str());
    }
  }

  XmlRpc::XmlRpcValue waits;
  if (pnh.getParam("wait_for_subscribers", waits)) {
    if (waits.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      throw std::invalid_argument("~wait_for_subscribers must be a map {topic: count}");
    }
    readWaits(waits, "", &p.wait_for_subscribers);
  }
  return p;
}

}  // namespace landing_sim
