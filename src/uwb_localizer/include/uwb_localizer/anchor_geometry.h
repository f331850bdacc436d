// Classifies an anchor layout by the dimension of its affine hull, which decides what a range
// solver can determine: 3-D hull -> unique fix; plane -> fix up to a mirror across the plane;
// line or point -> a circle/sphere of solutions (no fix).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace uwb_localizer {

enum class AnchorLayout { kSinglePoint, kCollinear, kCoplanar, kVolume };

const char* toString(AnchorLayout layout);

struct AnchorGeometry {
  AnchorLayout layout = AnchorLayout::kSinglePoint;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  // Principal axes of the anchor cloud, columns sorted by decreasing spread. For a coplanar
  // layout columns 0-1 span the plane and column 2 is its unit normal, oriented with z >= 0.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  // RMS distance of the anchors from the centroid along each axis, m.
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();
};

// `tolerance` (m): an axis along which the anchors' RMS spread is below it counts as flat.
AnchorGeometry analyzeAnchorGeometry(const std::vector<Eigen::Vector3d>& anchors, double tolerance);

}  // namespace uwb_localizer
