// The stack's parameters derived from a scenario (scenario_params): what sitl.launch sets
// from a parsed scenario, its defaults included.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "landing_sim/scenario.h"
#include "landing_sim/stack_params.h"

namespace landing_sim {
namespace {

const char* kScenario =
    "seed: 3\n"
    "platform: {motion: static, height: 0.6, size: 1.5}\n"
    "board: {family: tag16h5, tags: [{id: 4, size: 0.3}, {id: 7, size: 0.05, x: 0.1, y: -0.2}]}\n"
    "uwb: {anchors: [[-10, -10, 0.2], [10.5, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5]]}\n";

TEST(StackParams, AreTheParsedScenariosAsYaml) {
  const Scenario s = parseScenario(kScenario);
  EXPECT_EQ(stackParamYaml(s, "anchors"),
            "{A0: [-10.0, -10.0, 0.2], A1: [10.5, -10.0, 2.5], A2: [10.0, 10.0, 0.2], "
            "A3: [-10.0, 10.0, 2.5]}\n");
  EXPECT_EQ(stackParamYaml(s, "tag_family"), "tag16h5\n");
  EXPECT_EQ(stackParamYaml(s, "tag_id"), "4\n");
  EXPECT_EQ(stackParamYaml(s, "tag_size"), "0.3\n");
  EXPECT_EQ(stackParamYaml(s, "pad_height"), "0.6\n");
  EXPECT_EQ(stackParamYaml(s, "seed"), "3\n");
  EXPECT_EQ(stackParamYaml(s, "duration_s"), "120.0\n");  // the default
  EXPECT_THROW(stackParamYaml(s, "bogus"), std::invalid_argument);
}

// The scenario's defaults, not a copy of them: a scenario without tag or platform keys
// gives the simulator's main tag and pad.
TEST(StackParams, DefaultsAreTheSimulatorsOwn) {
  const Scenario s = parseScenario("seed: 1\n");
  const TagConfig tag;
  const PlatformConfig platform;
  EXPECT_EQ(stackParamYaml(s, "tag_family"), tag.family + "\n");
  EXPECT_EQ(stackParamYaml(s, "tag_size"), "0.38\n");
  EXPECT_EQ(std::stod(stackParamYaml(s, "pad_height")), platform.height);
  EXPECT_EQ(stackParamYaml(s, "anchors").substr(0, 5), "{A0: ");
}

// The board: the main tag at the centre, the extra tags, and the platform's edge as the
// pad's; one tag too (the pad's size is what tells the estimator where a range meets it).
TEST(StackParams, TheBoardHasEveryTagAndThePadsSize) {
  EXPECT_EQ(boardYaml(parseScenario(kScenario)),
            "family: tag16h5\npad_size: 1.5\ntags:\n- {id: 4, size: 0.3, x: 0.0, y: 0.0}\n"
            "- {id: 7, size: 0.05, x: 0.1, y: -0.2}\n");
  EXPECT_EQ(boardYaml(parseScenario("seed: 1\nplatform: {size: 0.8}\n")),
            "family: tag36h11\npad_size: 0.8\ntags:\n- {id: 0, size: 0.38, x: 0.0, y: 0.0}\n");
}

TEST(StackParams, TheDigestNamesTheContent) {
  EXPECT_EQ(contentDigest("pad"), contentDigest("pad"));
  EXPECT_NE(contentDigest("pad"), contentDigest("pae"));
  EXPECT_EQ(contentDigest("").size(), 16u);
}

}  // namespace
}  // namespace landing_sim
