// The Levenberg-Marquardt loop of Ceres' trust-region minimiser, for the bundle adjustments
// this project solves itself (schur_bundle.h, pose_bundle.h): the damping mu (the inverse of
// Ceres' trust-region radius) starts at 1e-4; a step whose gain ratio (actual over predicted
// decrease) exceeds 1e-3 is taken and mu shrinks by max(1/3, 1 - (2 gain - 1)^3); otherwise mu
// grows by a factor that doubles with each refusal in a row. A step shorter than 1e-8 of the
// parameters' norm, or one that changes the cost by at most 1e-6 of it, ends the solve untaken.
// Each iteration is one linear solve, taken or not, as Ceres counts them.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace mmvo {

struct LmSummary {
  int iterations = 0;                       // linear solves (accepted steps and refused ones)
  int accepted = 0;                         // steps that lowered the cost
  double initial_cost = 0, final_cost = 0;  // half the sum of the robustified squares
};

// Problem provides: types State, Linearisation (with a `cost` member) and Step, and
//   std::optional<Linearisation> Linearise(const State&)   (none: a residual cannot be evaluated)
//   std::optional<Step> Solve(const Linearisation&, double mu)   (none: not positive definite)
//   double ModelDecrease(const Linearisation&, const Step&, double mu)
//   State Moved(const State&, const Step&)
//   std::optional<double> Cost(const State&)
//   double StepNorm(const Step&), double StateNorm(const State&)
// Moves *state to the best point found within max_iterations.
template <typename Problem>
LmSummary LevenbergMarquardt(const Problem& problem, int max_iterations,
                             typename Problem::State* state) {
  constexpr double kInitialDamping = 1e-4, kMinDamping = 1e-16, kMinGainRatio = 1e-3;
  constexpr double kFunctionTolerance = 1e-6, kParameterTolerance = 1e-8;
  LmSummary summary;
  std::optional<typename Problem::Linearisation> lin = problem.Linearise(*state);
  if (!lin) return summary;  // a residual cannot be evaluated at the start: left as it came
  summary.initial_cost = summary.final_cost = lin->cost;
  double mu = kInitialDamping, growth = 2;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    ++summary.iterations;
    const std::optional<typename Problem::Step> step = problem.Solve(*lin, mu);
    const double model_decrease = step ? problem.ModelDecrease(*lin, *step, mu) : 0;
    std::optional<typename Problem::State> trial;
    std::optional<double> trial_cost;
    if (step && model_decrease > 0) {
      trial = problem.Moved(*state, *step);
      trial_cost = problem.Cost(*trial);
    }
    if (step && problem.StepNorm(*step) <=
                    kParameterTolerance * (problem.StateNorm(*state) + kParameterTolerance)) {
      break;
    }
    if (trial_cost && std::abs(lin->cost - *trial_cost) <= kFunctionTolerance * lin->cost) break;
    const double gain = trial_cost ? (lin->cost - *trial_cost) / model_decrease : 0;
    if (!trial_cost || gain <= kMinGainRatio) {
      mu *= growth, growth *= 2;  // refused: a shorter, more gradient-like step
      continue;
    }
    ++summary.accepted;
    *state = std::move(*trial);
    summary.final_cost = *trial_cost;
    mu = std::max(kMinDamping, mu * std::max(1.0 / 3, 1 - std::pow(2 * gain - 1, 3)));
    growth = 2;
    if (iteration + 1 < max_iterations) {
      lin = problem.Linearise(*state);
      if (!lin) break;  // cannot happen: the trial cost evaluated every residual
    }
  }
  return summary;
}

// Huber's loss of a squared norm s with threshold d2 (on s), and its slope: the weight of the
// residual's normal equations (Ceres' HuberLoss(sqrt(d2)), its rho and rho').
struct HuberWeight {
  double rho = 0, weight = 1;
};
inline HuberWeight Huber(double s, double d2) {
  if (s <= d2) return {s, 1.0};
  const double root = std::sqrt(s * d2);
  return {2 * root - d2, d2 / root};
}

}  // namespace mmvo
