// loadSimNodeParams() on every parameter set params_check.test puts on the server, against
// the shipped scenarios: the shipped sets must validate, each negative control must be
// refused naming its key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "landing_common/ros/param.h"
#include "landing_sim/ros/sim_node_params.h"
#include "landing_sim/scenario.h"

namespace landing_sim {
namespace {

const std::string kDir = LANDING_SIM_SCENARIO_DIR;

// The error of loading /ns against `scenario`, "" when it loads.
std::string error(const std::string& ns, const Scenario& scenario,
                  SimNodeParams* params = nullptr) {
  // The parameters must be there at all (else this passes on defaults).
  EXPECT_TRUE(ros::param::has("/" + ns + "/physics_rate_hz")) << ns << " not loaded";
  try {
    const SimNodeParams p = loadSimNodeParams(ros::NodeHandle("/" + ns), scenario);
    if (params) *params = p;
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

std::string error(const std::string& ns) { return error(ns, loadScenario(kDir + "/paper.yaml")); }

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(ShippedParameterFiles, AllValidateWithEveryShippedScenario) {
  int scenarios = 0;
  for (const std::string& dir : {kDir, kDir + "/faults"}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      const Scenario scenario = loadScenario(entry.path().string());
      EXPECT_EQ(error("defaults", scenario), "") << entry.path();
      ++scenarios;
    }
  }
  EXPECT_GE(scenarios, 25);  // 5 shipped + 20 fault scenarios at least
  SimNodeParams p;
  EXPECT_EQ(error("sitl", loadScenario(kDir + "/paper.yaml"), &p), "");
  EXPECT_EQ(p.seed, 3);
  EXPECT_DOUBLE_EQ(p.real_time_factor, 1.0);
  EXPECT_EQ(p.wait_for_subscribers.size(), 5u);
  EXPECT_EQ(p.wait_for_subscribers.at("camera/image_raw"), 1);
}

// The one table of this package's parameters is the loader; config/landing_sim.yaml documents
// it: every key the loader reads is there with the code's default.
TEST(ShippedParameterFiles, TheConfigDocumentsEveryKeyWithItsDefault) {
  landing_common::param::Recording table;
  loadSimNodeParams(ros::NodeHandle("/nothing_set"), loadScenario(kDir + "/paper.yaml"));
  EXPECT_GE(table.entries().size(), 9u);
  EXPECT_EQ(
      landing_common::param::documentationProblemsInFile(table.entries(), LANDING_SIM_CONFIG_YAML),
      "");
}

TEST(BadParameters, AreRefusedNamingTheKey) {
  const std::string rtf = error("negative_rtf");
  EXPECT_TRUE(startsWith(rtf, "~real_time_factor = -1 must be in [0, 1000]")) << rtf;
  const std::string text = error("rtf_as_text");
  EXPECT_TRUE(startsWith(text, "~real_time_factor has the wrong type")) << text;
  const std::string seed = error("fractional_seed");
  EXPECT_TRUE(startsWith(seed, "~seed has the wrong type")) << seed;
  const std::string imu = error("imu_above_physics");
  EXPECT_TRUE(startsWith(imu, "~imu_rate_hz = 400 must be in (0, ~physics_rate_hz = 200]")) << imu;
  // A scenario whose camera is faster than the physics: the sitl set at 60 Hz physics is
  // fine for the paper's 8 Hz camera, not for a 100 Hz one.
  Scenario fast_camera = loadScenario(kDir + "/paper.yaml");
  EXPECT_EQ(error("physics_below_camera", fast_camera), "");
  fast_camera.camera.rate_hz = 100.0;
  const std::string physics = error("physics_below_camera", fast_camera);
  EXPECT_TRUE(
      startsWith(physics, "~physics_rate_hz = 60 Hz is below the scenario's camera.rate_hz"))
      << physics;
  const std::string timeout = error("nan_timeout");
  EXPECT_TRUE(startsWith(timeout, "~lockstep_timeout_s = nan must be in")) << timeout;
  const std::string lockstep = error("lockstep_as_number");
  EXPECT_TRUE(startsWith(lockstep, "~lockstep has the wrong type")) << lockstep;
  const std::string topic = error("unknown_wait_topic");
  EXPECT_TRUE(startsWith(topic, "~wait_for_subscribers: 'camera/image' is not one of")) << topic;
  const std::string count = error("negative_wait_count");
  EXPECT_TRUE(startsWith(count, "~wait_for_subscribers/uwb/ranges must be a subscriber count"))
      << count;
}

}  // namespace
}  // namespace landing_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_landing_sim_params");
  ros::NodeHandle nh;  // starts the connection to the master
  return RUN_ALL_TESTS();
}
