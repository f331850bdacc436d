// The renderer is judged by what matters downstream: ViSP's AprilTag detector must
// find the rendered tags where the geometry says they are, with the right pose.
#include <gtest/gtest.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <cmath>
#include <random>

#include "landing_sim/camera_model.h"
#include "landing_sim/pad_renderer.h"

namespace landing_sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The paper's camera: 640x480, 94 deg horizontal field of view.
CameraModel paperCamera() { return CameraModel(CameraConfig{}); }

// Camera optical frame in the pad frame, looking at the point (tx, ty, 0) from
// `height` above the pad, its optical axis tilted `tilt` from the vertical, image
// "up" rotated `yaw` about the pad's z axis.
vpHomogeneousMatrix cameraInPad(double height, double tilt, double yaw, double tx = 0.0,
                                double ty = 0.0) {
  const vpHomogeneousMatrix rot =
      vpHomogeneousMatrix(0, 0, 0, 0, 0, yaw) * vpHomogeneousMatrix(0, 0, 0, M_PI + tilt, 0, 0);
  const vpColVector z = rot.getCol(2);  // optical axis in the pad frame
  const double dist = height / std::cos(tilt);
  vpHomogeneousMatrix pMc = rot;
  pMc[0][3] = tx - dist * z[0];
  pMc[1][3] = ty - dist * z[1];
  pMc[2][3] = -dist * z[2];
  return pMc;
}

struct Detection {
  int id;
  vpHomogeneousMatrix cMt;
  vpImagePoint centre;  // intersection of the diagonals: the projected tag centre
};

// libapriltag reports corners with the centre of pixel (0, 0) at (0.5, 0.5); ViSP
// and ROS intrinsics put it at (0, 0). Shifting the principal point by the same half
// pixel removes that 0.5 px bias from the pose (3 mm at 2 m).
vpCameraParameters apriltagPixels(const vpCameraParameters& cam) {
  vpCameraParameters shifted;
  shifted.initPersProjWithoutDistortion(cam.get_px(), cam.get_py(), cam.get_u0() + 0.5,
                                        cam.get_v0() + 0.5);
  return shifted;
}

std::vector<Detection> detect(const vpImage<unsigned char>& image, const vpCameraParameters& cam,
                              const Board& board) {
  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11,
                              vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS);
  detector.setAprilTagNbThreads(1);
  // Report the tag frame as libapriltag does (z into the tag), as tagToPad() means it;
  // ViSP's default is that frame turned 180 deg about x (z out of the tag).
  detector.setZAlignedWithCameraAxis(true);
  detector.detect(image);
  std::vector<Detection> out;
  const std::vector<int> ids = detector.getTagsId();
  const auto corners = detector.getTagsCorners();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    double size = 0.0;
    for (const BoardTag& t : board.tags)
      if (t.id == ids[i]) size = t.size;
    if (size == 0.0) continue;  // not on the board: reported by the caller's count
    Detection d{ids[i], {}, {}};
    EXPECT_TRUE(detector.getPose(i, size, apriltagPixels(cam), d.cMt));
    std::vector<vpImagePoint> c = corners[i];
    for (vpImagePoint& p : c) p.set_uv(p.get_u() - 0.5, p.get_v() - 0.5);
    // Diagonals c0-c2 and c1-c3.
    const double x1 = c[0].get_u(), y1 = c[0].get_v(), x2 = c[2].get_u(), y2 = c[2].get_v();
    const double x3 = c[1].get_u(), y3 = c[1].get_v(), x4 = c[3].get_u(), y4 = c[3].get_v();
    const double den = (x1 - x2) * (y3 - y4) - (y1 - y2) * (x3 - x4);
    const double a = x1 * y2 - y1 * x2, b = x3 * y4 - y3 * x4;
    d.centre.set_uv((a * (x3 - x4) - (x1 - x2) * b) / den, (a * (y3 - y4) - (y1 - y2) * b) / den);
    out.push_back(d);
  }
  return out;
}

vpImagePoint project(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp, double x,
                     double y) {
  vpColVector p(4);
  p[0] = x;
  p[1] = y;
  p[2] = 0;
  p[3] = 1;
  const vpColVector c = cMp * p;
  vpImagePoint ip;
  vpMeterPixelConversion::convertPoint(cam, c[0] / c[2], c[1] / c[2], ip);
  return ip;
}

struct PoseError {
  double m, deg;
};

PoseError poseError(const vpHomogeneousMatrix& expected, const vpHomogeneousMatrix& actual) {
  const vpHomogeneousMatrix diff = expected.inverse() * actual;
  return {(expected.getTranslationVector() - actual.getTranslationVector()).frobeniusNorm(),
          vpThetaUVector(diff.getRotationMatrix()).getTheta() / kDeg};
}

void expectPoseNear(const vpHomogeneousMatrix& expected, const vpHomogeneousMatrix& actual,
                    double max_m, double max_deg) {
  const PoseError e = poseError(expected, actual);
  EXPECT_LT(e.m, max_m) << "translation error " << e.m << " m";
  EXPECT_LT(e.deg, max_deg) << "rotation error " << e.deg << " deg";
}

vpImage<unsigned char> renderNoisy(const PadRenderer& renderer, const CameraModel& camera,
                                   const vpHomogeneousMatrix& cMp, unsigned seed) {
  vpImage<unsigned char> image(camera.config().height, camera.config().width);
  renderer.render(camera.intrinsics(), cMp, image);
  std::mt19937 rng(seed);
  camera.addNoise(image, rng);
  return image;
}

class PaperTag : public ::testing::Test {
 protected:
  Board board_ = paperBoard();  // tag36h11 id 0, 0.38 m, on a 0.6 m pad
  PadRenderer renderer_{board_};
  CameraModel camera_ = paperCamera();

  std::vector<Detection> renderAndDetect(const vpHomogeneousMatrix& cMp, unsigned seed = 1) {
    return detect(renderNoisy(renderer_, camera_, cMp, seed), camera_.intrinsics(), board_);
  }

  // Poses from 2 m at several headings and offsets, `tilt` off the vertical: every
  // translation within 1 cm; rotation within 1 deg on average. Single frames may
  // exceed 1 deg (up to ~1.8 deg straight down): a fronto-parallel 56 px tag turns
  // 1 deg for ~0.1 px of corner error, and AprilTag's corners are good to ~0.2 px
  // even on an exact image (see EdgesLandWhereTheGeometryPutsThem).
  void expectPosesRecovered(double tilt) {
    const int kPoses = 8;
    double sum_deg = 0.0;
    for (int k = 0; k < kPoses; ++k) {
      const double yaw = (-170.0 + 45.0 * k) * kDeg;
      const vpHomogeneousMatrix cMp =
          cameraInPad(2.0, tilt, yaw, 0.1 * std::cos(3.0 * k), 0.1 * std::sin(3.0 * k)).inverse();
      const auto dets = renderAndDetect(cMp, 10 + k);
      ASSERT_EQ(dets.size(), 1u) << "pose " << k;
      EXPECT_EQ(dets[0].id, 0);
      const PoseError e = poseError(cMp * renderer_.tagToPad(0), dets[0].cMt);
      EXPECT_LT(e.m, 0.01) << "pose " << k;
      EXPECT_LT(e.deg, 2.0) << "pose " << k;
      sum_deg += e.deg;
    }
    EXPECT_LT(sum_deg / kPoses, 1.0);
  }
};

TEST_F(PaperTag, PoseRecoveredStraightDownAt2m) { expectPosesRecovered(0.0); }

TEST_F(PaperTag, PoseRecoveredTilted20DegAt2m) { expectPosesRecovered(20.0 * kDeg); }

TEST_F(PaperTag, EdgesLandWhereTheGeometryPutsThem) {
  // Along an image row crossing the tag's black border, the area-averaged intensity
  // profile integrates to the sub-pixel position where the row crosses the black
  // square's left and right edges; they must sit where the pinhole projection puts
  // them. Tilted views (rows stay parallel to pad x) check the interpolated spans.
  struct View {
    double height, tilt_deg;
  };
  for (const View& view : {View{0.5, 0}, View{1, 0}, View{2, 0}, View{3, 0}, View{1, 25},
                           View{2, 25}, View{1.5, 40}}) {
    const vpHomogeneousMatrix pMc =
        cameraInPad(view.height, view.tilt_deg * kDeg, 0.0, 0.013, 0.007);
    const vpHomogeneousMatrix cMp = pMc.inverse();
    vpImage<unsigned char> image(480, 640);
    renderer_.render(camera_.intrinsics(), cMp, image);
    const vpCameraParameters& cam = camera_.intrinsics();
    // The row through the bottom black border, and the pad y it sees.
    const unsigned v = static_cast<unsigned>(std::lround(project(cam, cMp, 0.0, -0.17).get_v()));
    vpColVector ray(3);
    ray[0] = 0.0;
    ray[1] = (v - cam.get_v0()) / cam.get_py();
    ray[2] = 1.0;
    const vpColVector d = pMc.getRotationMatrix() * ray;
    const double y_row = pMc[1][3] - pMc[2][3] / d[2] * d[1];
    ASSERT_NEAR(y_row, -0.17, 0.01);
    const vpImagePoint left = project(cam, cMp, -0.19, y_row);
    const vpImagePoint right = project(cam, cMp, 0.19, y_row);
    const double bit_px = (right.get_u() - left.get_u()) / 8.0;
    const int half = std::min(6, static_cast<int>(bit_px) - 1);  // stay on the white border
    auto blackness = [&](int u) {
      return (double(kPadWhite) - image[v][u]) / (kPadWhite - kTagBlack);
    };
    const int l0 = static_cast<int>(left.get_u()) - half,
              l1 = static_cast<int>(left.get_u()) + half;
    double sum = 0.0;
    for (int u = l0; u <= l1; ++u) sum += blackness(u);
    EXPECT_NEAR(l1 + 0.5 - sum, left.get_u(), 0.05)
        << "height " << view.height << " tilt " << view.tilt_deg;
    const int r0 = static_cast<int>(right.get_u()) - half,
              r1 = static_cast<int>(right.get_u()) + half;
    sum = 0.0;
    for (int u = r0; u <= r1; ++u) sum += blackness(u);
    EXPECT_NEAR(r0 - 0.5 + sum, right.get_u(), 0.05)
        << "height " << view.height << " tilt " << view.tilt_deg;
  }
}

TEST_F(PaperTag, DetectedCloseAt0p5m) {
  const vpHomogeneousMatrix cMp = cameraInPad(0.5, 0.0, 0.3).inverse();
  const auto dets = renderAndDetect(cMp);
  ASSERT_EQ(dets.size(), 1u);
  expectPoseNear(cMp * renderer_.tagToPad(0), dets[0].cMt, 0.01, 1.0);
}

TEST_F(PaperTag, DetectedFarAt8m) {
  const vpHomogeneousMatrix cMp = cameraInPad(8.0, 5.0 * kDeg, 0.7, -0.5, 0.8).inverse();
  const auto dets = renderAndDetect(cMp);
  ASSERT_EQ(dets.size(), 1u);
  const vpImagePoint expected = project(camera_.intrinsics(), cMp, 0.0, 0.0);
  EXPECT_LT(vpImagePoint::distance(expected, dets[0].centre), 0.5);
  // ~18 px across: the pose is coarse, but must still be about right.
  expectPoseNear(cMp * renderer_.tagToPad(0), dets[0].cMt, 0.25, 10.0);
}

TEST_F(PaperTag, RaisedPadOverGroundStillMatches) {
  // Pad 0.5 m above the ground; the ground is its own plane, anchored to the world.
  const vpHomogeneousMatrix wMp(3.0, -2.0, 0.5, 0, 0, 0.4);
  const vpHomogeneousMatrix pMc = cameraInPad(2.0, 15.0 * kDeg, 1.0);
  const vpHomogeneousMatrix cMw = (wMp * pMc).inverse();
  const vpHomogeneousMatrix cMp = pMc.inverse();
  vpImage<unsigned char> image(480, 640);
  renderer_.render(camera_.intrinsics(), cMp, cMw, image);
  const auto dets = detect(image, camera_.intrinsics(), board_);
  ASSERT_EQ(dets.size(), 1u);
  expectPoseNear(cMp * renderer_.tagToPad(0), dets[0].cMt, 0.01, 1.0);
}

TEST_F(PaperTag, VeryCloseFillsTheImageWithPadAndDoesNotCrash) {
  // At 0.3 m the printed tag (0.475 m) overflows the 0.64 x 0.48 m view: only the pad's
  // two grey levels (and their blend across bit edges) may appear, never sky.
  vpImage<unsigned char> image(480, 640);
  renderer_.render(camera_.intrinsics(), cameraInPad(0.3, 0.0, 0.0).inverse(), image);
  int black = 0, white = 0;
  for (unsigned i = 0; i < image.getSize(); ++i) {
    const unsigned char v = image.bitmap[i];
    EXPECT_TRUE(v >= kTagBlack && v <= kPadWhite) << "pixel " << i << " = " << int(v);
    black += v == kTagBlack;
    white += v == kPadWhite;
    if (v < kTagBlack || v > kPadWhite) break;
  }
  EXPECT_GT(black, 10000);
  EXPECT_GT(white, 10000);
  for (const Detection& d : detect(image, camera_.intrinsics(), board_)) EXPECT_EQ(d.id, 0);
}

TEST_F(PaperTag, PartlyOutOfViewIsNotDetectedAndFullyOutShowsTexturedGround) {
  // Tag centre on the image's left edge: half the tag is cut off.
  const double edge_x = (camera_.intrinsics().get_u0() + 0.5) / camera_.intrinsics().get_px() * 2.0;
  vpImage<unsigned char> image(480, 640);
  renderer_.render(camera_.intrinsics(), cameraInPad(2.0, 0.0, 0.0, edge_x, 0.0).inverse(), image);
  EXPECT_TRUE(detect(image, camera_.intrinsics(), board_).empty());

  // 20 m away: only ground. It must be textured (not a flat fill) and never sky.
  renderer_.render(camera_.intrinsics(), cameraInPad(3.0, 0.0, 0.0, 20.0, 0.0).inverse(), image);
  double sum = 0, sum2 = 0;
  for (unsigned i = 0; i < image.getSize(); ++i) {
    sum += image.bitmap[i];
    sum2 += double(image.bitmap[i]) * image.bitmap[i];
  }
  const double mean = sum / image.getSize();
  const double std = std::sqrt(sum2 / image.getSize() - mean * mean);
  EXPECT_GT(std, 5.0);
  EXPECT_GT(mean, 60.0);
  EXPECT_LT(mean, 170.0);
  EXPECT_TRUE(detect(image, camera_.intrinsics(), board_).empty());
}

TEST_F(PaperTag, GrazingViewShowsHorizonAndBelowPlaneShowsSky) {
  // Optical axis horizontal, 3 m up: the horizon is the row v0, sky above, ground below.
  vpImage<unsigned char> image(480, 640);
  const vpHomogeneousMatrix pMc =
      vpHomogeneousMatrix(0, -10, 3, 0, 0, 0) * vpHomogeneousMatrix(0, 0, 0, -M_PI / 2, 0, 0);
  renderer_.render(camera_.intrinsics(), pMc.inverse(), image);
  for (unsigned j = 0; j < image.getWidth(); ++j) {
    EXPECT_EQ(image[0][j], kSkyGrey);
    EXPECT_EQ(image[230][j], kSkyGrey);
  }
  int ground = 0;
  for (unsigned j = 0; j < image.getWidth(); ++j) ground += image[479][j] != kSkyGrey;
  EXPECT_GT(ground, 600);

  // Low over the pad's centre, looking level: half the pad lies behind the camera
  // (its projection is unbounded); the bottom rows still see the pad's white margin.
  const vpHomogeneousMatrix low =
      vpHomogeneousMatrix(0, 0.05, 0.15, 0, 0, 0) * vpHomogeneousMatrix(0, 0, 0, -M_PI / 2, 0, 0);
  renderer_.render(camera_.intrinsics(), low.inverse(), image);
  EXPECT_EQ(image[479][320], kPadWhite);
  EXPECT_EQ(image[0][320], kSkyGrey);

  // Camera under the pad plane, looking up: neither textured side is visible.
  renderer_.render(camera_.intrinsics(), cameraInPad(-2.0, 0.0, 0.0).inverse(), image);
  for (unsigned i = 0; i < image.getSize(); ++i) ASSERT_EQ(image.bitmap[i], kSkyGrey);
}

TEST(PadRendererBoard, AllTagsDetectedAtTheirImagePositions) {
  Board board;
  board.pad_size = 0.8;
  board.tags = {{0, 0.38, 0.0, 0.0},
                {1, 0.10, 0.31, 0.31},
                {2, 0.10, -0.31, 0.31},
                {3, 0.10, -0.31, -0.31},
                {4, 0.10, 0.31, -0.31}};
  const PadRenderer renderer(board);
  const CameraModel camera = paperCamera();
  for (double tilt : {0.0, 20.0 * kDeg}) {
    const vpHomogeneousMatrix cMp = cameraInPad(1.5, tilt, 0.5).inverse();
    const auto dets = detect(renderNoisy(renderer, camera, cMp, 3), camera.intrinsics(), board);
    ASSERT_EQ(dets.size(), board.tags.size()) << "tilt " << tilt;
    std::vector<int> seen(board.tags.size(), 0);
    for (const Detection& d : dets) {
      ASSERT_GE(d.id, 0);
      ASSERT_LT(d.id, 5);
      ++seen[d.id];
      const BoardTag& t = board.tags[d.id];
      const vpImagePoint expected = project(camera.intrinsics(), cMp, t.x, t.y);
      EXPECT_LT(vpImagePoint::distance(expected, d.centre), 0.5) << "tag " << d.id;
      // Orientation accuracy falls with the tag's size in pixels (20 px for 0.1 m).
      expectPoseNear(cMp * renderer.tagToPad(d.id), d.cMt, 0.02, 2.0 * 0.38 / t.size);
    }
    for (int n : seen) EXPECT_EQ(n, 1);
  }
}

TEST(PadRendererBoard, RejectsBadBoardsAndPoses) {
  Board b = paperBoard();
  b.family = "tag99h1";
  EXPECT_THROW(PadRenderer{b}, std::invalid_argument);
  b = paperBoard();
  b.tags[0].id = 587;  // tag36h11 has 587 codes: 0..586
  EXPECT_THROW(PadRenderer{b}, std::invalid_argument);
  b = paperBoard();
  b.tags[0].size = 0.5;  // printed 0.625 m > the 0.6 m pad
  EXPECT_THROW(PadRenderer{b}, std::invalid_argument);
  b = paperBoard();
  b.tags.push_back({1, 0.1, 0.1, 0.0});  // overlaps tag 0
  EXPECT_THROW(PadRenderer{b}, std::invalid_argument);
  b.pad_size = 1.0;
  b.tags = {{3, 0.1, 0.3, 0.3}, {3, 0.1, -0.3, -0.3}};  // the same id twice
  EXPECT_THROW(PadRenderer{b}, std::invalid_argument);
  b.tags[1].id = 4;
  EXPECT_NO_THROW(PadRenderer{b});
  b = paperBoard();
  b.tags[0].size = NAN;
  EXPECT_THROW(PadRenderer{b}, std::invalid_argument);

  const PadRenderer renderer{paperBoard()};
  vpImage<unsigned char> image(48, 64);
  vpHomogeneousMatrix bad = cameraInPad(2.0, 0.0, 0.0).inverse();
  bad[0][3] = NAN;
  EXPECT_THROW(renderer.render(paperCamera().intrinsics(), bad, image), std::invalid_argument);
  EXPECT_THROW(renderer.tagToPad(1), std::out_of_range);
}

TEST(PadRendererBoard, TagFrameConvention) {
  // The tag frame's x runs along pad +x, y along pad -y, z into the pad.
  Board board = paperBoard();
  board.tags = {{7, 0.2, 0.1, -0.05}};
  const PadRenderer renderer(board);
  const vpHomogeneousMatrix pMt = renderer.tagToPad(0);
  EXPECT_NEAR(pMt[0][0], 1.0, 1e-12);
  EXPECT_NEAR(pMt[1][1], -1.0, 1e-12);
  EXPECT_NEAR(pMt[2][2], -1.0, 1e-12);
  EXPECT_NEAR(pMt[0][3], 0.1, 1e-12);
  EXPECT_NEAR(pMt[1][3], -0.05, 1e-12);
}

}  // namespace
}  // namespace landing_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
