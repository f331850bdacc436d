#include "uwb_localizer/anchor_geometry.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace uwb_localizer {

const char* toString(AnchorLayout layout) {
  switch (layout) {
    case AnchorLayout::kSinglePoint:
      return "single point";
    case AnchorLayout::kCollinear:
      return "collinear";
    case AnchorLayout::kCoplanar:
      return "coplanar";
    case AnchorLayout::kVolume:
      return "volume";
  }
  return "unknown";
}

AnchorGeometry analyzeAnchorGeometry(const std::vector<Eigen::Vector3d>& anchors,
                                     double tolerance) {
  AnchorGeometry geometry;
  if (anchors.empty()) return geometry;
  const double n = static_cast<double>(anchors.size());
  for (const auto& a : anchors) geometry.centroid += a;
  geometry.centroid /= n;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& a : anchors) {
    const Eigen::Vector3d d = a - geometry.centroid;
    scatter += d * d.transpose();
  }
  // Eigenvalues come in increasing order; the axes are wanted by decreasing spread.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter / n);
  int flat_axes = 0;
  for (int k = 0; k < 3; ++k) {
    geometry.axes.col(k) = eig.eigenvectors().col(2 - k);
    geometry.spread(k) = std::sqrt(std::max(0.0, eig.eigenvalues()(2 - k)));
    if (geometry.spread(k) <= tolerance) ++flat_axes;
  }
  if (geometry.axes(2, 2) < 0.0) geometry.axes.col(2) = -geometry.axes.col(2);
  static const AnchorLayout kByFlatAxes[] = {AnchorLayout::kVolume, AnchorLayout::kCoplanar,
                                             AnchorLayout::kCollinear, AnchorLayout::kSinglePoint};
  geometry.layout = kByFlatAxes[flat_axes];
  return geometry;
}

}  // namespace uwb_localizer
