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

// Which side of the anchors' plane the tag is on when the ranges cannot tell: a vehicle that
// never flies below the anchors (`kAbove`), a ground robot among anchors on poles (`kBelow`),
// or no assumption (`kEither`). "Above" is the side of the plane's normal oriented to +z.
enum class PlaneSide { kEither, kAbove, kBelow };
// Parses "above" / "below" / "either"; false for anything else.
bool parsePlaneSide(const std::string& name, PlaneSide* side);
const char* toString(PlaneSide side);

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
  // The half-space the tag is known to be in; decides a mirror ambiguity the ranges (and the
  // height, when measured) leave open.
  PlaneSide plane_side = PlaneSide::kAbove;
  // Nearly coplanar anchors (out-of-plane spread below this share of the in-plane spread)
  // leave a second, mirrored minimum of the ML cost; ML then also starts from the mirror of
  // the linear solution.
  double mirror_check_flatness = 0.5;
  // Two minima whose chi-square (ranges and height) differs by less than this are a tie;
  // otherwise the lower wins (see Localizer::solve for the order of what breaks a tie).
  double mirror_ambiguity_chi2 = 4.0;
  // Variance (m^2) reported along an unobservable direction.
  double max_variance = 1e6;
};

// What the ranges of one epoch are fused with: a measured height (a residual of the fit,
// as informative as its sigma says), and the previous fix (it only breaks a tie).
struct FixAiding {
  std::optional<HeightMeasurement> height;
  std::optional<Eigen::Vector3d> last_position;  // the previous fix, m
};

enum class FixStatus {
  kOk,
  kTooFewAnchors,     // fewer than 3 ranges
  kCollinearAnchors,  // anchors on a line (or one point): position unobservable
  kAmbiguousSide,     // coplanar anchors and nothing that tells the two mirror sides apart
  kInconsistent,      // residual test still fails after rejecting max_outliers ranges
  kInvalidInput,      // a non-finite or out-of-bounds value in the measurements (see solve())
  kNumericalFailure,  // non-finite result
};
const char* toString(FixStatus status);

// How the side of the anchors' plane was chosen, in the order solve() tries them.
enum class SideSource {
  kNotNeeded,       // one minimum only
  kLikelihood,      // the minima's chi-square (ranges and height) differ by >= the threshold
  kRejectedHeight,  // the height, dropped from the fit as an outlier, still names the side
  kPlaneSide,       // a tie, decided by LocalizerOptions::plane_side
  kLastFix,         // a tie, no half-space: the side of the previous fix
  kLowerResidual,   // a tie and nothing else: the lower chi-square (nearly coplanar only)
};
const char* toString(SideSource source);

struct Fix {
  FixStatus status = FixStatus::kNumericalFailure;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // m^2
  std::vector<int> used;                                 // indices into the input measurements
  std::vector<int> rejected;                             // indices dropped as outliers
  // The height measurement was part of the fit (given, and not rejected as an outlier).
  bool height_used = false;
  bool height_rejected = false;
  AnchorLayout layout = AnchorLayout::kSinglePoint;  // of the anchors used
  // How the side of the anchors' plane was chosen, when there was a choice: always for
  // coplanar anchors, and for nearly coplanar ones when a mirrored minimum exists.
  SideSource side_source = SideSource::kNotNeeded;
  bool mirror_ambiguous = false;    // two mirrored minima fit alike (a tie)
  double chi2 = 0.0;                // of the used ranges (and height) at `position`
  int dof = 0;                      // used ranges (+ 1 for a used height) minus 3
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
  // (screen them beforehand to solve from the rest); so does such a height.
  //
  // When the anchors leave two mirrored minima (coplanar, or nearly so), each fix decides
  // its side afresh: the likelihood of both (ranges, and the height when measured), then,
  // for a tie, the configured plane_side, then the previous fix, then the lower residual
  // (nearly coplanar) or no fix (coplanar). The previous fix never overrides a clear answer.
  Fix solve(const std::vector<RangeMeasurement>& measurements,
            const FixAiding& aiding = FixAiding()) const;

 private:
  // One solve on a subset of the ranges (no rejection), with or without the height:
  // position, status, chi2 (and the linear covariance for paper_wls).
  Fix solveSubset(const std::vector<RangeMeasurement>& all, const std::vector<int>& subset,
                  const FixAiding& aiding, bool use_height) const;
  // Covariance, residual RMS and DOP of a chosen fix.
  void describe(const std::vector<RangeMeasurement>& all, const FixAiding& aiding, Fix* fix) const;
  // Of two mirrored solutions a and b (chi-squares chi2_a, chi2_b), the index of the one to
  // take, with how it was chosen; -1 when nothing tells them apart. `height_hint`: a height
  // left out of the fit, which still names the side.
  int chooseSide(const Eigen::Vector3d& a, double chi2_a, const Eigen::Vector3d& b, double chi2_b,
                 const AnchorGeometry& geometry, const FixAiding& aiding, bool height_hint,
                 bool allow_residual, Fix* fix) const;

  LocalizerOptions options_;
};

}  // namespace uwb_localizer
