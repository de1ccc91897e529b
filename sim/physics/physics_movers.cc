#include "sim/physics/physics_movers.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace sim {
namespace {

btTransform ToBullet(const Pose3& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Vec3 t = pose.translation();
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(t.x(), t.y(), t.z()));
}

Pose3 FromBullet(const btTransform& transform) {
  const btQuaternion q = transform.getRotation();
  const btVector3 t = transform.getOrigin();
  Pose3 pose = Pose3::Identity();
  pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  pose.translation() = Vec3(t.x(), t.y(), t.z());
  return pose;
}

// A kinematic body follows its scripted motion: Bullet asks for the transform at every step
// and derives the velocity with which it pushes from two successive ones.
class Follow : public btMotionState {
 public:
  Follow(const Motion* motion, double lift_m, const double* time_s)
      : motion_(motion), lift_m_(lift_m), time_s_(time_s) {}
  void getWorldTransform(btTransform& transform) const override {
    // world_from_body (base or object) lifted to the centre of the body's box.
    Pose3 world_from_box = motion_->PoseAt(*time_s_);
    world_from_box.translation().z() += lift_m_;
    transform = ToBullet(world_from_box);
  }
  void setWorldTransform(const btTransform&) override {}

 private:
  const Motion* motion_;
  double lift_m_;
  const double* time_s_;
};

struct Body {
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btMotionState> state;
  std::unique_ptr<btRigidBody> body;
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsOptions& o)
      : dispatcher_(&configuration_),
        world_(&dispatcher_, &broadphase_, &solver_, &configuration_) {
    world_.setGravity(btVector3(0, 0, -o.gravity_mps2));
    world_.getSolverInfo().m_numIterations = o.solver_iterations;
  }
  ~PhysicsWorld() {
    for (Body& b : bodies_) world_.removeRigidBody(b.body.get());
  }

  // The floor as one plane (a box landing across the floor's triangle edges would catch on
  // them), everything else as a triangle mesh.
  void AddStatic(const Mesh& mesh) {
    Body floor;
    floor.shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    floor.state = std::make_unique<btDefaultMotionState>();
    floor.body = std::make_unique<btRigidBody>(0, floor.state.get(), floor.shape.get());
    floor.body->setFriction(1.0);
    floor.body->setRestitution(1.0);  // Bullet multiplies: the box's own restitution counts
    Add(std::move(floor));
    triangles_ = std::make_unique<btTriangleMesh>();
    for (size_t k = 0; k < mesh.triangles.size(); ++k) {
      const Eigen::Vector3i& t = mesh.triangles[k];
      float top = -1e9f;
      for (int c = 0; c < 3; ++c) top = std::max(top, mesh.vertices[t[c]].z());
      if (mesh.faces[k].normal.z() > 0.9f && top < 0.01f) continue;  // the floor plane has it
      btVector3 v[3];
      for (int c = 0; c < 3; ++c) {
        const Vec3f& p = mesh.vertices[t[c]];
        v[c] = btVector3(p.x(), p.y(), p.z());
      }
      triangles_->addTriangle(v[0], v[1], v[2]);
    }
    Body b;
    b.shape = std::make_unique<btBvhTriangleMeshShape>(triangles_.get(), true);
    b.state = std::make_unique<btDefaultMotionState>();
    b.body = std::make_unique<btRigidBody>(0, b.state.get(), b.shape.get());
    b.body->setFriction(1.0);
    b.body->setRestitution(1.0);
    Add(std::move(b));
  }

  void AddKinematic(const Vec3& size, const Motion* motion, double lift_m) {
    Body b;
    b.shape = std::make_unique<btBoxShape>(btVector3(size.x() / 2, size.y() / 2, size.z() / 2));
    b.state = std::make_unique<Follow>(motion, lift_m, &time_s_);
    b.body = std::make_unique<btRigidBody>(0, b.state.get(), b.shape.get());
    b.body->setCollisionFlags(b.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    b.body->setActivationState(DISABLE_DEACTIVATION);
    // Bumpers and box sides are smoother than the floor: with 1 here, the vertical friction
    // at the pusher's face would hold a tall box upright that the push should tip over.
    b.body->setFriction(0.3);
    b.body->setRestitution(1.0);
    Add(std::move(b));
  }

  btRigidBody* AddDynamic(const Mover& m) {
    const MoverScript& s = m.script;
    Body b;
    b.shape =
        std::make_unique<btBoxShape>(btVector3(m.size.x() / 2, m.size.y() / 2, m.size.z() / 2));
    btVector3 inertia(0, 0, 0);
    b.shape->calculateLocalInertia(s.mass_kg, inertia);
    const Pose3 world_from_object_start(
        Eigen::Translation3d(s.centre.x(), s.centre.y(), m.size.z() / 2 + s.drop_height_m) *
        Eigen::AngleAxisd(s.start_yaw_rad, Vec3::UnitZ()));
    b.state = std::make_unique<btDefaultMotionState>(ToBullet(world_from_object_start));
    btRigidBody::btRigidBodyConstructionInfo info(s.mass_kg, b.state.get(), b.shape.get(), inertia);
    info.m_friction = s.friction;
    info.m_restitution = s.restitution;
    b.body = std::make_unique<btRigidBody>(info);
    b.body->setActivationState(DISABLE_DEACTIVATION);  // a kinematic push must always act
    btRigidBody* body = b.body.get();
    Add(std::move(b));
    return body;
  }

  void Step(double t_end, double dt) {
    time_s_ = t_end;  // kinematic bodies move to where they are at the end of the step
    world_.stepSimulation(btScalar(dt), 0);
  }

 private:
  void Add(Body b) {
    world_.addRigidBody(b.body.get());
    bodies_.push_back(std::move(b));
  }

  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::unique_ptr<btTriangleMesh> triangles_;
  std::vector<Body> bodies_;
  double time_s_ = 0;
};

}  // namespace

std::string PhysicsOptions::Check() const {
  if (!(step_s > 0 && step_s <= 0.05)) return "step_s in (0, 0.05] expected";
  if (solver_iterations < 1) return "solver_iterations must be >= 1";
  if (!(gravity_mps2 >= 0)) return "gravity_mps2 must be >= 0";
  return "";
}

RecordedMotion::RecordedMotion(double step_s, std::vector<Pose3> poses)
    : step_s_(step_s), poses_(std::move(poses)) {
  if (!(step_s > 0) || poses_.empty()) throw std::invalid_argument("RecordedMotion: no poses");
}

Pose3 RecordedMotion::PoseAt(double t) const {
  const double f = std::clamp(t / step_s_, 0.0, double(poses_.size() - 1));
  const size_t k = std::min(size_t(f), poses_.size() - 1);
  if (k + 1 >= poses_.size()) return poses_.back();
  const double w = f - double(k);
  const Pose3& a = poses_[k];
  const Pose3& b = poses_[k + 1];
  Pose3 pose = Pose3::Identity();
  pose.linear() =
      Eigen::Quaterniond(a.linear()).slerp(w, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  pose.translation() = (1 - w) * a.translation() + w * b.translation();
  return pose;
}

std::vector<std::unique_ptr<Motion>> SimulatePhysicsMovers(
    const Scenario& scenario, const World& world, const RobotMotion& robot,
    const std::vector<const Motion*>& scripted, const PhysicsOptions& o) {
  mmvo::CheckOptions(o, "physics options");
  if (scripted.size() != scenario.movers.size()) {
    throw std::invalid_argument("SimulatePhysicsMovers: one slot per scenario mover expected");
  }
  std::vector<std::unique_ptr<Motion>> result(scenario.movers.size());
  std::vector<size_t> dynamic;
  for (size_t k = 0; k < scenario.movers.size(); ++k) {
    if (scenario.movers[k].script.type == MoverScript::Type::kPhysics) dynamic.push_back(k);
  }
  if (dynamic.empty()) return result;
  PhysicsWorld physics(o);
  physics.AddStatic(world.static_mesh);
  physics.AddKinematic(scenario.robot.body_size, &robot, scenario.robot.body_size.z() / 2);
  for (size_t k = 0; k < scenario.movers.size(); ++k) {
    if (scripted[k]) physics.AddKinematic(scenario.movers[k].size, scripted[k], 0);
  }
  std::vector<btRigidBody*> bodies;
  std::vector<std::vector<Pose3>> poses(dynamic.size());
  std::vector<bool> kicked(dynamic.size(), false);
  for (size_t d = 0; d < dynamic.size(); ++d) {
    bodies.push_back(physics.AddDynamic(scenario.movers[dynamic[d]]));
    poses[d].push_back(FromBullet(bodies[d]->getWorldTransform()));
  }
  const int steps = int(std::ceil(scenario.duration_s / o.step_s)) + 1;
  for (int i = 0; i < steps; ++i) {
    const double t = i * o.step_s;
    for (size_t d = 0; d < dynamic.size(); ++d) {
      const MoverScript& s = scenario.movers[dynamic[d]].script;
      if (!kicked[d] && t >= s.start_s - 1e-12) {
        // Added to what it has: a box still falling keeps falling.
        bodies[d]->setLinearVelocity(bodies[d]->getLinearVelocity() +
                                     btVector3(s.velocity.x(), s.velocity.y(), 0));
        bodies[d]->setAngularVelocity(bodies[d]->getAngularVelocity() +
                                      btVector3(0, 0, s.spin_rad_s));
        kicked[d] = true;
      }
    }
    physics.Step(t + o.step_s, o.step_s);
    for (size_t d = 0; d < dynamic.size(); ++d) {
      poses[d].push_back(FromBullet(bodies[d]->getWorldTransform()));
    }
  }
  for (size_t d = 0; d < dynamic.size(); ++d) {
    result[dynamic[d]] = std::make_unique<RecordedMotion>(o.step_s, std::move(poses[d]));
  }
  return result;
}

std::vector<std::unique_ptr<Motion>> MakeAllMoverMotions(const Scenario& scenario,
                                                         const World& world,
                                                         const RobotMotion& robot,
                                                         const PhysicsOptions& options) {
  std::vector<std::unique_ptr<Motion>> motions;
  std::vector<const Motion*> scripted;
  for (const Mover& m : scenario.movers) {
    const bool physics = m.script.type == MoverScript::Type::kPhysics;
    motions.push_back(physics ? nullptr : MakeMoverMotion(m, robot));
    scripted.push_back(motions.back().get());
  }
  std::vector<std::unique_ptr<Motion>> simulated =
      SimulatePhysicsMovers(scenario, world, robot, scripted, options);
  for (size_t k = 0; k < motions.size(); ++k) {
    if (simulated[k]) motions[k] = std::move(simulated[k]);
  }
  return motions;
}

}  // namespace sim
