// landing_common::param::read: the one strict reader of the stack's node parameters.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <limits>
#include <string>

#include "landing_common/ros/param.h"

namespace param = landing_common::param;

namespace {

// The message of the std::invalid_argument that f throws, or "" when it throws none.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

class ParamRead : public ::testing::Test {
 protected:
  void TearDown() override { pnh_.deleteParam(""); }
  ros::NodeHandle pnh_{"~"};
};

TEST_F(ParamRead, UnsetKeepsTheDefault) {
  double v = 2.5;
  param::read(pnh_, "unset", &v, param::positive(), "must be > 0 (s)");
  EXPECT_EQ(v, 2.5);
}

TEST_F(ParamRead, ReadsEachType) {
  pnh_.setParam("d", 0.25);
  pnh_.setParam("i", 7);
  pnh_.setParam("b", true);
  pnh_.setParam("s", std::string("map"));
  double d = 0.0;
  int i = 0;
  bool b = false;
  std::string s;
  param::read(pnh_, "d", &d);
  param::read(pnh_, "i", &i);
  param::read(pnh_, "b", &b);
  param::read(pnh_, "s", &s, param::nonEmpty(), "must not be empty");
  EXPECT_EQ(d, 0.25);
  EXPECT_EQ(i, 7);
  EXPECT_TRUE(b);
  EXPECT_EQ(s, "map");
}

TEST_F(ParamRead, AnIntIsADouble) {
  pnh_.setParam("d", 3);
  double d = 0.0;
  param::read(pnh_, "d", &d);
  EXPECT_EQ(d, 3.0);
}

// roscpp's getParam() would round 1.5 to 1 and param() would keep the default for a
// string: both are refused, naming the key and the rule.
TEST_F(ParamRead, AWrongTypeRefusesNamingTheKey) {
  pnh_.setParam("i", 1.5);
  pnh_.setParam("d", std::string("0.5 m"));
  pnh_.setParam("b", 1);
  int i = 0;
  double d = 0.38;
  bool b = false;
  EXPECT_EQ(errorOf([&] { param::read(pnh_, "i", &i); }), "~i has the wrong type");
  EXPECT_EQ(errorOf([&] { param::read(pnh_, "d", &d, param::positive(), "must be > 0 (m)"); }),
            "~d has the wrong type (must be > 0 (m))");
  EXPECT_EQ(errorOf([&] { param::read(pnh_, "b", &b); }), "~b has the wrong type");
  EXPECT_EQ(i, 0);
  EXPECT_EQ(d, 0.38);
}

TEST_F(ParamRead, AValueOutOfItsRangeRefusesNamingTheKeyAndTheRule) {
  pnh_.setParam("rate", 0.0);
  pnh_.setParam("gain", 11.0);
  pnh_.setParam("frame", std::string(""));
  double rate = 30.0, gain = 1.0;
  std::string frame = "map";
  EXPECT_EQ(
      errorOf([&] { param::read(pnh_, "rate", &rate, param::positive(), "must be > 0 (Hz)"); }),
      "~rate = 0 must be > 0 (Hz)");
  EXPECT_EQ(errorOf([&] {
              param::read(pnh_, "gain", &gain, param::inRange(0.0, 10.0), "must be in [0, 10]");
            }),
            "~gain = 11 must be in [0, 10]");
  EXPECT_NE(
      errorOf([&] { param::read(pnh_, "frame", &frame, param::nonEmpty(), "must not be empty"); }),
      "");
}

// The rule holds for a default too: a struct default that breaks it is a bug found at
// start-up, not in flight.
TEST_F(ParamRead, TheRuleAppliesToTheDefault) {
  double v = -1.0;
  EXPECT_EQ(errorOf([&] { param::read(pnh_, "unset", &v, param::nonNegative(), "must be >= 0"); }),
            "~unset = -1 must be >= 0");
}

// The table a loader reads is recorded with the code's defaults (not the server's values),
// and a config file that documents another default, or none, is named key by key.
TEST_F(ParamRead, TheRecordedTableIsCheckedAgainstItsDocumentation) {
  pnh_.setParam("rate", 50.0);  // the server's value is not the default
  param::Recording table;
  double rate = 30.0;
  int threads = 2;
  bool on = true;
  std::string frame = "map";
  param::read(pnh_, "rate", &rate, param::positive(), "must be > 0 (Hz)");
  param::read(pnh_, "threads", &threads);
  param::read(pnh_, "on", &on);
  param::read(pnh_, "frame", &frame);
  ASSERT_EQ(table.entries().size(), 4u);
  EXPECT_EQ(table.entries()[0].name, "rate");
  EXPECT_EQ(static_cast<double>(XmlRpc::XmlRpcValue(table.entries()[0].default_value)), 30.0);
  EXPECT_EQ(table.entries()[0].requirement, "must be > 0 (Hz)");
  EXPECT_EQ(rate, 50.0);

  EXPECT_EQ(param::documentationProblems(
                table.entries(), "rate: 30  # Hz\nthreads: 2\non: true\nframe: map\nextra: 1\n"),
            "");
  const std::string problems =
      param::documentationProblems(table.entries(), "rate: 20.0\nthreads: 2\non: false\n");
  EXPECT_NE(problems.find("rate: documented as 20.0"), std::string::npos) << problems;
  EXPECT_NE(problems.find("on: documented as false"), std::string::npos) << problems;
  EXPECT_NE(problems.find("frame: not documented"), std::string::npos) << problems;
  EXPECT_EQ(problems.find("threads"), std::string::npos) << problems;
}

TEST(ParamChecks, NothingIsRecordedWithoutARecording) {
  EXPECT_EQ(param::Recording::active(), nullptr);
  {
    param::Recording r;
    EXPECT_EQ(param::Recording::active(), &r);
  }
  EXPECT_EQ(param::Recording::active(), nullptr);
}

TEST(ParamChecks, RejectNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(param::positive()(nan));
  EXPECT_FALSE(param::positive()(inf));
  EXPECT_FALSE(param::positive()(0.0));
  EXPECT_TRUE(param::positive()(1e-9));
  EXPECT_FALSE(param::nonNegative()(nan));
  EXPECT_TRUE(param::nonNegative()(0.0));
  EXPECT_FALSE(param::inRange(0.0, 1.0)(nan));
  EXPECT_TRUE(param::inRange(0.0, 1.0)(1.0));
  EXPECT_FALSE(param::inRange(0.0, 1.0)(1.0 + 1e-12));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_landing_common_param");
  return RUN_ALL_TESTS();
}
