#include "mmvo/odometry/pose_bundle.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "mmvo/geometry/pose.h"
#include "mmvo/odometry/bundle_terms.h"

namespace mmvo {
namespace {

struct PoseProblem {
  struct State {
    Mat3 rotation;  // cam_from_ref
    Vec3 translation;
  };
  struct Linearisation {
    double cost = 0;
    Mat6 hessian = Mat6::Zero();
    Vec6 gradient = Vec6::Zero();
  };
  using Step = Vec6;

  const StereoRig& rig;
  const BundleAdjustmentOptions& options;
  const std::vector<PoseObservation>& observations;
  const std::vector<bool>& active;
  const PosePrior* prior;

  double Threshold(const Measurement& m) const {
    return m.u_right >= 0 ? options.chi2_stereo : options.chi2_mono;
  }

  // Adds observation i's robustified square, and with `lin`'s normal equations; false behind
  // the camera.
  template <int N>
  bool Add(const State& state, size_t i, Linearisation* lin, double* cost) const {
    const PoseObservation& obs = observations[i];
    Eigen::Matrix<double, N, 1> r;
    Eigen::Matrix<double, N, 6> d_pose;
    if (!ReprojectionResidual<N>(rig, obs.measurement, 1.0 / options.pixel_sigma_px, state.rotation,
                                 state.translation, obs.point_ref, &r, lin ? &d_pose : nullptr,
                                 nullptr)) {
      return false;
    }
    const HuberWeight robust = Huber(r.squaredNorm(), Threshold(obs.measurement));
    *cost += 0.5 * robust.rho;
    if (lin) {
      const Eigen::Matrix<double, 6, N> weighted = robust.weight * d_pose.transpose();
      lin->hessian.noalias() += weighted * d_pose;
      lin->gradient.noalias() += weighted * r;
    }
    return true;
  }

  double AddPrior(const State& state, Linearisation* lin) const {
    if (!prior) return 0;
    return AddPriorTerm(*prior, state.rotation, state.translation, lin ? &lin->hessian : nullptr,
                        lin ? &lin->gradient : nullptr);
  }

  // The cost at `state`, and with `lin` the normal equations; none behind a camera.
  std::optional<double> Evaluate(const State& state, Linearisation* lin) const {
    double cost = 0;
    for (size_t i = 0; i < observations.size(); ++i) {
      if (!active[i]) continue;
      const bool ok = observations[i].measurement.u_right >= 0 ? Add<3>(state, i, lin, &cost)
                                                               : Add<2>(state, i, lin, &cost);
      if (!ok) return std::nullopt;
    }
    return cost + AddPrior(state, lin);
  }

  std::optional<Linearisation> Linearise(const State& state) const {
    Linearisation lin;
    const std::optional<double> cost = Evaluate(state, &lin);
    if (!cost) return std::nullopt;
    lin.cost = *cost;
    return lin;
  }
  std::optional<double> Cost(const State& state) const { return Evaluate(state, nullptr); }
  std::optional<Step> Solve(const Linearisation& lin, double mu) const {
    const Eigen::LLT<Mat6> llt(Damped<6>(lin.hessian, mu));
    if (llt.info() != Eigen::Success) return std::nullopt;
    return Step(llt.solve(-lin.gradient));
  }
  double ModelDecrease(const Linearisation& lin, const Step& step, double mu) const {
    double decrease = 0;
    AddModelDecrease<6>(lin.hessian, lin.gradient, step, mu, &decrease);
    return 0.5 * decrease;
  }
  State Moved(const State& state, const Step& step) const {
    State moved = state;
    StepPose(step, &moved.rotation, &moved.translation);
    return moved;
  }
  double StepNorm(const Step& step) const { return step.norm(); }
  // Ceres holds the pose as seven numbers: the translation and a unit quaternion.
  double StateNorm(const State& state) const {
    return std::sqrt(state.translation.squaredNorm() + 1);
  }
};

}  // namespace

LmSummary SolvePoseOnly(const StereoRig& rig, const BundleAdjustmentOptions& options,
                        const std::vector<PoseObservation>& observations,
                        const std::vector<bool>& active, const PosePrior* prior,
                        Pose3* cam_from_ref) {
  const PoseProblem problem{rig, options, observations, active, prior};
  PoseProblem::State state{cam_from_ref->linear(), cam_from_ref->translation()};
  const LmSummary summary = LevenbergMarquardt(problem, options.pose_iterations, &state);
  const Eigen::Quaterniond q = Eigen::Quaterniond(state.rotation).normalized();
  *cam_from_ref = MakePose(q.toRotationMatrix(), state.translation);
  return summary;
}

}  // namespace mmvo
