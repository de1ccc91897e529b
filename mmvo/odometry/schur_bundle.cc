#include "mmvo/odometry/schur_bundle.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "mmvo/geometry/pose.h"
#include "mmvo/odometry/bundle_terms.h"

namespace mmvo {
namespace {

using Mat63 = Eigen::Matrix<double, 6, 3>;

struct State {
  std::vector<Mat3> rotation;  // per camera, cam_from_ref
  std::vector<Vec3> translation;
  std::vector<Vec3> points;
};

// The problem's fixed structure: which poses are free and which observations take part,
// grouped by point.
struct Layout {
  std::vector<int> free_of_camera;  // -1: fixed
  int free_count = 0;
  std::vector<int> point_start;   // observations of point k: point_obs[start[k], start[k+1])
  std::vector<int> point_obs;     // active observation indices
  std::vector<double> threshold;  // per observation: the Huber threshold on its chi-square
  double inv_sigma = 1;
};

struct Linearisation {
  double cost = 0;
  std::vector<Mat6> pose_hessian;
  std::vector<Vec6> pose_gradient;
  std::vector<Mat3> point_hessian;
  std::vector<Vec3> point_gradient;
  std::vector<Mat63> cross;  // per observation of a free pose: its pose-point block
};

struct Step {
  std::vector<Vec6> pose;
  std::vector<Vec3> point;
};

Layout MakeLayout(const BundleAdjustmentOptions& o, const std::vector<bool>& active,
                  const LocalBundle& bundle) {
  Layout layout;
  layout.inv_sigma = 1.0 / o.pixel_sigma_px;
  for (bool fixed : bundle.fixed) {
    layout.free_of_camera.push_back(fixed ? -1 : layout.free_count++);
  }
  const size_t points = bundle.points_ref.size();
  std::vector<int> count(points + 1, 0);
  for (size_t i = 0; i < bundle.observations.size(); ++i) {
    if (active[i]) ++count[size_t(bundle.observations[i].point) + 1];
  }
  for (size_t k = 0; k < points; ++k) count[k + 1] += count[k];
  layout.point_start = count;
  layout.point_obs.resize(size_t(count[points]));
  for (size_t i = 0; i < bundle.observations.size(); ++i) {
    if (active[i]) layout.point_obs[size_t(count[size_t(bundle.observations[i].point)]++)] = int(i);
  }
  for (const LocalBundle::Observation& obs : bundle.observations) {
    layout.threshold.push_back(obs.measurement.u_right >= 0 ? o.chi2_stereo : o.chi2_mono);
  }
  return layout;
}

template <int N>
bool AddObservation(const StereoRig& rig, const Layout& layout, const LocalBundle& bundle,
                    const State& state, int i, Linearisation* lin) {
  const LocalBundle::Observation& obs = bundle.observations[size_t(i)];
  const size_t c = size_t(obs.camera), k = size_t(obs.point);
  Eigen::Matrix<double, N, 1> r;
  Eigen::Matrix<double, N, 6> d_pose;
  Eigen::Matrix<double, N, 3> d_point;
  const int f = layout.free_of_camera[c];
  if (!ReprojectionResidual<N>(rig, obs.measurement, layout.inv_sigma, state.rotation[c],
                               state.translation[c], state.points[k], &r,
                               f >= 0 ? &d_pose : nullptr, &d_point)) {
    return false;
  }
  const HuberWeight robust = Huber(r.squaredNorm(), layout.threshold[size_t(i)]);
  lin->cost += 0.5 * robust.rho;
  const Eigen::Matrix<double, 3, N> point_t = robust.weight * d_point.transpose();
  lin->point_hessian[k].noalias() += point_t * d_point;
  lin->point_gradient[k].noalias() += point_t * r;
  if (f >= 0) {
    const Eigen::Matrix<double, 6, N> pose_t = robust.weight * d_pose.transpose();
    lin->pose_hessian[size_t(f)].noalias() += pose_t * d_pose;
    lin->pose_gradient[size_t(f)].noalias() += pose_t * r;
    lin->cross[size_t(i)].noalias() = pose_t * d_point;
  }
  return true;
}

template <int N>
std::optional<double> ObservationRho(const StereoRig& rig, const Layout& layout,
                                     const LocalBundle::Observation& obs, double threshold,
                                     const State& state) {
  Eigen::Matrix<double, N, 1> r;
  if (!ReprojectionResidual<N>(rig, obs.measurement, layout.inv_sigma,
                               state.rotation[size_t(obs.camera)],
                               state.translation[size_t(obs.camera)],
                               state.points[size_t(obs.point)], &r, nullptr, nullptr)) {
    return std::nullopt;
  }
  return Huber(r.squaredNorm(), threshold).rho;
}

// The prior's robustified residual, and with `lin` its normal equations.
double AddPrior(const LocalBundle& bundle, const Layout& layout, const State& state,
                Linearisation* lin) {
  const int c = bundle.prior_camera;
  if (c < 0 || c >= int(bundle.fixed.size()) || layout.free_of_camera[size_t(c)] < 0) return 0;
  const size_t f = size_t(layout.free_of_camera[size_t(c)]);
  return AddPriorTerm(bundle.prior, state.rotation[size_t(c)], state.translation[size_t(c)],
                      lin ? &lin->pose_hessian[f] : nullptr,
                      lin ? &lin->pose_gradient[f] : nullptr);
}

std::optional<Linearisation> Linearise(const StereoRig& rig, const Layout& layout,
                                       const LocalBundle& bundle, const State& state) {
  Linearisation lin;
  lin.pose_hessian.assign(size_t(layout.free_count), Mat6::Zero());
  lin.pose_gradient.assign(size_t(layout.free_count), Vec6::Zero());
  lin.point_hessian.assign(state.points.size(), Mat3::Zero());
  lin.point_gradient.assign(state.points.size(), Vec3::Zero());
  lin.cross.resize(bundle.observations.size());
  for (const int i : layout.point_obs) {
    const bool ok = bundle.observations[size_t(i)].measurement.u_right >= 0
                        ? AddObservation<3>(rig, layout, bundle, state, i, &lin)
                        : AddObservation<2>(rig, layout, bundle, state, i, &lin);
    if (!ok) return std::nullopt;
  }
  lin.cost += AddPrior(bundle, layout, state, &lin);
  return lin;
}

// The cost at `state`; none when a point lies behind a camera that observes it.
std::optional<double> Cost(const StereoRig& rig, const Layout& layout, const LocalBundle& bundle,
                           const State& state) {
  double cost = 0;
  for (const int i : layout.point_obs) {
    const LocalBundle::Observation& obs = bundle.observations[size_t(i)];
    const double threshold = layout.threshold[size_t(i)];
    const std::optional<double> rho = obs.measurement.u_right >= 0
                                          ? ObservationRho<3>(rig, layout, obs, threshold, state)
                                          : ObservationRho<2>(rig, layout, obs, threshold, state);
    if (!rho) return std::nullopt;
    cost += 0.5 * *rho;
  }
  return cost + AddPrior(bundle, layout, state, nullptr);
}

// Solves (H + mu diag H) step = -g with the points eliminated; none when the reduced system
// is not positive definite.
std::optional<Step> SolveDamped(const Layout& layout, const LocalBundle& bundle,
                                const Linearisation& lin, double mu) {
  const int free = layout.free_count;
  Eigen::MatrixXd reduced = Eigen::MatrixXd::Zero(6 * free, 6 * free);
  Eigen::VectorXd rhs(6 * free);
  for (int f = 0; f < free; ++f) {
    reduced.block<6, 6>(6 * f, 6 * f) = Damped<6>(lin.pose_hessian[size_t(f)], mu);
    rhs.segment<6>(6 * f) = -lin.pose_gradient[size_t(f)];
  }
  const size_t points = lin.point_hessian.size();
  std::vector<Mat3> point_inverse(points);
  std::vector<Mat63> weighted;
  for (size_t k = 0; k < points; ++k) {
    const Eigen::LLT<Mat3> llt(Damped<3>(lin.point_hessian[k], mu));
    if (llt.info() != Eigen::Success) return std::nullopt;
    point_inverse[k] = llt.solve(Mat3::Identity());
    const int begin = layout.point_start[k], end = layout.point_start[k + 1];
    weighted.clear();
    for (int a = begin; a < end; ++a) {
      const int i = layout.point_obs[size_t(a)];
      weighted.push_back(lin.cross[size_t(i)] * point_inverse[k]);
    }
    for (int a = begin; a < end; ++a) {
      const int fa = layout.free_of_camera[size_t(
          bundle.observations[size_t(layout.point_obs[size_t(a)])].camera)];
      if (fa < 0) continue;
      const Mat63& wa = weighted[size_t(a - begin)];
      rhs.segment<6>(6 * fa).noalias() += wa * lin.point_gradient[k];
      for (int b = begin; b < end; ++b) {
        const int ib = layout.point_obs[size_t(b)];
        const int fb = layout.free_of_camera[size_t(bundle.observations[size_t(ib)].camera)];
        if (fb < fa) continue;  // the upper triangle; mirrored below
        reduced.block<6, 6>(6 * fa, 6 * fb).noalias() -= wa * lin.cross[size_t(ib)].transpose();
      }
    }
  }
  reduced.triangularView<Eigen::StrictlyLower>() = reduced.transpose();
  const Eigen::LLT<Eigen::MatrixXd> llt(reduced);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::VectorXd pose_step = llt.solve(rhs);
  Step step;
  for (int f = 0; f < free; ++f) step.pose.push_back(pose_step.segment<6>(6 * f));
  step.point.resize(points);
  for (size_t k = 0; k < points; ++k) {
    Vec3 b = -lin.point_gradient[k];
    for (int a = layout.point_start[k]; a < layout.point_start[k + 1]; ++a) {
      const int i = layout.point_obs[size_t(a)];
      const int f = layout.free_of_camera[size_t(bundle.observations[size_t(i)].camera)];
      if (f >= 0) b.noalias() -= lin.cross[size_t(i)].transpose() * step.pose[size_t(f)];
    }
    step.point[k] = point_inverse[k] * b;
  }
  return step;
}

// The decrease of the quadratic model along the step: (mu step' D step - g' step) / 2.
double ModelDecrease(const Linearisation& lin, const Step& step, double mu) {
  double decrease = 0;
  for (size_t f = 0; f < step.pose.size(); ++f) {
    AddModelDecrease<6>(lin.pose_hessian[f], lin.pose_gradient[f], step.pose[f], mu, &decrease);
  }
  for (size_t k = 0; k < step.point.size(); ++k) {
    AddModelDecrease<3>(lin.point_hessian[k], lin.point_gradient[k], step.point[k], mu, &decrease);
  }
  return 0.5 * decrease;
}

double StepNorm(const Step& step) {
  double squared = 0;
  for (const Vec6& d : step.pose) squared += d.squaredNorm();
  for (const Vec3& d : step.point) squared += d.squaredNorm();
  return std::sqrt(squared);
}

// The norm of the parameters Ceres' solver holds: the free poses' seven numbers (translation,
// unit quaternion) and the points with observations.
double StateNorm(const Layout& layout, const State& state, const std::vector<bool>& active_points) {
  double squared = 0;
  for (size_t c = 0; c < state.rotation.size(); ++c) {
    if (layout.free_of_camera[c] >= 0) squared += state.translation[c].squaredNorm() + 1;
  }
  for (size_t k = 0; k < state.points.size(); ++k) {
    if (active_points[k]) squared += state.points[k].squaredNorm();
  }
  return std::sqrt(squared);
}

// The state moved by the step: t' = t + dt, R' = Exp(dw) R (PoseManifold's update).
State Moved(const Layout& layout, const State& state, const Step& step) {
  State moved = state;
  for (size_t c = 0; c < state.rotation.size(); ++c) {
    const int f = layout.free_of_camera[c];
    if (f < 0) continue;
    StepPose(step.pose[size_t(f)], &moved.rotation[c], &moved.translation[c]);
  }
  for (size_t k = 0; k < state.points.size(); ++k) moved.points[k] += step.point[k];
  return moved;
}

// The bundle as LevenbergMarquardt's problem.
struct SchurProblem {
  using State = mmvo::State;
  using Linearisation = mmvo::Linearisation;
  using Step = mmvo::Step;
  const StereoRig& rig;
  const Layout& layout;
  const LocalBundle& bundle;
  std::vector<bool> active_points;  // points with an observation

  std::optional<Linearisation> Linearise(const State& state) const {
    return mmvo::Linearise(rig, layout, bundle, state);
  }
  std::optional<Step> Solve(const Linearisation& lin, double mu) const {
    return SolveDamped(layout, bundle, lin, mu);
  }
  double ModelDecrease(const Linearisation& lin, const Step& step, double mu) const {
    return mmvo::ModelDecrease(lin, step, mu);
  }
  State Moved(const State& state, const Step& step) const {
    return mmvo::Moved(layout, state, step);
  }
  std::optional<double> Cost(const State& state) const {
    return mmvo::Cost(rig, layout, bundle, state);
  }
  double StepNorm(const Step& step) const { return mmvo::StepNorm(step); }
  double StateNorm(const State& state) const {
    return mmvo::StateNorm(layout, state, active_points);
  }
};

}  // namespace

SchurSolveSummary SolveLocalBundleSchur(const StereoRig& rig,
                                        const BundleAdjustmentOptions& options,
                                        const std::vector<bool>& active, LocalBundle* bundle) {
  const Layout layout = MakeLayout(options, active, *bundle);
  if (layout.point_obs.empty()) return {};  // nothing measured: nothing to move
  State state;
  for (const Pose3& pose : bundle->cam_from_ref) {
    state.rotation.push_back(pose.linear());
    state.translation.push_back(pose.translation());
  }
  state.points = bundle->points_ref;
  SchurProblem problem{rig, layout, *bundle, std::vector<bool>(state.points.size())};
  for (size_t k = 0; k < state.points.size(); ++k) {
    problem.active_points[k] = layout.point_start[k + 1] > layout.point_start[k];
  }
  const LmSummary summary = LevenbergMarquardt(problem, options.local_iterations, &state);
  for (size_t c = 0; c < state.rotation.size(); ++c) {
    if (layout.free_of_camera[c] < 0) continue;
    const Eigen::Quaterniond q = Eigen::Quaterniond(state.rotation[c]).normalized();
    bundle->cam_from_ref[c] = MakePose(q.toRotationMatrix(), state.translation[c]);
  }
  bundle->points_ref = state.points;
  return summary;
}

}  // namespace mmvo
