// Maximum-likelihood fix: Levenberg-Marquardt on the range residuals
// r_i = (|p - a_i| - d_i) / sigma_i and, when a height is measured, r_h = (z - h) / sigma_h,
// started from a closed-form solution.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "uwb_localizer/range_measurement.h"

namespace uwb_localizer {

struct MlOptions {
  int max_iterations = 20;
  double step_tolerance = 1e-5;  // m: stop when an accepted step is shorter
  // Stop when an accepted step lowers chi2 by less than this share of it (near the minimum
  // Gauss-Newton converges quadratically, so this costs no accuracy at range noise scale).
  double cost_tolerance = 1e-10;
};

struct MlSolution {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double chi2 = 0.0;  // sum of squared normalised residuals at `position`
  int iterations = 0;
};

// `height` (may be null): a measured height, one more residual of the fit.
MlSolution refineMaximumLikelihood(const std::vector<RangeMeasurement>& measurements,
                                   const Eigen::Vector3d& start, const MlOptions& options,
                                   const HeightMeasurement* height = nullptr);

// Sum of squared normalised range residuals at `position`, plus the height's when given.
double rangeChi2(const std::vector<RangeMeasurement>& measurements, const Eigen::Vector3d& position,
                 const HeightMeasurement* height = nullptr);

}  // namespace uwb_localizer
