#include "uwb_localizer/ml_refinement.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace uwb_localizer {

double rangeChi2(const std::vector<RangeMeasurement>& measurements, const Eigen::Vector3d& position,
                 const HeightMeasurement* height) {
  double chi2 = 0.0;
  if (height) {
    const double r = (position.z() - height->z) / height->sigma;
    chi2 += r * r;
  }
  for (const auto& m : measurements) {
    const double r = ((position - m.anchor).norm() - m.range) / m.sigma;
    chi2 += r * r;
  }
  return chi2;
}

MlSolution refineMaximumLikelihood(const std::vector<RangeMeasurement>& measurements,
                                   const Eigen::Vector3d& start, const MlOptions& options,
                                   const HeightMeasurement* height) {
  MlSolution solution;
  solution.position = start;
  solution.chi2 = rangeChi2(measurements, start, height);
  // Levenberg-Marquardt on the Newton system. Gauss-Newton's J^T J (the Fisher information
  // at the current point) alone converges only linearly along directions the anchors barely
  // observe (z for nearly coplanar anchors), where the ranges' curvature term
  // sum_i r_i (I - u_i u_i^T) / (rho_i sigma_i) is not negligible against it; the full Hessian
  // is used whenever it is positive definite. The damping lambda * diag keeps steps sane.
  double lambda = 1e-4;
  for (int it = 0; it < options.max_iterations; ++it) {
    solution.iterations = it + 1;
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d curvature = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const auto& m : measurements) {
      const Eigen::Vector3d d = solution.position - m.anchor;
      const double norm = d.norm();
      if (!(norm > 1e-9)) continue;  // gradient undefined exactly at an anchor
      const Eigen::Vector3d u = d / norm;
      const Eigen::Vector3d j = u / m.sigma;
      const double r = (norm - m.range) / m.sigma;
      jtj.noalias() += j * j.transpose();
      jtr.noalias() += r * j;
      curvature.noalias() +=
          r / (norm * m.sigma) * (Eigen::Matrix3d::Identity() - u * u.transpose());
    }
    if (height) {
      // Linear in z: no curvature term.
      const double r = (solution.position.z() - height->z) / height->sigma;
      jtj(2, 2) += 1.0 / (height->sigma * height->sigma);
      jtr.z() += r / height->sigma;
    }
    const Eigen::Matrix3d newton = jtj + curvature;
    const Eigen::LDLT<Eigen::Matrix3d> newton_ldlt(newton);
    const Eigen::Matrix3d& hessian = newton_ldlt.info() == Eigen::Success &&
                                             newton_ldlt.isPositive() &&
                                             (newton_ldlt.vectorD().array() > 0.0).all()
                                         ? newton
                                         : jtj;
    bool accepted = false, converged = false;
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    while (lambda < 1e10) {
      Eigen::Matrix3d damped = hessian;
      damped.diagonal() += lambda * (hessian.diagonal().array().abs() + 1e-12).matrix();
      step = damped.ldlt().solve(-jtr);
      if (!step.allFinite()) break;
      const Eigen::Vector3d trial = solution.position + step;
      const double chi2 = rangeChi2(measurements, trial, height);
      if (chi2 <= solution.chi2) {
        converged = solution.chi2 - chi2 <= options.cost_tolerance * (1.0 + chi2);
        solution.position = trial;
        solution.chi2 = chi2;
        lambda = std::max(lambda * 0.1, 1e-9);
        accepted = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!accepted || converged || step.norm() < options.step_tolerance) break;
  }
  return solution;
}

}  // namespace uwb_localizer
