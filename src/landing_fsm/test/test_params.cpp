// The parameter ranges: one table (src/core/params.cpp) enforced by validate(), and
// quoted by the dynamic_reconfigure cfg and config/landing_fsm.yaml. Checks that
// every numeric parameter has a range, that every out-of-range value (incl. NaN and
// inf) is rejected naming the key, value, range and unit, that the cfg does not
// clamp (so the raw value reaches validate()), that cfg, yaml and Params agree on
// defaults and ranges, and the reconfigure lock's table. No ROS master needed.
#include <gtest/gtest.h>

#include <boost/any.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "landing_fsm/LandingFsmConfig.h"
#include "landing_fsm/params.h"
#include "landing_fsm/ros/ros_params.h"

namespace landing_fsm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double configValue(const LandingFsmConfig& config,
                   const LandingFsmConfig::AbstractParamDescriptionConstPtr& param) {
  boost::any value;
  param->getValue(config, value);
  if (param->type == "int") return boost::any_cast<int>(value);
  return boost::any_cast<double>(value);
}

TEST(ParamRanges, EveryRangeBelongsToAParameterAndBack) {
  std::set<std::string> keys;
  for (const ParamRange& r : paramRanges()) {
    EXPECT_TRUE(keys.insert(r.key).second) << "duplicate " << r.key;
    EXPECT_LT(r.min, r.max) << r.key;
    EXPECT_TRUE(std::isfinite(r.min) && std::isfinite(r.max)) << r.key;
    EXPECT_GT(std::string(r.why).size(), 10u) << r.key << " has no reason";
    double value = 0.0;
    // rate_hz is the ROS layer's (NodeOptions); every other range is a Params field.
    EXPECT_EQ(getParam(Params(), r.key, &value), std::string(r.key) != "rate_hz") << r.key;
  }
  // Every key dynamic_reconfigure can set has a range.
  for (const auto& param : LandingFsmConfig::__getParamDescriptions__()) {
    EXPECT_NE(findParamRange(param->name), nullptr) << param->name << " has no range";
  }
  EXPECT_EQ(findParamRange("no_such_key"), nullptr);
}

TEST(ParamRanges, TheGainBoundComesFromTheLoopLatency) {
  // A P loop with delay tau is unstable above pi / (2 tau); tau = 0.37 s (the paper).
  const double limit = M_PI / (2.0 * 0.37);
  for (const char* key : {"kp_xy", "kp_z", "uwb_kp_z", "pbvs_gain_zero", "pbvs_gain_inf"}) {
    const ParamRange* r = findParamRange(key);
    ASSERT_NE(r, nullptr) << key;
    EXPECT_LT(r->max, limit) << key;
    EXPECT_GT(r->max, 0.9 * limit) << key << ": much tighter than the physics needs";
  }
}

TEST(ParamRanges, DefaultsAreValidAndInsideTheirRanges) {
  EXPECT_EQ(validate(Params()), "");
  for (const ParamRange& r : paramRanges()) {
    double value = NodeOptions().rate_hz;
    getParam(Params(), r.key, &value);
    EXPECT_EQ(checkRange(r.key, value), "") << r.key;
  }
}

TEST(ParamRanges, BoundsAreInclusive) {
  for (const ParamRange& r : paramRanges()) {
    EXPECT_EQ(checkRange(r.key, r.min), "") << r.key;
    EXPECT_EQ(checkRange(r.key, r.max), "") << r.key;
    EXPECT_NE(checkRange(r.key, std::nextafter(r.min, -kInf)), "") << r.key;
    EXPECT_NE(checkRange(r.key, std::nextafter(r.max, kInf)), "") << r.key;
  }
}

// Every field, set out of range in every way, is rejected by validate() with a
// message that starts with its key and quotes the range and unit; the other fields
// keep their defaults.
TEST(ParamRanges, EveryOutOfRangeValueIsRejectedNamingKeyValueRangeAndUnit) {
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const ParamRange& r : paramRanges()) {
    Params p;
    double ignored = 0.0;
    if (!getParam(p, r.key, &ignored)) continue;  // rate_hz: tested through checkRange above
    for (double bad : {r.max * 2.0 + 1.0, r.min - 1.0, 1e9, -1e9, kInf, -kInf, kNaN}) {
      Params q = p;
      ASSERT_TRUE(setParam(&q, r.key, bad));
      const std::string error = validate(q);
      const std::string where = std::string(r.key) + " = " + std::to_string(bad);
      EXPECT_EQ(error.rfind(std::string(r.key) + " = ", 0), 0u) << where << ": " << error;
      EXPECT_NE(error.find(rangeText(r)), std::string::npos) << where << ": " << error;
      EXPECT_NE(error.find(r.why), std::string::npos) << where << ": " << error;
    }
  }
}

TEST(ParamRanges, TheIncidentValuesAreRejected) {
  // The values that dynamic_reconfigure used to clamp to 10 and 20 and accept.
  Params p;
  p.pid_xy.kp = 1e9;
  EXPECT_EQ(validate(p).rfind("kp_xy = 1e+09 (m/s)/m is outside [0, 4.2] (m/s)/m", 0), 0u)
      << validate(p);
  p = Params();
  p.max_horizontal_speed = kInf;
  EXPECT_EQ(validate(p).rfind("max_horizontal_speed = inf m/s is outside [0.05, 15] m/s", 0), 0u)
      << validate(p);
  p = Params();
  p.max_accel = 50.0;
  EXPECT_EQ(validate(p).rfind("max_accel = 50 m/s^2 is outside [0.1, 9.8] m/s^2", 0), 0u)
      << validate(p);
  p = Params();
  p.max_retries = -1;
  EXPECT_EQ(validate(p).rfind("max_retries = -1 is outside [0, 10]", 0), 0u) << validate(p);
}

TEST(ParamRanges, RelationsBetweenKeysNameBothKeys) {
  Params p;
  p.touch_height = 1.9;  // both in range, but the touchdown would start above the hover
  p.hover_height = 1.5;
  EXPECT_EQ(validate(p), "touch_height = 1.9 must be below hover_height = 1.5");
  p = Params();
  p.pid_xy.integral_limit = 3.0;
  EXPECT_EQ(validate(p), "integral_limit_xy = 3 must not exceed output_limit_xy = 2.5");
  p = Params();
  p.hold_climb_rate = 2.0;
  EXPECT_EQ(validate(p), "hold_climb_rate = 2 must not exceed max_up_speed = 1");
  p = Params();
  p.landed_speed = 0.2;  // a vehicle following the 0.3 m/s touchdown would count as still
  EXPECT_EQ(validate(p), "touchdown_rate = 0.3 must be at least twice landed_speed = 0.2");
}

TEST(ParamRanges, ChangedParamsListsTheKeysThatDiffer) {
  Params a, b;
  EXPECT_TRUE(changedParams(a, b).empty());
  b.pid_xy.kp = 2.0;
  b.max_retries = 5;
  b.max_accel = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::string> changed = changedParams(a, b);
  EXPECT_EQ(changed, (std::vector<std::string>{"kp_xy", "max_retries", "max_accel"}));
}

// The cfg sets no min / max: dynamic_reconfigure's Server clamps to them before the
// callback, which is how kp_xy 1e9 became 10 and was accepted.
TEST(ReconfigureCfg, DoesNotClampSoTheRawValueReachesValidate) {
  const LandingFsmConfig& min = LandingFsmConfig::__getMin__();
  const LandingFsmConfig& max = LandingFsmConfig::__getMax__();
  for (const auto& param : LandingFsmConfig::__getParamDescriptions__()) {
    if (param->type == "int") {
      EXPECT_EQ(configValue(min, param), std::numeric_limits<int>::min()) << param->name;
      EXPECT_EQ(configValue(max, param), std::numeric_limits<int>::max()) << param->name;
    } else {
      EXPECT_EQ(configValue(min, param), -kInf) << param->name;
      EXPECT_EQ(configValue(max, param), kInf) << param->name;
    }
  }
  // What the server does to a request: __clamp__ leaves nonsense as it is.
  LandingFsmConfig config = LandingFsmConfig::__getDefault__();
  config.kp_xy = 1e9;
  config.max_horizontal_speed = kInf;
  config.__clamp__();
  EXPECT_EQ(config.kp_xy, 1e9);
  EXPECT_EQ(config.max_horizontal_speed, kInf);
  Params p;
  applyConfig(config, &p);
  EXPECT_EQ(validate(p).rfind("kp_xy = 1e+09", 0), 0u) << validate(p);
}

TEST(ReconfigureCfg, DescriptionsQuoteTheRangesAndDefaultsMatchParams) {
  const LandingFsmConfig defaults = LandingFsmConfig::__getDefault__();
  const LandingFsmConfig from_params = toConfig(Params());
  for (const auto& param : LandingFsmConfig::__getParamDescriptions__()) {
    const ParamRange* r = findParamRange(param->name);
    ASSERT_NE(r, nullptr) << param->name;
    EXPECT_NE(param->description.find(rangeText(*r)), std::string::npos)
        << param->name << ": '" << param->description << "' should quote " << rangeText(*r);
    EXPECT_EQ(configValue(defaults, param), configValue(from_params, param)) << param->name;
  }
}

// The table of ros_params.cpp: each cfg parameter reaches a member of its own (a distinct
// value for each survives Params and back; two names on one member would not).
TEST(ReconfigureCfg, EveryParameterReachesAParamsMemberOfItsOwn) {
  LandingFsmConfig config = LandingFsmConfig::__getDefault__();
  double value = 0.0;
  for (const auto& param : LandingFsmConfig::__getParamDescriptions__()) {
    value += 1.0;
    if (const auto* d =
            dynamic_cast<const LandingFsmConfig::ParamDescription<double>*>(param.get())) {
      config.*(d->field) = value + 0.25;
    } else if (const auto* i =
                   dynamic_cast<const LandingFsmConfig::ParamDescription<int>*>(param.get())) {
      config.*(i->field) = static_cast<int>(value);
    }
  }
  Params p;
  applyConfig(config, &p);
  const LandingFsmConfig back = toConfig(p);
  for (const auto& param : LandingFsmConfig::__getParamDescriptions__()) {
    EXPECT_EQ(configValue(back, param), configValue(config, param)) << param->name;
  }
}

// config/landing_fsm.yaml: every ranged key is there with the Params default, its
// range quoted at the start of the comment and its reason on the "why:" line.
TEST(ConfigYaml, ListsEveryRangedKeyWithItsDefaultRangeAndReason) {
  std::ifstream file(LANDING_FSM_CONFIG_YAML);
  ASSERT_TRUE(file.good()) << LANDING_FSM_CONFIG_YAML;
  std::map<std::string, std::string> lines, comments;  // key: rest of its line / comment block
  std::string line, key;
  while (std::getline(file, line)) {
    if (!line.empty() && line[0] == ' ' && !key.empty()) {  // continuation comment
      comments[key] += line;
      continue;
    }
    key.clear();
    const auto colon = line.find(':');
    if (line.empty() || line[0] == '#' || colon == std::string::npos) continue;
    key = line.substr(0, colon);
    lines[key] = line.substr(colon + 1);
    comments[key] = lines[key];
  }
  ASSERT_TRUE(lines.count("reconfigure_lock"));
  for (const ParamRange& r : paramRanges()) {
    ASSERT_TRUE(lines.count(r.key)) << r.key << " missing from the yaml";
    const std::string& rest = lines[r.key];
    const auto hash = rest.find('#');
    ASSERT_NE(hash, std::string::npos) << r.key;
    EXPECT_EQ(rest.find(rangeText(r), hash), hash + 2)
        << r.key << ": comment should begin with " << rangeText(r) << ":" << rest;
    double expected = NodeOptions().rate_hz;
    getParam(Params(), r.key, &expected);
    EXPECT_DOUBLE_EQ(std::stod(rest.substr(0, hash)), expected) << r.key;
    EXPECT_NE(comments[r.key].find(std::string("#   why: ") + r.why), std::string::npos)
        << r.key << ": the yaml should give the reason of the range: " << r.why;
  }
}

TEST(ReconfigureLock, ParsesItsThreeValuesOnly) {
  bool ok = false;
  EXPECT_EQ(parseReconfigureLock("none", &ok), ReconfigureLock::kNone);
  EXPECT_TRUE(ok);
  EXPECT_EQ(parseReconfigureLock("descent", &ok), ReconfigureLock::kDescent);
  EXPECT_TRUE(ok);
  EXPECT_EQ(parseReconfigureLock("flight", &ok), ReconfigureLock::kFlight);
  EXPECT_TRUE(ok);
  for (const char* bad : {"", "Descent", "off", "true"}) {
    parseReconfigureLock(bad, &ok);
    EXPECT_FALSE(ok) << bad;
  }
  EXPECT_STREQ(reconfigureLockName(NodeOptions().reconfigure_lock), "descent");
}

TEST(ReconfigureLock, RefusesInTheLockedStatesOnly) {
  const State all[] = {State::kIdle,      State::kUwbGuidance, State::kTracking, State::kDescending,
                       State::kTouchdown, State::kDone,        State::kHold};
  const std::set<State> descent_locked = {State::kDescending, State::kTouchdown};
  const std::set<State> flight_locked = {State::kUwbGuidance, State::kTracking, State::kDescending,
                                         State::kTouchdown, State::kHold};
  for (State s : all) {
    EXPECT_TRUE(reconfigureAllowed(ReconfigureLock::kNone, s)) << stateName(s);
    EXPECT_EQ(reconfigureAllowed(ReconfigureLock::kDescent, s), !descent_locked.count(s))
        << stateName(s);
    EXPECT_EQ(reconfigureAllowed(ReconfigureLock::kFlight, s), !flight_locked.count(s))
        << stateName(s);
  }
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
