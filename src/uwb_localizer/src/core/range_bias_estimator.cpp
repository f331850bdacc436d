#include "uwb_localizer/range_bias_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>

#include "uwb_localizer/localizer.h"

namespace uwb_localizer {

RangeBiasEstimator::RangeBiasEstimator(const Eigen::VectorXd& initial,
                                       const RangeBiasOptions& options)
    : options_(options), initial_(initial) {
  reset();
}

void RangeBiasEstimator::reset() {
  bias_ = initial_;
  covariance_ = Eigen::MatrixXd::Identity(initial_.size(), initial_.size()) *
                (options_.prior_std * options_.prior_std);
  timed_ = false;
}

double RangeBiasEstimator::stddev(int anchor) const {
  return std::sqrt(std::max(covariance_(anchor, anchor), 0.0));
}

bool RangeBiasEstimator::observed(int anchor) const {
  return stddev(anchor) < options_.observed_ratio * options_.prior_std;
}

void RangeBiasEstimator::predict(double t) {
  if (timed_ && t > t_) {
    const double dt = t - t_;
    covariance_.diagonal().array() += options_.random_walk * options_.random_walk * dt;
    // Never less certain than before any data.
    const double prior = options_.prior_std * options_.prior_std;
    covariance_.diagonal() = covariance_.diagonal().cwiseMin(prior);
  }
  if (!timed_ || t > t_) t_ = t;
  timed_ = true;
}

Eigen::MatrixXd RangeBiasEstimator::biasJacobian(const WhitenedEpoch& epoch) const {
  const int m = static_cast<int>(epoch.anchors.size());
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(m, size());
  for (int k = 0; k < m; ++k) {
    if (epoch.anchors[k] >= 0) s(k, epoch.anchors[k]) = 1.0 / epoch.sigmas[k];
  }
  return s;
}

bool RangeBiasEstimator::update(const WhitenedEpoch& epoch) {
  const int m = static_cast<int>(epoch.anchors.size());
  if (m <= 3 || size() == 0) return false;
  // N: the orthonormal complement of the Jacobian's columns (full QR, columns 3..m-1).
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(epoch.jacobian);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd n = q.rightCols(m - 3);
  const Eigen::VectorXd z = n.transpose() * epoch.residuals;
  const Eigen::MatrixXd h = n.transpose() * biasJacobian(epoch);
  const Eigen::MatrixXd innovation_cov =
      h * covariance_ * h.transpose() + Eigen::MatrixXd::Identity(m - 3, m - 3);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(innovation_cov);
  if (ldlt.info() != Eigen::Success) return false;
  const double nis = z.dot(ldlt.solve(z));
  if (!std::isfinite(nis) || nis > chi2Threshold(m - 3, options_.gate_sigma)) return false;
  const Eigen::MatrixXd gain =
      covariance_ * h.transpose() * ldlt.solve(Eigen::MatrixXd::Identity(m - 3, m - 3));
  bias_ += gain * z;
  // Joseph form: keeps the covariance symmetric positive semi-definite.
  const Eigen::MatrixXd i_kh = Eigen::MatrixXd::Identity(size(), size()) - gain * h;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + gain * gain.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
  return true;
}

}  // namespace uwb_localizer
