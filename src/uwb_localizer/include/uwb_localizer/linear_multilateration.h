// Closed-form multilateration by the paper's linearisation (eq. 2-7): every sphere
// (x-X_i)^2+(y-Y_i)^2+(z-Z_i)^2 = d_i^2 becomes linear in z_a = [x y z R] with
// R = x^2+y^2+z^2 treated as a fourth unknown, solved by weighted least squares.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "uwb_localizer/anchor_geometry.h"
#include "uwb_localizer/range_measurement.h"

namespace uwb_localizer {

struct LinearSolution {
  bool valid = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // First-order covariance of `position` from (G_a^T Q^-1 G_a)^-1, m^2.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// Paper eq. 7 for anchors spanning a volume (needs >= 4 anchors, `geometry.layout` kVolume).
LinearSolution solvePaperWls(const std::vector<RangeMeasurement>& measurements,
                             const AnchorGeometry& geometry);

// The same linearisation written in the anchors' plane for a coplanar layout (>= 3 anchors):
// unknowns [u v R'] in plane coordinates, R' = u^2+v^2+w^2, so the out-of-plane offset is
// only known up to sign: |w| = sqrt(R' - u^2 - v^2). Returns the two mirror candidates,
// [0] on the +normal side (the side of +z for a non-vertical plane) and [1] on the other.
// (Their covariance is left to the caller: near the plane it is dominated by the sign
// ambiguity, which no linear covariance describes.)
struct PlanarSolution {
  bool valid = false;
  Eigen::Vector3d candidates[2];
};
PlanarSolution solvePlanarWls(const std::vector<RangeMeasurement>& measurements,
                              const AnchorGeometry& geometry);

// Variance of d^2 for a range d with 1-sigma s: (d+n)^2 = d^2 + 2dn + n^2, so
// var = 4 d^2 s^2 + 2 s^4 (the paper's Q to first order, kept positive at d = 0).
double squaredRangeVariance(double range, double sigma);

}  // namespace uwb_localizer
