// Per-anchor range biases (uncalibrated antenna delays: real two-way ranges read 0.1-0.35 m
// long) estimated online as slowly varying states, with the position of each epoch
// eliminated as a nuisance.
//
// Each fix leaves whitened residuals y = S (d - b_hat - |p_hat - a|) (S = diag(1 / sigma));
// to first order y = A dp + S db + n, A the whitened Jacobian of the ranges (and of the
// height, which has no bias) with respect to the position. The fix absorbs what the
// position can explain, so only the part of y orthogonal to A's columns carries bias
// information: with N an orthonormal basis of that complement, z = N^T y = N^T S db + N^T n,
// N^T n ~ N(0, I). A Kalman update on db with this z is exact to first order; a random walk
// lets the biases drift (temperature). A common bias is observable (ranges all long cannot
// be a position), a single epoch of m ranges gives only m - 3 constraints, and motion through
// the anchors' field fills in the rest: observable() says which anchors have been learnt.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace uwb_localizer {

// One epoch's fit, linearised at the fix and whitened: row k is a range to anchor
// `anchors[k]` (u^T / sigma, residual / sigma), or the height (anchor -1, e_z^T / sigma_h).
struct WhitenedEpoch {
  Eigen::MatrixXd jacobian;    // m x 3
  Eigen::VectorXd residuals;   // m: (measured - bias - predicted) / sigma
  std::vector<int> anchors;    // m
  std::vector<double> sigmas;  // m, m
};

struct RangeBiasOptions {
  double prior_std = 0.3;      // m, 1-sigma of a bias before any data (around the anchor file's)
  double random_walk = 0.002;  // m/sqrt(s), drift of a bias
  // An update whose normalised innovation exceeds the chi-square quantile of this one-sided
  // Gaussian threshold is skipped (an NLOS range the outlier test let through).
  double gate_sigma = 5.0;
  // A bias counts as observed once its std is below this share of prior_std.
  double observed_ratio = 0.5;
};

class RangeBiasEstimator {
 public:
  RangeBiasEstimator() = default;
  // `initial`: one bias per anchor (m), e.g. from a calibrated anchors file.
  RangeBiasEstimator(const Eigen::VectorXd& initial, const RangeBiasOptions& options);

  int size() const { return static_cast<int>(bias_.size()); }
  double bias(int anchor) const { return bias_(anchor); }
  double stddev(int anchor) const;
  bool observed(int anchor) const;
  const Eigen::VectorXd& biases() const { return bias_; }
  const Eigen::MatrixXd& covariance() const { return covariance_; }

  // Grows the covariance by the random walk up to time t (s); a t not after the last is a no-op.
  void predict(double t);

  // Learns from one epoch. Returns false (no change) when the epoch has no redundancy
  // (m <= 3) or fails the gate.
  bool update(const WhitenedEpoch& epoch);

  // Restores the initial biases and prior covariance (the clock went back).
  void reset();

 private:
  // S_b (m x anchors): row k has 1 / sigma_k at column anchors[k], zero for the height.
  Eigen::MatrixXd biasJacobian(const WhitenedEpoch& epoch) const;

  RangeBiasOptions options_;
  Eigen::VectorXd initial_;
  Eigen::VectorXd bias_;
  Eigen::MatrixXd covariance_;
  double t_ = 0.0;
  bool timed_ = false;
};

}  // namespace uwb_localizer
