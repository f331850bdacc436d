// libFuzzer target (built and run by scripts/fuzz, not by catkin): one epoch of ranges of
// any count, layout and value (NaN, inf, huge, tiny, duplicated anchors, too few) through
// Localizer::solve with fuzzed options and side prior, and the ROS layer's bounded summary
// of dropped ranges. Any crash, sanitizer report or broken invariant aborts:
//  - a measurement with a non-finite or out-of-bounds value gives kInvalidInput;
//  - an ok fix uses >= 3 valid, distinct indices (rejected ones distinct from them), and its
//    position, covariance, residual and DOP are finite, the covariance symmetric PSD;
//  - the dropped-range summary never exceeds its cap.
#include <fuzzer/FuzzedDataProvider.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "uwb_localizer/localizer.h"
#include "uwb_localizer/range_check.h"

namespace {

using uwb_localizer::FixStatus;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_solver: invariant broken: %s\n", what);
  std::abort();
}

// Any double, biased towards the troublesome ones.
double anyValue(FuzzedDataProvider& in, double scale) {
  switch (in.ConsumeIntegralInRange<int>(0, 11)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return in.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return 0.0;
    case 3:
      return in.ConsumeFloatingPoint<double>();  // any finite magnitude
    case 4: {
      const uint64_t bits = in.ConsumeIntegral<uint64_t>();  // any bit pattern
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    case 5:
      return std::numeric_limits<double>::denorm_min() * in.ConsumeIntegralInRange<int>(-9, 9);
    default:
      return in.ConsumeFloatingPointInRange<double>(-scale, scale);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  uwb_localizer::LocalizerOptions options;
  options.method = in.ConsumeBool() ? uwb_localizer::SolverMethod::kMaximumLikelihood
                                    : uwb_localizer::SolverMethod::kPaperWls;
  options.reject_outliers = in.ConsumeBool();
  options.max_outliers = in.ConsumeIntegralInRange<int>(0, 4);
  options.outlier_threshold_sigma = in.ConsumeFloatingPointInRange<double>(0.1, 10.0);
  options.planarity_tolerance = in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
  options.plane_side = static_cast<uwb_localizer::PlaneSide>(in.ConsumeIntegralInRange<int>(0, 2));
  options.mirror_ambiguity_chi2 = in.ConsumeFloatingPointInRange<double>(0.0, 20.0);
  const uwb_localizer::Localizer localizer(options);

  const int n = in.ConsumeIntegralInRange<int>(0, 9);
  const bool garbage = in.ConsumeIntegralInRange<int>(0, 3) == 0;
  const Eigen::Vector3d tag(in.ConsumeFloatingPointInRange<double>(-20, 20),
                            in.ConsumeFloatingPointInRange<double>(-20, 20),
                            in.ConsumeFloatingPointInRange<double>(-5, 10));
  std::vector<uwb_localizer::RangeMeasurement> ms(n);
  for (int i = 0; i < n; ++i) {
    auto& m = ms[i];
    switch (in.ConsumeIntegralInRange<int>(0, 4)) {
      case 0:  // a copy of the previous anchor (duplicates)
        m.anchor = i > 0 ? ms[i - 1].anchor : Eigen::Vector3d::Zero();
        break;
      case 1:  // on one plane
        m.anchor = Eigen::Vector3d(in.ConsumeFloatingPointInRange<double>(-15, 15),
                                   in.ConsumeFloatingPointInRange<double>(-15, 15), 0.5);
        break;
      case 2:  // on one line
        m.anchor = Eigen::Vector3d(1, 2, 3) * in.ConsumeFloatingPointInRange<double>(-5, 5);
        break;
      default:
        m.anchor = garbage
                       ? Eigen::Vector3d(anyValue(in, 1e3), anyValue(in, 1e3), anyValue(in, 1e3))
                       : Eigen::Vector3d(in.ConsumeFloatingPointInRange<double>(-15, 15),
                                         in.ConsumeFloatingPointInRange<double>(-15, 15),
                                         in.ConsumeFloatingPointInRange<double>(-3, 3));
    }
    const double noise = in.ConsumeFloatingPointInRange<double>(-0.3, 0.3);
    m.range = garbage && in.ConsumeBool() ? anyValue(in, 100.0) : (tag - m.anchor).norm() + noise;
    if (in.ConsumeIntegralInRange<int>(0, 7) == 0)
      m.range += in.ConsumeFloatingPointInRange<double>(0, 5);
    m.sigma = garbage && in.ConsumeBool() ? anyValue(in, 1.0)
                                          : in.ConsumeFloatingPointInRange<double>(1e-3, 1.0);
  }
  uwb_localizer::FixAiding prior;
  if (in.ConsumeBool()) {
    prior.height = uwb_localizer::HeightMeasurement{in.ConsumeBool() ? anyValue(in, 10.0) : tag.z(),
                                                    in.ConsumeBool() ? anyValue(in, 1.0) : 0.05};
  }
  if (in.ConsumeBool()) {
    prior.last_position =
        Eigen::Vector3d(anyValue(in, 20.0), anyValue(in, 20.0), anyValue(in, 10.0));
  }

  const uwb_localizer::Fix fix = localizer.solve(ms, prior);
#ifdef FUZZ_TRACE  // -DFUZZ_TRACE: print the epoch, to turn a crash input into a gtest
  std::fprintf(stderr,
               "method %d reject %d max_outliers %d sigma %.17g planarity %.17g plane_side %d "
               "mirror %.17g\n",
               static_cast<int>(options.method), options.reject_outliers, options.max_outliers,
               options.outlier_threshold_sigma, options.planarity_tolerance,
               static_cast<int>(options.plane_side), options.mirror_ambiguity_chi2);
  for (const auto& m : ms) {
    std::fprintf(stderr, "anchor %.17g %.17g %.17g range %.17g sigma %.17g\n", m.anchor.x(),
                 m.anchor.y(), m.anchor.z(), m.range, m.sigma);
  }
  if (prior.height) {
    std::fprintf(stderr, "height %.17g sigma %.17g\n", prior.height->z, prior.height->sigma);
  }
  if (prior.last_position) {
    std::fprintf(stderr, "prior last %.17g %.17g %.17g\n", prior.last_position->x(),
                 prior.last_position->y(), prior.last_position->z());
  }
  std::fprintf(stderr, "status %s position %.17g %.17g %.17g residual %.17g pdop %.17g\n",
               uwb_localizer::toString(fix.status), fix.position.x(), fix.position.y(),
               fix.position.z(), fix.residual_rms, fix.dop.pdop);
#endif

  bool valid_input = true;
  for (const auto& m : ms) {
    valid_input = valid_input && m.anchor.allFinite() &&
                  m.anchor.cwiseAbs().maxCoeff() <= uwb_localizer::kMaxCoordinate &&
                  std::abs(m.range) <= uwb_localizer::kMaxCoordinate &&
                  m.sigma >= uwb_localizer::kMinSigma && m.sigma <= uwb_localizer::kMaxSigma;
  }
  if (!valid_input && fix.status != FixStatus::kInvalidInput) fail("invalid input not reported");
  if (fix.ok()) {
    if (fix.used.size() < 3) fail("ok fix from fewer than 3 ranges");
    std::set<int> seen;
    for (int i : fix.used) {
      if (i < 0 || i >= n || !seen.insert(i).second) fail("bad used index");
    }
    for (int i : fix.rejected) {
      if (i < 0 || i >= n || !seen.insert(i).second) fail("bad rejected index");
    }
    if (!fix.position.allFinite()) fail("ok fix with a non-finite position");
    if (!fix.covariance.allFinite()) fail("ok fix with a non-finite covariance");
    if (!std::isfinite(fix.residual_rms) || !std::isfinite(fix.dop.pdop)) {
      fail("ok fix with a non-finite residual or DOP");
    }
    const double scale = fix.covariance.cwiseAbs().maxCoeff();
    if ((fix.covariance - fix.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1 + scale)) {
      fail("covariance not symmetric");
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(fix.covariance);
    if (eig.eigenvalues().minCoeff() < -1e-9 * (1 + scale)) fail("covariance not PSD");
  }

  // The ROS layer's account of dropped ranges: bounded whatever the ids and reasons.
  uwb_localizer::DroppedRanges dropped;
  static const char* const kReasons[] = {"unknown anchor id", "duplicate anchor id",
                                         "range not finite", "negative range"};
  const int count = in.ConsumeIntegralInRange<int>(0, 64);
  for (int i = 0; i < count && in.remaining_bytes() > 0; ++i) {
    dropped.add(kReasons[in.ConsumeIntegralInRange<int>(0, 3)], in.ConsumeRandomLengthString(64),
                anyValue(in, 1e3));
  }
  if (dropped.count() > static_cast<size_t>(count)) fail("dropped count");
  if (dropped.summary().size() > uwb_localizer::DroppedRanges::kMaxSummaryLength) {
    fail("dropped-range summary over its cap");
  }
  return 0;
}
