// loadParams() on every parameter set params_check.test puts on the server: the
// shipped files must validate, each negative control must be refused naming its key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include "landing_common/ros/param.h"
#include "landing_fsm/ros/ros_params.h"

namespace landing_fsm {
namespace {

std::string load(const std::string& ns, Params* params = nullptr, NodeOptions* options = nullptr) {
  Params p;
  NodeOptions o;
  std::string error;
  // The parameters must be there at all (else this passes on defaults).
  EXPECT_TRUE(ros::param::has("/" + ns + "/kp_xy")) << ns << " not loaded";
  loadParams(ros::NodeHandle("/" + ns), &p, &o, &error);
  if (params) *params = p;
  if (options) *options = o;
  return error;
}

TEST(ShippedParameterFiles, AllValidate) {
  Params p;
  NodeOptions o;
  EXPECT_EQ(load("defaults", &p, &o), "");
  EXPECT_EQ(o.reconfigure_lock, ReconfigureLock::kDescent);
  EXPECT_EQ(load("rostest", &p), "");
  EXPECT_DOUBLE_EQ(p.hover_height, 1.5);  // the override took
  EXPECT_EQ(load("sitl", &p), "");
  EXPECT_DOUBLE_EQ(p.touchdown_rate, 0.5);
  EXPECT_EQ(load("sitl_visp", &p), "");
  EXPECT_EQ(p.controller, ControllerType::kVispPbvs);
  EXPECT_EQ(load("vehicle", &p), "");
}

// The one table of this package's parameters is the loader; config/landing_fsm.yaml documents
// it: every key the loader reads is there with the code's default.
TEST(ShippedParameterFiles, TheConfigDocumentsEveryKeyWithItsDefault) {
  landing_common::param::Recording table;
  Params p;
  NodeOptions o;
  std::string error;
  loadParams(ros::NodeHandle("/nothing_set"), &p, &o, &error);  // every default
  EXPECT_EQ(error, "");
  EXPECT_GE(table.entries().size(), 30u);
  EXPECT_EQ(
      landing_common::param::documentationProblemsInFile(table.entries(), LANDING_FSM_CONFIG_YAML),
      "");
}

TEST(BadParameters, AreRefusedNamingTheKey) {
  std::string error = load("bad_gain");
  EXPECT_EQ(error.rfind("kp_xy = 1e+09 (m/s)/m is outside [0, 4.2] (m/s)/m", 0), 0u) << error;
  error = load("bad_speed");
  EXPECT_EQ(error.rfind("max_horizontal_speed = inf m/s is outside [0.05, 15] m/s", 0), 0u)
      << error;
  error = load("bad_rate");
  EXPECT_EQ(error.rfind("rate_hz = 10 Hz is outside [20, 200] Hz", 0), 0u) << error;
  error = load("bad_timeout");
  EXPECT_EQ(error.rfind("state_timeout_s = 0.5 s is outside [1.5, 30] s", 0), 0u) << error;
  error = load("bad_retries");
  EXPECT_EQ(error, "~max_retries must be an integer");
  error = load("bad_lock");
  EXPECT_EQ(error, "~reconfigure_lock must be none, descent or flight, not 'sometimes'");
  error = load("bad_lock_type");
  EXPECT_EQ(error, "~reconfigure_lock has the wrong type");
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_landing_fsm_ros_params");
  ros::NodeHandle nh;  // starts the connection to the master
  return RUN_ALL_TESTS();
}
