#include "tag_servo/tag_detector.h"

#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/vision/vpPose.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "tag_servo/frames.h"

namespace tag_servo {

std::string DetectorConfig::invalidReason() const {
  try {
    familyFromName(family);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (!(decimate >= 1.0) || !std::isfinite(decimate)) return "decimate must be >= 1";
  if (!(quad_sigma >= 0.0) || !std::isfinite(quad_sigma)) return "quad_sigma must be >= 0";
  if (threads < 1) return "threads must be >= 1";
  return "";
}

vpDetectorAprilTag::vpAprilTagFamily familyFromName(const std::string& name) {
  static const std::map<std::string, vpDetectorAprilTag::vpAprilTagFamily> kFamilies = {
    {"tag36h11", vpDetectorAprilTag::TAG_36h11},
    {"tag25h9", vpDetectorAprilTag::TAG_25h9},
    {"tag16h5", vpDetectorAprilTag::TAG_16h5},
    {"tagCircle21h7", vpDetectorAprilTag::TAG_CIRCLE21h7},
  // ViSP built without its "big" families (Debian's 3.5 is) accepts TAG_STANDARD41h12
  // and then finds nothing in any image, printing a line per image: refuse it here.
#if defined(VISP_HAVE_APRILTAG_BIG_FAMILY)
    {"tagStandard41h12", vpDetectorAprilTag::TAG_STANDARD41h12},
#endif
  };
  const auto it = kFamilies.find(name);
  if (it == kFamilies.end()) {
    std::string known;
    for (const auto& family : kFamilies) known += (known.empty() ? "" : ", ") + family.first;
    throw std::invalid_argument("unknown tag family '" + name + "' (this ViSP detects " + known +
                                ")");
  }
  return it->second;
}

double reprojectionRms(const CameraModel& cam, const vpHomogeneousMatrix& cMt,
                       const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector2d>& pixels) {
  double sum = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const vpColVector p = cMt * vpColVector({points[i].x(), points[i].y(), points[i].z(), 1.0});
    if (!(p[2] > 0.0)) return std::numeric_limits<double>::infinity();
    sum += (cam.project({p[0], p[1], p[2]}) - pixels[i]).squaredNorm();
  }
  return std::sqrt(sum / std::max<std::size_t>(1, points.size()));
}

vpHomogeneousMatrix refinePose(const CameraModel& cam, const vpHomogeneousMatrix& cMo,
                               const std::vector<Eigen::Vector3d>& points,
                               const std::vector<Eigen::Vector2d>& pixels) {
  const vpCameraParameters vcam = toVisp(cam);
  vpPose pose;
  for (std::size_t i = 0; i < points.size(); ++i) {
    vpPoint pt(points[i].x(), points[i].y(), points[i].z());
    double x = 0.0, y = 0.0;
    vpPixelMeterConversion::convertPoint(vcam, pixels[i].x(), pixels[i].y(), x, y);
    pt.set_x(x);
    pt.set_y(y);
    pose.addPoint(pt);
  }
  vpHomogeneousMatrix refined = cMo;
  try {
    pose.computePose(vpPose::VIRTUAL_VS, refined);
  } catch (const vpException&) {
    return cMo;  // keep the unrefined solution; its residual says how good it is
  }
  return refined;
}

vpHomogeneousMatrix mirroredAboutLineOfSight(const vpHomogeneousMatrix& cMt) {
  const Eigen::Isometry3d T = toEigen(cMt);
  const Eigen::Vector3d ray = T.translation().normalized();
  const Eigen::Vector3d n = T.linear().col(2);
  const Eigen::Vector3d mirrored = 2.0 * n.dot(ray) * ray - n;
  Eigen::Isometry3d M = T;
  M.linear() = Eigen::Quaterniond::FromTwoVectors(n, mirrored).toRotationMatrix() * T.linear();
  return toVisp(M);
}

TagDetector::TagDetector(const DetectorConfig& config) : config_(config) {
  const std::string why = config.invalidReason();
  if (!why.empty()) throw std::invalid_argument("detector: " + why);
  // Orthogonal iteration returns both planar solutions (cMo, cMo2) with their errors.
  detector_ = std::make_unique<vpDetectorAprilTag>(
      familyFromName(config.family), vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION);
  detector_->setAprilTagQuadSigma(static_cast<float>(config.quad_sigma));
  detector_->setAprilTagNbThreads(config.threads);
  detector_->setAprilTagRefineEdges(config.refine_edges);
  // Tag frame z into the tag (libapriltag's convention, the one landing_geometry::Board::tagToPad
  // and landing_sim's renderer use); ViSP's default turns it 180 deg about x.
  detector_->setZAlignedWithCameraAxis(true);
}

std::vector<TagObservation> TagDetector::detect(const vpImage<unsigned char>& image,
                                                const CameraModel* camera,
                                                const std::map<int, double>& sizes,
                                                const Roi& roi_in, double decimate) {
  std::vector<TagObservation> out;
  const int w = static_cast<int>(image.getWidth());
  const int h = static_cast<int>(image.getHeight());
  if (w == 0 || h == 0) return out;

  Roi roi = roi_in;
  if (!roi.fullFrame()) {
    const int x0 = std::clamp(roi.x, 0, w), y0 = std::clamp(roi.y, 0, h);
    const int x1 = std::clamp(roi.x + roi.width, 0, w), y1 = std::clamp(roi.y + roi.height, 0, h);
    roi = Roi{x0, y0, x1 - x0, y1 - y0};
    if (roi.width < 8 || roi.height < 8) return out;
  }
  const bool cropped = !roi.fullFrame() && (roi.width < w || roi.height < h);
  if (cropped) {
    crop_.resize(roi.height, roi.width);
    for (int r = 0; r < roi.height; ++r) {
      std::memcpy(crop_[r], image[roi.y + r] + roi.x, roi.width);
    }
  }
  const vpImage<unsigned char>& searched = cropped ? crop_ : image;
  const double ox = cropped ? roi.x : 0.0, oy = cropped ? roi.y : 0.0;
  detector_->setAprilTagQuadDecimate(
      static_cast<float>(decimate > 0.0 ? decimate : config_.decimate));
  if (!detector_->detect(searched)) return out;

  const bool can_pose = camera != nullptr && camera->valid();
  // libapriltag puts the centre of pixel (0, 0) at (0.5, 0.5), ROS and ViSP at (0, 0):
  // corners are shifted by half a pixel, and the detector's own pose (which uses its
  // unshifted corners) gets the principal point shifted the other way. The crop's
  // camera also has its principal point moved by the ROI origin.
  constexpr double kHalfPixel = 0.5;
  const vpCameraParameters crop_cam =
      can_pose ? vpCameraParameters(camera->fx, camera->fy, camera->cx + kHalfPixel - ox,
                                    camera->cy + kHalfPixel - oy)
               : vpCameraParameters();
  const std::vector<int> ids = detector_->getTagsId();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    TagObservation obs;
    obs.id = ids[i];
    std::vector<vpImagePoint> poly = detector_->getPolygon(i);
    if (poly.size() != 4) continue;
    std::vector<Eigen::Vector2d> raw(4);
    for (int k = 0; k < 4; ++k) {
      raw[k] = {poly[k].get_u() + ox - kHalfPixel, poly[k].get_v() + oy - kHalfPixel};
      obs.corners_raw[k] = raw[k];
    }
    const std::vector<Eigen::Vector2d> ideal = can_pose ? camera->undistort(raw) : raw;
    std::copy(ideal.begin(), ideal.end(), obs.corners.begin());

    auto size_it = sizes.find(obs.id);
    if (size_it == sizes.end()) size_it = sizes.find(kAnyTagId);
    if (size_it != sizes.end()) {
      obs.size = size_it->second;
      const auto pts = detector_->getTagsPoints3D({obs.id}, {{obs.id, obs.size}});
      std::vector<Eigen::Vector3d> points(4);
      for (int k = 0; k < 4; ++k) {
        points[k] = {pts[0][k].get_oX(), pts[0][k].get_oY(), pts[0][k].get_oZ()};
        obs.points_tag[k] = points[k];
      }
      vpHomogeneousMatrix c_m_t1, c_m_t2;
      double err1 = -1.0, err2 = -1.0;
      if (can_pose && detector_->getPose(i, obs.size, crop_cam, c_m_t1, &c_m_t2, &err1, &err2)) {
        // ViSP returns the second orthogonal-iteration minimum when apriltag finds one,
        // else a copy of the first; seed it then from the first mirrored about the
        // line of sight, where the planar ambiguity puts it.
        const bool distinct =
            std::isfinite(err2) && err2 >= 0.0 && rotationDistance(c_m_t1, c_m_t2) > 1e-9;
        if (!distinct) c_m_t2 = mirroredAboutLineOfSight(c_m_t1);
        for (const auto* cand : {&c_m_t1, &c_m_t2}) {
          if (!((*cand)[2][3] > 0.0)) continue;  // behind the camera: not a solution
          PoseCandidate pc;
          pc.cMt = refinePose(*camera, *cand, points, ideal);
          pc.residual_px = reprojectionRms(*camera, pc.cMt, points, ideal);
          if (!std::isfinite(pc.residual_px)) continue;
          // Both solutions may converge to the same pose when the view is oblique.
          if (!obs.candidates.empty() &&
              translationDistance(obs.candidates[0].cMt, pc.cMt) < 1e-6 &&
              rotationDistance(obs.candidates[0].cMt, pc.cMt) < 1e-6) {
            continue;
          }
          obs.candidates.push_back(pc);
        }
        std::sort(obs.candidates.begin(), obs.candidates.end(),
                  [](const PoseCandidate& a, const PoseCandidate& b) {
                    return a.residual_px < b.residual_px;
                  });
      }
    }
    out.push_back(obs);
  }
  return out;
}

}  // namespace tag_servo
