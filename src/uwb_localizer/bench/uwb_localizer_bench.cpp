// Monte Carlo benchmark of the UWB solvers at the paper scenario's anchors (issue 4):
// accuracy against the Cramer-Rao bound, robustness to an NLOS range and solve time, with the
// paper's linear WLS (eq. 2-7) as the baseline measured in the same run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "uwb_localizer/dilution_of_precision.h"
#include "uwb_localizer/localizer.h"

namespace {

using uwb_localizer::Fix;
using uwb_localizer::FixAiding;
using uwb_localizer::HeightMeasurement;
using uwb_localizer::Localizer;
using uwb_localizer::LocalizerOptions;
using uwb_localizer::RangeMeasurement;
using uwb_localizer::SolverMethod;

constexpr int kFixes = 10000;
constexpr double kSigma = 0.10;             // m
constexpr double kNlosBias = 1.5;           // m
constexpr double kNlosShare = 0.10;         // of fixes with one biased range
constexpr double kRangefinderSigma = 0.05;  // m
constexpr double kRateHz = 10.0;            // of the tracked trajectory
constexpr int kTimingPasses = 5;
constexpr unsigned kSeed = 20171;

struct Trial {
  Eigen::Vector3d truth;
  std::vector<RangeMeasurement> clean;
  std::vector<RangeMeasurement> nlos;
  double crlb_trace = 0.0;
  double rangefinder_height = 0.0;  // m, true height + rangefinder noise
};

// Positions either independent and uniform over the flight volume of a landing (over the pad
// area, 0.3-5 m up), or consecutive 10 Hz samples of a trajectory sweeping the same volume.
std::vector<Trial> makeTrials(bool trajectory) {
  const std::vector<Eigen::Vector3d> anchors = {{-10, -10, 0.2}, {10, -10, 2.5}, {10, 10, 0.2},
                                                {-10, 10, 2.5},  {0, -12, 1.5},  {0, 12, 1.0}};
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> xy(-8.0, 8.0), z(0.3, 5.0), unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<size_t> pick(0, anchors.size() - 1);
  std::vector<Trial> trials(kFixes);
  for (int k = 0; k < kFixes; ++k) {
    Trial& t = trials[k];
    const double time = k / kRateHz;
    t.truth = trajectory
                  ? Eigen::Vector3d(8.0 * std::sin(0.011 * time), 8.0 * std::sin(0.017 * time),
                                    2.65 + 2.35 * std::sin(0.029 * time))
                  : Eigen::Vector3d(xy(rng), xy(rng), z(rng));
    for (const auto& a : anchors) {
      RangeMeasurement m;
      m.anchor = a;
      m.sigma = kSigma;
      m.range = (t.truth - a).norm() + kSigma * normal(rng);
      t.clean.push_back(m);
    }
    t.nlos = t.clean;
    if (unit(rng) < kNlosShare) t.nlos[pick(rng)].range += kNlosBias;
    t.crlb_trace = uwb_localizer::cramerRaoBound(t.clean, t.truth).trace();
    t.rangefinder_height = t.truth.z() + kRangefinderSigma * normal(rng);
  }
  return trials;
}

// What the solver gets to choose between mirror minima (see LocalizerOptions).
enum class Prior { kNone, kRangefinder, kLastFix };

double threadCpuMicroseconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

struct Result {
  double rmse_over_crlb = 0.0;  // sqrt(sum |e|^2 / sum trace(CRLB))
  double p95 = 0.0;             // m
  double us_per_fix = 0.0;
  int failures = 0;
};

Result run(const Localizer& localizer, const std::vector<Trial>& trials, bool nlos,
           Prior prior_kind) {
  std::vector<Fix> fixes(trials.size());
  Result r;
  // The machine is shared: time is the thread's CPU time (not counting preemption), the
  // fastest of a few identical passes.
  r.us_per_fix = 1e300;
  for (int pass = 0; pass < kTimingPasses; ++pass) {
    FixAiding prior;
    const double start = threadCpuMicroseconds();
    for (size_t i = 0; i < trials.size(); ++i) {
      if (prior_kind == Prior::kRangefinder) {
        prior.height = HeightMeasurement{trials[i].rangefinder_height, kRangefinderSigma};
      }
      fixes[i] = localizer.solve(nlos ? trials[i].nlos : trials[i].clean, prior);
      if (prior_kind == Prior::kLastFix && fixes[i].ok()) prior.last_position = fixes[i].position;
    }
    r.us_per_fix = std::min(r.us_per_fix,
                            (threadCpuMicroseconds() - start) / static_cast<double>(trials.size()));
  }
  std::vector<double> errors;
  double sum_sq = 0.0, crlb_sum = 0.0;
  for (size_t i = 0; i < trials.size(); ++i) {
    if (!fixes[i].ok()) {
      ++r.failures;
      continue;
    }
    const double e = (fixes[i].position - trials[i].truth).norm();
    errors.push_back(e);
    sum_sq += e * e;
    crlb_sum += trials[i].crlb_trace;
  }
  if (errors.empty()) return r;
  r.rmse_over_crlb = std::sqrt(sum_sq / crlb_sum);
  std::sort(errors.begin(), errors.end());
  r.p95 = errors[static_cast<size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  return r;
}

// plane_side "above" is the package default (and SITL's vehicle's); "either" leaves a tie
// to the last fix.
Localizer makeLocalizer(SolverMethod method, bool reject,
                        uwb_localizer::PlaneSide side = uwb_localizer::PlaneSide::kAbove) {
  LocalizerOptions options;
  options.method = method;
  options.reject_outliers = reject;
  options.plane_side = side;
  return Localizer(options);
}

void printCase(const char* name, const Result& ml_clean, const Result& ml_nlos,
               const Result& paper_clean, const Result& paper_nlos) {
  std::printf("%s_ml_rmse_over_crlb: %.4f ratio (baseline paper_wls: %.4f ratio; target <= 1.05)\n",
              name, ml_clean.rmse_over_crlb, paper_clean.rmse_over_crlb);
  std::printf("%s_ml_p95_clean: %.4f m (baseline paper_wls: %.4f m)\n", name, ml_clean.p95,
              paper_clean.p95);
  std::printf("%s_ml_p95_nlos: %.4f m (baseline paper_wls: %.4f m)\n", name, ml_nlos.p95,
              paper_nlos.p95);
  std::printf(
      "%s_ml_p95_nlos_over_clean: %.4f ratio (baseline paper_wls: %.4f ratio; target <= 1.3)\n",
      name, ml_nlos.p95 / ml_clean.p95, paper_nlos.p95 / paper_clean.p95);
  std::printf("%s_ml_failed_fixes: %d count (baseline paper_wls: %d count)\n", name,
              ml_clean.failures + ml_nlos.failures, paper_clean.failures + paper_nlos.failures);
  std::printf("%s_ml_solve_time_nlos: %.3f us/fix (baseline paper_wls: %.3f us/fix; target < 20)\n",
              name, ml_nlos.us_per_fix, paper_nlos.us_per_fix);
}

}  // namespace

int main() {
  // Baseline: the paper's solver as published (no outlier handling, no prior needed).
  const Localizer paper = makeLocalizer(SolverMethod::kPaperWls, false);
  // This package's default: ML refinement, residual test + leave-one-out consensus.
  const Localizer ml = makeLocalizer(SolverMethod::kMaximumLikelihood, true);
  const Localizer ml_plain = makeLocalizer(SolverMethod::kMaximumLikelihood, false);

  std::printf("fixes: %d count per case (paper scenario anchors, sigma %.2f m, seed %u)\n", kFixes,
              kSigma, kSeed);
  const std::vector<Trial> independent = makeTrials(false);
  double crlb_sum = 0.0;
  for (const auto& t : independent) crlb_sum += t.crlb_trace;
  std::printf("independent_sqrt_trace_crlb_rms: %.4f m\n",
              std::sqrt(crlb_sum / static_cast<double>(independent.size())));

  // Independent fixes, no prior at all: each fix must choose its mirror side alone.
  const Result paper_clean = run(paper, independent, false, Prior::kNone);
  const Result paper_nlos = run(paper, independent, true, Prior::kNone);
  const Result ml_clean = run(ml, independent, false, Prior::kNone);
  const Result ml_nlos = run(ml, independent, true, Prior::kNone);
  printCase("independent_no_prior", ml_clean, ml_nlos, paper_clean, paper_nlos);
  const Result plain_nlos = run(ml_plain, independent, true, Prior::kNone);
  std::printf(
      "independent_no_prior_ml_without_rejection_rmse_over_crlb: %.4f ratio (baseline "
      "paper_wls: %.4f ratio)\n",
      run(ml_plain, independent, false, Prior::kNone).rmse_over_crlb, paper_clean.rmse_over_crlb);
  std::printf(
      "independent_no_prior_ml_without_rejection_p95_nlos: %.4f m (baseline paper_wls: "
      "%.4f m)\n",
      plain_nlos.p95, paper_nlos.p95);

  // The same with plane_side "either": a tie goes to the lower residual (no last fix here).
  // "above" sends ties to the +z side, right for the 80 % of this volume above the anchors'
  // mean plane, wrong below it.
  const Localizer ml_either =
      makeLocalizer(SolverMethod::kMaximumLikelihood, true, uwb_localizer::PlaneSide::kEither);
  std::printf(
      "independent_no_prior_plane_side_either_ml_rmse_over_crlb: %.4f ratio (baseline "
      "paper_wls: %.4f ratio)\n",
      run(ml_either, independent, false, Prior::kNone).rmse_over_crlb, paper_clean.rmse_over_crlb);

  // Independent fixes with a rangefinder height (sigma 0.05 m) fused in the fit: the ratio is
  // to the ranges' CRLB, which the height's information takes below 1.
  printCase("independent_rangefinder", run(ml, independent, false, Prior::kRangefinder),
            run(ml, independent, true, Prior::kRangefinder), paper_clean, paper_nlos);

  // A 10 Hz trajectory through the same volume, plane_side "either": the previous fix breaks
  // ties (what the node does without a rangefinder and without a half-space).
  const std::vector<Trial> tracked = makeTrials(true);
  const Localizer ml_last =
      makeLocalizer(SolverMethod::kMaximumLikelihood, true, uwb_localizer::PlaneSide::kEither);
  printCase("trajectory_last_fix", run(ml_last, tracked, false, Prior::kLastFix),
            run(ml_last, tracked, true, Prior::kLastFix), run(paper, tracked, false, Prior::kNone),
            run(paper, tracked, true, Prior::kNone));

  std::printf("timing: thread CPU time, fastest of %d passes over the %d independent fixes\n",
              kTimingPasses, kFixes);
  std::printf("ml_solve_time_clean: %.3f us/fix (baseline paper_wls: %.3f us/fix; target < 20)\n",
              ml_clean.us_per_fix, paper_clean.us_per_fix);
  std::printf("ml_solve_time_nlos: %.3f us/fix (baseline paper_wls: %.3f us/fix; target < 20)\n",
              ml_nlos.us_per_fix, paper_nlos.us_per_fix);
  return 0;
}
