// landing_geometry::Board: the one model of the landing board.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "landing_geometry/board.h"
#include "landing_geometry/yaml_number.h"

namespace landing_geometry {
namespace {

Board twoTags() {
  Board b;
  b.family = "tag16h5";
  b.pad_size = 1.5;
  b.tags = {BoardTag{4, 0.3, 0.0, 0.0}, BoardTag{7, 0.05, 0.1, -0.2}};
  return b;
}

TEST(Board, TheYamlReadsBackAsWritten) {
  const Board b = twoTags();
  const std::string text = boardYaml(b);
  EXPECT_EQ(text,
            "family: tag16h5\npad_size: 1.5\ntags:\n- {id: 4, size: 0.3, x: 0.0, y: 0.0}\n"
            "- {id: 7, size: 0.05, x: 0.1, y: -0.2}\n");
  const Board back = parseBoard(text);
  EXPECT_EQ(back.family, b.family);
  EXPECT_EQ(back.pad_size, b.pad_size);
  ASSERT_EQ(back.tags.size(), 2u);
  EXPECT_EQ(back.tags[1].id, 7);
  EXPECT_EQ(back.tags[1].size, 0.05);
  EXPECT_EQ(back.tags[1].x, 0.1);
  EXPECT_EQ(back.tags[1].y, -0.2);
}

TEST(Board, MalformedOrInvalidYamlIsRefusedSayingWhy) {
  EXPECT_THROW(parseBoard("family: tag36h11\n"), std::runtime_error);  // no tags
  EXPECT_THROW(parseBoard("tags: [{id: 1, size: 0.2}, {id: 1, size: 0.1}]"), std::runtime_error);
  EXPECT_THROW(parseBoard("tags: [{id: 1, size: -0.2}]"), std::runtime_error);
  EXPECT_THROW(parseBoard("tags: [{id: 1}]"), std::runtime_error);
  EXPECT_THROW(parseBoard("tags: [{id: 1, size: [1]}]"), std::runtime_error);
  // Each refusal names the key by its path.
  const std::pair<const char*, const char*> cases[] = {
      {"tags: [{id: 2, size: 0.2}, {id: 2, size: 0.1}]", "tags[1].id: duplicates another tag id"},
      {"tags: [{id: 1, size: 0.2, z: 1}]", "tags[0].z: unknown key"},
      {"tagz: [{id: 1, size: 0.2}]", "tagz: unknown key"},
      {"family: tag99\ntags: [{id: 1, size: 0.2}]", "family: must be one of"},
      {"pad_size: -1\ntags: [{id: 1, size: 0.2}]", "pad_size: must be >= 0"},
      {"tags: [{id: 1.5, size: 0.2}]", "tags[0].id: must be an integer >= 0"},
      {"tags: [{id: 1, size: .nan}]", "tags[0].size: must be a finite number"},
      {"tags: []", "tags: must be a non-empty list"},
      {"[1, 2]", "the board: must be a map"},
      {"tags: [{id: 1, size: 0.2}", "malformed board YAML"},
  };
  for (const auto& c : cases) {
    try {
      parseBoard(c.first);
      ADD_FAILURE() << c.first;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.second), std::string::npos) << e.what();
    }
  }
}

// The white border differs by family: the outline is what the detector has to see.
TEST(Board, TheOutlineHasEachFamilysBorder) {
  EXPECT_DOUBLE_EQ(printedScale("tag36h11"), 10.0 / 8.0);
  EXPECT_DOUBLE_EQ(printedScale("tag16h5"), 8.0 / 6.0);
  EXPECT_EQ(printedScale("tagNotAFamily"), 0.0);
  Board b;
  b.family = "tag16h5";
  b.tags = {BoardTag{0, 0.3, 1.0, 2.0}};
  const auto corners = b.outline(b.tags[0]);
  ASSERT_EQ(corners.size(), 4u);
  const double half = 0.3 * 8.0 / 6.0 / 2.0;
  EXPECT_NEAR(corners[0].x(), 1.0 - half, 1e-12);
  EXPECT_NEAR(corners[3].y(), 2.0 + half, 1e-12);
  EXPECT_EQ(corners[0].z(), 0.0);
}

// A tag's frame: x along the pad's x, y and z against the pad's (z into the tag, down into
// a pad lying flat), origin at the tag's centre.
TEST(Board, TheTagFrameIsThePadsTurnedAboutX) {
  const Board b = twoTags();
  const Eigen::Isometry3d pTt = b.tagToPad(b.tags[1]);
  EXPECT_TRUE(pTt.translation().isApprox(Eigen::Vector3d(0.1, -0.2, 0.0)));
  EXPECT_TRUE((pTt.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE((pTt.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((pTt.linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
}

TEST(Board, ThePadsTopIsItsSizeOrTheTagsExtent) {
  EXPECT_DOUBLE_EQ(twoTags().surfaceRadius(), 0.75);
  Board b;
  b.tags = {BoardTag{0, 0.4, 0.0, 0.0}};  // pad_size 0: the tag's printed square
  EXPECT_NEAR(b.surfaceRadius(), 0.4 * 1.25 / 2.0, 1e-12);
  b.tags = {BoardTag{0, 0.4, 1.0, 0.0}};  // off to one side: the centre is not on it
  EXPECT_EQ(b.surfaceRadius(), 0.0);
}

}  // namespace
}  // namespace landing_geometry

namespace landing_geometry {
namespace {

TEST(YamlFloat, ReadsBackAsWrittenAndStaysAFloat) {
  EXPECT_EQ(yamlFloat(1.0), "1.0");
  EXPECT_EQ(yamlFloat(-10.0), "-10.0");
  EXPECT_EQ(yamlFloat(0.38), "0.38");
  EXPECT_EQ(yamlFloat(1e-7), "1e-07");
  EXPECT_EQ(yamlFloat(0.1 + 0.2), "0.3");  // 15 digits: a decimal value as written
}

}  // namespace
}  // namespace landing_geometry
