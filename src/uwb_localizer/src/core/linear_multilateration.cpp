#include "uwb_localizer/linear_multilateration.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace uwb_localizer {

double squaredRangeVariance(double range, double sigma) {
  const double s2 = sigma * sigma;
  return 4.0 * range * range * s2 + 2.0 * s2 * s2;
}

// Coordinates are taken relative to the anchors' centroid before forming eq. 6. Because R is
// a free unknown, moving the origin is an affine change of z_a under which the WLS estimate
// of eq. 7 is unchanged; it only keeps G_a^T Q^-1 G_a well scaled when the anchors are far
// from the origin.
LinearSolution solvePaperWls(const std::vector<RangeMeasurement>& measurements,
                             const AnchorGeometry& geometry) {
  LinearSolution solution;
  if (measurements.size() < 4 || geometry.layout != AnchorLayout::kVolume) return solution;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();  // G_a^T Q^-1 G_a
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();     // G_a^T Q^-1 h
  for (const auto& m : measurements) {
    const Eigen::Vector3d a = m.anchor - geometry.centroid;
    // Row i of G_a and element i of h (eq. 6), from eq. 3: d_i^2 = K_i - 2 a_i.x + R.
    const Eigen::Vector4d g(-2.0 * a.x(), -2.0 * a.y(), -2.0 * a.z(), 1.0);
    const double h = m.range * m.range - a.squaredNorm();
    // Q diagonal: independent ranges, var(d_i^2) ~ 4 d_i^2 sigma_i^2.
    const double w = 1.0 / squaredRangeVariance(m.range, m.sigma);
    normal.noalias() += w * g * g.transpose();
    rhs.noalias() += w * h * g;
  }
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return solution;
  const Eigen::Matrix4d covariance = ldlt.solve(Eigen::Matrix4d::Identity());  // eq. 7
  const Eigen::Vector4d za = covariance * rhs;
  if (!za.allFinite() || !covariance.allFinite()) return solution;
  solution.position = geometry.centroid + za.head<3>();
  solution.covariance = covariance.topLeftCorner<3, 3>();
  solution.valid = true;
  return solution;
}

PlanarSolution solvePlanarWls(const std::vector<RangeMeasurement>& measurements,
                              const AnchorGeometry& geometry) {
  PlanarSolution solution;
  if (measurements.size() < 3 || geometry.layout != AnchorLayout::kCoplanar) return solution;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& m : measurements) {
    const Eigen::Vector3d q = geometry.axes.transpose() * (m.anchor - geometry.centroid);
    // Eq. 3 in plane coordinates (anchor at (q_x, q_y, 0)): d^2 = q_x^2 + q_y^2
    // - 2 q_x u - 2 q_y v + R', R' = u^2 + v^2 + w^2.
    const Eigen::Vector3d g(-2.0 * q.x(), -2.0 * q.y(), 1.0);
    const double h = m.range * m.range - q.head<2>().squaredNorm();
    const double w = 1.0 / squaredRangeVariance(m.range, m.sigma);
    normal.noalias() += w * g * g.transpose();
    rhs.noalias() += w * h * g;
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return solution;
  const Eigen::Vector3d uvr = ldlt.solve(rhs);
  if (!uvr.allFinite()) return solution;
  // Noise can push R' below u^2 + v^2 for a tag near the plane: the nearest real solution
  // is then in the plane.
  const double offset = std::sqrt(std::max(0.0, uvr.z() - uvr.head<2>().squaredNorm()));
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d local(uvr.x(), uvr.y(), side == 0 ? offset : -offset);
    solution.candidates[side] = geometry.centroid + geometry.axes * local;
  }
  solution.valid = true;
  return solution;
}

}  // namespace uwb_localizer
