// UwbLocalizerRos::configure() on every parameter set params_check.test puts on the
// server: the shipped files must validate, each negative control must be refused naming
// its key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "uwb_localizer/ros/uwb_localizer_ros.h"

namespace uwb_localizer {
namespace {

std::string problem(const std::string& ns) {
  // The parameters must be there at all (else this passes on defaults).
  EXPECT_TRUE(ros::param::has("/" + ns + "/method")) << ns << " not loaded";
  UwbLocalizerRos node(ros::NodeHandle("/" + ns), ros::NodeHandle("/" + ns));
  return node.configure();
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The anchor IDs on the server under /ns/anchors.
std::vector<std::string> anchorIds(const std::string& ns) {
  XmlRpc::XmlRpcValue anchors;
  std::vector<std::string> ids;
  if (!ros::param::get("/" + ns + "/anchors", anchors) ||
      anchors.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    return ids;
  }
  for (const auto& entry : anchors) ids.push_back(entry.first);
  return ids;
}

TEST(ShippedParameterFiles, AllValidate) {
  EXPECT_EQ(problem("sitl"), "");
  EXPECT_EQ(anchorIds("sitl").size(), 6u);  // the paper scenario's, from the scenario file
  EXPECT_EQ(problem("vehicle"), "");
  EXPECT_EQ(problem("user_layout"), "");
  EXPECT_EQ(problem("calibrated"), "");
}

// The package defaults must not carry anchors: roslaunch merges a map loaded over another
// key by key, so a user's layout would fly with the defaults' anchors beside it.
TEST(ShippedParameterFiles, DefaultsAddNoPhantomAnchors) {
  EXPECT_EQ(anchorIds("defaults").size(), 0u);
  EXPECT_TRUE(startsWith(problem("defaults"), "required parameter ~anchors"))
      << problem("defaults");
  EXPECT_EQ(anchorIds("user_layout"), (std::vector<std::string>{"B0", "B1", "B2", "B3"}));
}

TEST(BadParameters, AreRefusedNamingTheKey) {
  const std::string outliers = problem("fractional_outliers");
  EXPECT_TRUE(startsWith(outliers, "parameter ~max_outliers has the wrong type")) << outliers;
  const std::string std_dev = problem("negative_std");
  EXPECT_TRUE(startsWith(std_dev, "parameter ~default_range_std = -0.1 is invalid")) << std_dev;
  const std::string flag = problem("flag_as_text");
  EXPECT_TRUE(startsWith(flag, "parameter ~reject_outliers has the wrong type")) << flag;
  const std::string method = problem("unknown_method");
  EXPECT_TRUE(startsWith(method, "parameter ~method = least_squares is invalid")) << method;
  const std::string prior = problem("inf_prior");
  EXPECT_TRUE(startsWith(prior, "parameter ~static_height_prior = inf is invalid")) << prior;
  const std::string shape = problem("anchor_wrong_shape");
  EXPECT_TRUE(startsWith(shape, "parameter ~anchors ")) << shape;
  EXPECT_NE(shape.find("A0"), std::string::npos) << shape;
  const std::string both = problem("both_plane_keys");
  EXPECT_TRUE(startsWith(both, "parameters ~assume_above_plane and ~plane_side")) << both;
  const std::string side = problem("bad_plane_side");
  EXPECT_TRUE(startsWith(side, "parameter ~plane_side = up is invalid")) << side;
  const std::string bias = problem("bad_bias");
  EXPECT_TRUE(startsWith(bias, "parameter ~anchors entry 'A0' has a bias")) << bias;
  const std::string height = problem("bad_height_std");
  EXPECT_TRUE(startsWith(height, "parameter ~height_prior_std = 0 is invalid")) << height;
  const std::string line = problem("anchors_collinear");
  EXPECT_TRUE(startsWith(line, "the 3 anchors in ~anchors are collinear")) << line;
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_uwb_localizer_params");
  ros::NodeHandle nh;  // starts the connection to the master
  return RUN_ALL_TESTS();
}
