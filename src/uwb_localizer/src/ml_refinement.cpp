#include "uwb_localizer/ml_refinement.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace uwb_localizer {

double rangeChi2(const std::vector<RangeMeasurement>& measurements,
                 const Eigen::Vector3d& position) {
  double chi2 = 0.0;
  for (const auto& m : measurements) {
    const double r = ((position - m.anchor).norm() - m.range) / m.sigma;
    chi2 += r * r;
  }
  return chi2;
}

MlSolution refineMaximumLikelihood(const std::vector<RangeMeasurement>& measurements,
                                   const Eigen::Vector3d& start, const MlOptions& options) {
  MlSolution solution;
  solution.position = start;
  solution.chi2 = rangeChi2(measurements, start);
  // Levenberg-Marquardt: Gauss-Newton steps on J^T J (the Fisher information at the current
  // point) damped by lambda * diag(J^T J); the damping keeps steps sane along directions the
  // anchors barely observe, e.g. z for nearly coplanar anchors.
  double lambda = 1e-4;
  for (int it = 0; it < options.max_iterations; ++it) {
    solution.iterations = it + 1;
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const auto& m : measurements) {
      const Eigen::Vector3d d = solution.position - m.anchor;
      const double norm = d.norm();
      if (!(norm > 1e-9)) continue;  // gradient undefined exactly at an anchor
      const Eigen::Vector3d j = d / (norm * m.sigma);
      const double r = (norm - m.range) / m.sigma;
      jtj.noalias() += j * j.transpose();
      jtr.noalias() += r * j;
    }
    bool accepted = false;
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    while (lambda < 1e10) {
      Eigen::Matrix3d damped = jtj;
      damped.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      step = damped.ldlt().solve(-jtr);
      if (!step.allFinite()) break;
      const Eigen::Vector3d trial = solution.position + step;
      const double chi2 = rangeChi2(measurements, trial);
      if (chi2 <= solution.chi2) {
        solution.position = trial;
        solution.chi2 = chi2;
        lambda = std::max(lambda * 0.1, 1e-9);
        accepted = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!accepted || step.norm() < options.step_tolerance) break;
  }
  return solution;
}

}  // namespace uwb_localizer
