// loadTagServoParams() on every parameter set params_check.test puts on the server: the
// shipped files must validate, each negative control must be refused naming its key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <stdexcept>
#include <string>

#include "landing_common/ros/param.h"
#include "tag_servo/ros/tag_servo_params.h"

namespace tag_servo {
namespace {

// The error of loading /ns, "" when it loads.
std::string error(const std::string& ns, TagServoParams* params = nullptr) {
  // The parameters must be there at all (else this passes on defaults).
  EXPECT_TRUE(ros::param::has("/" + ns + "/tag_family")) << ns << " not loaded";
  try {
    const TagServoParams p = loadTagServoParams(ros::NodeHandle("/" + ns));
    if (params) *params = p;
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(ShippedParameterFiles, AllValidate) {
  TagServoParams p;
  EXPECT_EQ(error("defaults", &p), "");
  EXPECT_EQ(p.board.tags.size(), 1u);
  EXPECT_DOUBLE_EQ(p.board.tags[0].size, 0.38);
  EXPECT_EQ(error("board", &p), "");
  EXPECT_EQ(p.board.tags.size(), 3u);
  EXPECT_EQ(error("sitl", &p), "");
  EXPECT_EQ(error("vehicle", &p), "");
}

// The one table of this package's parameters is the loader; config/tag_servo.yaml documents
// it: every key the loader reads is there with the code's default.
TEST(ShippedParameterFiles, TheConfigDocumentsEveryKeyWithItsDefault) {
  landing_common::param::Recording table;
  loadTagServoParams(ros::NodeHandle("/nothing_set"));  // every default
  EXPECT_GE(table.entries().size(), 20u);
  EXPECT_EQ(
      landing_common::param::documentationProblemsInFile(table.entries(), TAG_SERVO_CONFIG_YAML),
      "");
}

TEST(BadParameters, AreRefusedNamingTheKey) {
  const std::string size = error("negative_size");
  EXPECT_TRUE(startsWith(size, "~tag_size = -0.38 must be > 0 (m)")) << size;
  const std::string text = error("size_as_text");
  EXPECT_TRUE(startsWith(text, "~tag_size has the wrong type")) << text;
  const std::string threads = error("fractional_threads");
  EXPECT_TRUE(startsWith(threads, "~threads has the wrong type")) << threads;
  const std::string future = error("future_too_far");
  EXPECT_TRUE(startsWith(future, "~max_future_stamp = 2 must be in [0.001, 1] (s)")) << future;
  const std::string ratio = error("missing_tag_ratio_below_one");
  EXPECT_TRUE(startsWith(ratio, "~missing_tag_ratio = 0.5 must be 0 (off) or in [1, 100]"))
      << ratio;
  const std::string family = error("unknown_family");
  EXPECT_TRUE(startsWith(family, "~tag_family / ~tag_id / ~tag_size: ")) << family;
  EXPECT_NE(family.find("tag42h42"), std::string::npos) << family;
  const std::string missing = error("missing_board");
  EXPECT_TRUE(startsWith(missing, "~board_file: cannot read board file")) << missing;
  const std::string duplicate = error("duplicate_ids_board");
  EXPECT_TRUE(startsWith(duplicate, "~board_file: ")) << duplicate;
  EXPECT_NE(duplicate.find("tags[1].id: duplicates another tag id"), std::string::npos)
      << duplicate;
  const std::string frame = error("empty_frame");
  EXPECT_TRUE(startsWith(frame, "~pad_frame =  must not be empty")) << frame;
  const std::string flag = error("flag_as_number");
  EXPECT_TRUE(startsWith(flag, "~use_roi has the wrong type")) << flag;
}

}  // namespace
}  // namespace tag_servo

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tag_servo_params");
  ros::NodeHandle nh;  // starts the connection to the master
  return RUN_ALL_TESTS();
}
