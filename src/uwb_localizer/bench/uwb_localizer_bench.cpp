// Monte Carlo benchmark of the UWB solvers at the paper scenario's anchors (issue 4):
// accuracy against the Cramer-Rao bound, robustness to an NLOS range and solve time, with the
// paper's linear WLS (eq. 2-7) as the baseline measured in the same run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "uwb_localizer/dilution_of_precision.h"
#include "uwb_localizer/localizer.h"

namespace {

using uwb_localizer::Fix;
using uwb_localizer::Localizer;
using uwb_localizer::LocalizerOptions;
using uwb_localizer::RangeMeasurement;
using uwb_localizer::SolverMethod;

constexpr int kFixes = 10000;
constexpr double kSigma = 0.10;             // m
constexpr double kNlosBias = 1.5;           // m
constexpr double kNlosShare = 0.10;         // of fixes with one biased range
constexpr double kRangefinderSigma = 0.05;  // m
constexpr unsigned kSeed = 20171;

struct Trial {
  Eigen::Vector3d truth;
  std::vector<RangeMeasurement> clean;
  std::vector<RangeMeasurement> nlos;
  double crlb_trace = 0.0;
  double rangefinder_height = 0.0;  // m, true height + rangefinder noise
};

std::vector<Trial> makeTrials() {
  const std::vector<Eigen::Vector3d> anchors = {{-10, -10, 0.2}, {10, -10, 2.5}, {10, 10, 0.2},
                                                {-10, 10, 2.5},  {0, -12, 1.5},  {0, 12, 1.0}};
  std::mt19937_64 rng(kSeed);
  // The flight volume of a landing: over the pad area, from near the ground to 5 m.
  std::uniform_real_distribution<double> xy(-8.0, 8.0), z(0.3, 5.0), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, kSigma);
  std::uniform_int_distribution<size_t> pick(0, anchors.size() - 1);
  std::vector<Trial> trials(kFixes);
  for (auto& t : trials) {
    t.truth = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
    for (const auto& a : anchors) {
      RangeMeasurement m;
      m.anchor = a;
      m.sigma = kSigma;
      m.range = (t.truth - a).norm() + noise(rng);
      t.clean.push_back(m);
    }
    t.nlos = t.clean;
    if (unit(rng) < kNlosShare) t.nlos[pick(rng)].range += kNlosBias;
    t.crlb_trace = uwb_localizer::cramerRaoBound(t.clean, t.truth).trace();
    t.rangefinder_height = t.truth.z() + kRangefinderSigma * noise(rng) / kSigma;
  }
  return trials;
}

struct Result {
  double rmse = 0.0;
  double p95 = 0.0;
  double us_per_fix = 0.0;
  int failures = 0;
};

// `height_prior`: give the solver the rangefinder height to choose between mirror minima.
Result run(const Localizer& localizer, const std::vector<Trial>& trials, bool nlos,
           bool height_prior = false) {
  std::vector<Fix> fixes(trials.size());
  std::vector<uwb_localizer::SidePrior> priors(trials.size());
  if (height_prior) {
    for (size_t i = 0; i < trials.size(); ++i) priors[i].height = trials[i].rangefinder_height;
  }
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < trials.size(); ++i) {
    fixes[i] = localizer.solve(nlos ? trials[i].nlos : trials[i].clean, priors[i]);
  }
  const auto stop = std::chrono::steady_clock::now();
  Result r;
  r.us_per_fix = std::chrono::duration<double, std::micro>(stop - start).count() /
                 static_cast<double>(trials.size());
  std::vector<double> errors;
  double sum_sq = 0.0;
  for (size_t i = 0; i < trials.size(); ++i) {
    if (!fixes[i].ok()) {
      ++r.failures;
      continue;
    }
    const double e = (fixes[i].position - trials[i].truth).norm();
    errors.push_back(e);
    sum_sq += e * e;
  }
  if (errors.empty()) return r;
  r.rmse = std::sqrt(sum_sq / static_cast<double>(errors.size()));
  std::sort(errors.begin(), errors.end());
  r.p95 = errors[static_cast<size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  return r;
}

Localizer makeLocalizer(SolverMethod method, bool reject) {
  LocalizerOptions options;
  options.method = method;
  options.reject_outliers = reject;
  return Localizer(options);
}

}  // namespace

int main() {
  const std::vector<Trial> trials = makeTrials();
  double crlb_sum = 0.0;
  for (const auto& t : trials) crlb_sum += t.crlb_trace;
  const double crlb_rms = std::sqrt(crlb_sum / static_cast<double>(trials.size()));

  // Baseline: the paper's solver as published (no outlier handling).
  const Localizer paper = makeLocalizer(SolverMethod::kPaperWls, false);
  // This package's default: ML refinement with residual test + leave-one-out consensus.
  const Localizer ml = makeLocalizer(SolverMethod::kMaximumLikelihood, true);
  const Localizer ml_plain = makeLocalizer(SolverMethod::kMaximumLikelihood, false);

  const Result paper_clean = run(paper, trials, false), paper_nlos = run(paper, trials, true);
  const Result ml_clean = run(ml, trials, false), ml_nlos = run(ml, trials, true);
  const Result plain_clean = run(ml_plain, trials, false), plain_nlos = run(ml_plain, trials, true);
  const Result prior_clean = run(ml, trials, false, true), prior_nlos = run(ml, trials, true, true);

  std::printf("fixes: %d count (anchors: paper scenario, sigma %.2f m, seed %u)\n", kFixes, kSigma,
              kSeed);
  std::printf("sqrt_trace_crlb_rms: %.4f m\n", crlb_rms);
  std::printf("ml_rmse_over_crlb: %.4f ratio (baseline paper_wls: %.4f ratio; target <= 1.05)\n",
              ml_clean.rmse / crlb_rms, paper_clean.rmse / crlb_rms);
  std::printf("ml_no_rejection_rmse_over_crlb: %.4f ratio (baseline paper_wls: %.4f ratio)\n",
              plain_clean.rmse / crlb_rms, paper_clean.rmse / crlb_rms);
  std::printf(
      "ml_height_prior_rmse_over_crlb: %.4f ratio (baseline paper_wls: %.4f ratio; rangefinder "
      "sigma %.2f m picks the mirror side)\n",
      prior_clean.rmse / crlb_rms, paper_clean.rmse / crlb_rms, kRangefinderSigma);
  std::printf("ml_height_prior_p95_nlos_over_clean: %.4f ratio (baseline paper_wls: %.4f ratio)\n",
              prior_nlos.p95 / prior_clean.p95, paper_nlos.p95 / paper_clean.p95);
  std::printf("ml_rmse: %.4f m (baseline paper_wls: %.4f m)\n", ml_clean.rmse, paper_clean.rmse);
  std::printf("ml_p95_clean: %.4f m (baseline paper_wls: %.4f m)\n", ml_clean.p95, paper_clean.p95);
  std::printf("ml_p95_nlos: %.4f m (baseline paper_wls: %.4f m; ml without rejection: %.4f m)\n",
              ml_nlos.p95, paper_nlos.p95, plain_nlos.p95);
  std::printf(
      "ml_p95_nlos_over_clean: %.4f ratio (baseline paper_wls: %.4f ratio; target <= 1.3)\n",
      ml_nlos.p95 / ml_clean.p95, paper_nlos.p95 / paper_clean.p95);
  std::printf("ml_solve_time_clean: %.3f us/fix (baseline paper_wls: %.3f us/fix; target < 20)\n",
              ml_clean.us_per_fix, paper_clean.us_per_fix);
  std::printf("ml_solve_time_nlos: %.3f us/fix (baseline paper_wls: %.3f us/fix)\n",
              ml_nlos.us_per_fix, paper_nlos.us_per_fix);
  std::printf("ml_failed_fixes: %d count (clean), %d count (nlos) (baseline paper_wls: %d, %d)\n",
              ml_clean.failures, ml_nlos.failures, paper_clean.failures, paper_nlos.failures);
  return 0;
}
