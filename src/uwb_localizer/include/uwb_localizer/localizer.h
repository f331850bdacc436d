// A UWB position fix from one epoch of ranges: geometry check, closed-form solution
// (paper eq. 2-7), optional maximum-likelihood refinement, outlier/NLOS rejection by a
// chi-square residual test with leave-one-out consensus, and the fix's covariance.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "uwb_localizer/anchor_geometry.h"
#include "uwb_localizer/dilution_of_precision.h"
#include "uwb_localizer/ml_refinement.h"
#include "uwb_localizer/range_measurement.h"

namespace uwb_localizer {

enum class SolverMethod { kPaperWls, kMaximumLikelihood };

// Parses "paper_wls" / "ml"; false for anything else.
bool parseSolverMethod(const std::string& name, SolverMethod* method);
const char* toString(SolverMethod method);

struct LocalizerOptions {
  SolverMethod method = SolverMethod::kMaximumLikelihood;
  MlOptions ml;
  // Anchors whose RMS spread along an axis is below this (m) are flat along it.
  double planarity_tolerance = 0.05;
  bool reject_outliers = true;
  // The residual test rejects at the chi-square quantile equivalent to this one-sided
  // Gaussian threshold (sigmas).
  double outlier_threshold_sigma = 3.0;
  int max_outliers = 2;
  // With coplanar anchors and no prior, take the mirror solution above the plane (+z).
  bool assume_above_plane = true;
  // Nearly coplanar anchors (out-of-plane spread below this share of the in-plane spread)
  // leave a second, mirrored minimum of the ML cost; ML then also starts from the mirror of
  // the linear solution.
  double mirror_check_flatness = 0.5;
  // Two minima whose chi-square differs by less than this are ambiguous. A height prior
  // always picks the side (it is independent of the ranges); the last fix only settles
  // ambiguous cases; otherwise the lower residual wins (and the fix says how it was chosen).
  double mirror_ambiguity_chi2 = 4.0;
  // Variance (m^2) reported along an unobservable direction.
  double max_variance = 1e6;
};

// What decides the side of the anchors' plane: the mirror ambiguity of a coplanar layout and
// the mirrored ML minimum of a nearly coplanar one.
struct SidePrior {
  std::optional<double> height;                  // z in the anchors' frame, m (e.g. rangefinder)
  std::optional<Eigen::Vector3d> last_position;  // the previous fix
};

enum class FixStatus {
  kOk,
  kTooFewAnchors,     // fewer than 3 ranges
  kCollinearAnchors,  // anchors on a line (or one point): position unobservable
  kAmbiguousSide,     // coplanar anchors and no way to choose the mirror side
  kInconsistent,      // residual test still fails after rejecting max_outliers ranges
  kInvalidInput,      // a non-finite or out-of-bounds value in the measurements (see solve())
  kNumericalFailure,  // non-finite result
};
const char* toString(FixStatus status);

enum class SideSource { kNotNeeded, kHeightPrior, kLastFix, kAssumedAbove, kLowerResidual };
const char* toString(SideSource source);

struct Fix {
  FixStatus status = FixStatus::kNumericalFailure;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // m^2
  std::vector<int> used;                                 // indices into the input measurements
  std::vector<int> rejected;                             // indices dropped as outliers
  AnchorLayout layout = AnchorLayout::kSinglePoint;      // of the anchors used
  // How the side of the anchors' plane was chosen, when there was a choice: always for
  // coplanar anchors, and for nearly coplanar ones when both mirror minima fit the ranges.
  SideSource side_source = SideSource::kNotNeeded;
  bool mirror_ambiguous = false;    // nearly coplanar anchors, both minima fit
  double chi2 = 0.0;                // of the used ranges at `position`
  int dof = 0;                      // used ranges minus 3
  bool consistency_tested = false;  // dof > 0, so the residual test could run
  double residual_rms = 0.0;        // m, RMS of |p - a_i| - d_i over used ranges
  DilutionOfPrecision dop;          // of the used anchors at `position`
  int iterations = 0;               // of the ML refinement (0 for paper_wls)

  bool ok() const { return status == FixStatus::kOk; }
};

// Chi-square quantile for `dof` degrees of freedom at the tail probability of a one-sided
// Gaussian `sigma` threshold (Wilson-Hilferty approximation, within ~1% for dof >= 1).
double chi2Threshold(int dof, double sigma);

// Measurements beyond these bounds are not physical (a driver's garbage) and give
// kInvalidInput, so that no square or product in the solvers can overflow (ranges of 1e307 m
// once gave an "ok" fix with an infinite residual).
constexpr double kMaxCoordinate = 1e6;  // m, |anchor coordinate| and range
constexpr double kMinSigma = 1e-9;      // m
constexpr double kMaxSigma = 1e6;       // m

class Localizer {
 public:
  explicit Localizer(const LocalizerOptions& options = LocalizerOptions());

  const LocalizerOptions& options() const { return options_; }

  // Any input is accepted; measurements with non-finite values, a coordinate or range
  // beyond kMaxCoordinate or a sigma outside [kMinSigma, kMaxSigma] give kInvalidInput
  // (screen them beforehand to solve from the rest).
  Fix solve(const std::vector<RangeMeasurement>& measurements,
            const SidePrior& prior = SidePrior()) const;

 private:
  // One solve on a subset (no rejection): position, status, chi2 (and the linear covariance
  // for paper_wls). `search_mirror`: also look for the mirrored ML minimum (see refine()).
  Fix solveSubset(const std::vector<RangeMeasurement>& all, const std::vector<int>& subset,
                  const SidePrior& prior, bool search_mirror) const;
  // Covariance, residual RMS and DOP of a chosen fix.
  void describe(const std::vector<RangeMeasurement>& all, Fix* fix) const;
  // ML from `start` and, for nearly coplanar anchors and `search_mirror`, from the mirror of
  // the minimum found; picks one of the two minima.
  MlSolution refine(const std::vector<RangeMeasurement>& measurements,
                    const AnchorGeometry& geometry, const Eigen::Vector3d& start,
                    const SidePrior& prior, bool search_mirror, Fix* fix) const;

  LocalizerOptions options_;
};

}  // namespace uwb_localizer
