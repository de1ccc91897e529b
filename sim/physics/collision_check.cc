#include "sim/physics/collision_check.h"

#include <btBulletCollisionCommon.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "mmvo/io/check_options.h"
#include "sim/physics/physics_movers.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace {

btTransform ToBullet(const Pose3& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const Vec3 t = pose.translation();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.x(), t.y(), t.z()));
}

// Walls, props and anything else the bodies can run into: every triangle that is not the
// floor (facing up at z = 0) or a ceiling or light panel (facing down).
std::unique_ptr<btTriangleMesh> Obstacles(const Mesh& mesh) {
  auto triangles = std::make_unique<btTriangleMesh>();
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Face& face = mesh.faces[t];
    float top = -1e9f;
    for (int c = 0; c < 3; ++c) top = std::max(top, mesh.vertices[mesh.triangles[t][c]].z());
    if (face.normal.z() < -0.9f || (face.normal.z() > 0.9f && top < 0.01f)) continue;
    btVector3 v[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3f& p = mesh.vertices[mesh.triangles[t][c]];
      v[c] = btVector3(p.x(), p.y(), p.z());
    }
    triangles->addTriangle(v[0], v[1], v[2]);
  }
  return triangles;
}

// One collision world over the sweep: the static obstacles, the robot and the movers as
// kinematic boxes moved to each sampled time.
class Sweep {
 public:
  Sweep(const Scenario& scenario, const World& world)
      : dispatcher_(&configuration_), world_(&dispatcher_, &broadphase_, &configuration_) {
    obstacles_ = Obstacles(world.static_mesh);
    if (obstacles_->getNumTriangles() > 0) {
      static_shape_ = std::make_unique<btBvhTriangleMeshShape>(obstacles_.get(), true);
      static_ = Add(static_shape_.get(), "the static world", "");
    }
    const Vec3 robot = scenario.robot.body_size / 2;
    shapes_.push_back(std::make_unique<btBoxShape>(btVector3(robot.x(), robot.y(), robot.z())));
    robot_ = Add(shapes_.back().get(), "the robot", scenario.robot.where);
    for (const Mover& m : scenario.movers) {
      const Vec3 half = m.size / 2;
      shapes_.push_back(std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z())));
      movers_.push_back(Add(shapes_.back().get(),
                            "mover '" + m.name + "' (id " + std::to_string(m.id) + ")", m.where));
      physics_.resize(objects_.size(), false);
      physics_.back() = m.script.type == MoverScript::Type::kPhysics;
    }
    robot_height_ = scenario.robot.body_size.z();
  }
  ~Sweep() {
    for (auto& o : objects_) world_.removeCollisionObject(o.get());
  }

  std::optional<Overlap> At(double t, const RobotMotion& robot,
                            const std::vector<const Motion*>& movers,
                            const CollisionCheckOptions& o) {
    // The robot's box stands on the floor: its centre is half its height above the base.
    Pose3 world_from_robot_box = robot.PoseAt(t);  // world_from_base
    world_from_robot_box.translation().z() += robot_height_ / 2;
    objects_[robot_]->setWorldTransform(ToBullet(world_from_robot_box));
    for (size_t k = 0; k < movers.size(); ++k) {
      objects_[movers_[k]]->setWorldTransform(ToBullet(movers[k]->PoseAt(t)));
    }
    world_.updateAabbs();
    world_.performDiscreteCollisionDetection();
    std::optional<Overlap> worst;
    for (int m = 0; m < dispatcher_.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher_.getManifoldByIndexInternal(m);
      double depth = 0;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        depth = std::max(depth, -double(manifold->getContactPoint(p).getDistance()));
      }
      const int i = manifold->getBody0()->getUserIndex(), j = manifold->getBody1()->getUserIndex();
      if (depth <= (IsPhysics(i) || IsPhysics(j) ? o.physics_tolerance_m : o.tolerance_m)) continue;
      int a = Rank(manifold->getBody0()->getUserIndex());
      int b = Rank(manifold->getBody1()->getUserIndex());
      if (a > b) std::swap(a, b);
      // Deterministic choice among several: the pair that comes first in scenario order.
      if (!worst || std::make_pair(a, b) < best_pair_) {
        const auto &first = names_[ObjectOf(a)], &second = names_[ObjectOf(b)];
        worst = Overlap{first.first, second.first, first.second, t, depth};
        best_pair_ = {a, b};
      }
    }
    return worst;
  }

 private:
  // Order of the bodies in messages: the robot, the movers in scenario order, the static world.
  bool IsPhysics(int object) const { return object < int(physics_.size()) && physics_[object]; }
  int Rank(int object) const { return object == static_ ? int(objects_.size()) : object; }
  int ObjectOf(int rank) const { return rank == int(objects_.size()) ? static_ : rank; }

  int Add(btCollisionShape* shape, const std::string& name, const std::string& where) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape);
    object->setUserIndex(int(objects_.size()));
    object->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
    world_.addCollisionObject(object.get());
    objects_.push_back(std::move(object));
    names_.push_back({name, where});
    return int(objects_.size()) - 1;
  }

  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  std::unique_ptr<btTriangleMesh> obstacles_;
  std::unique_ptr<btBvhTriangleMeshShape> static_shape_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  std::vector<std::pair<std::string, std::string>> names_;  // (name, scenario node)
  int robot_ = -1, static_ = -1;
  std::vector<int> movers_;
  std::vector<bool> physics_;  // per object: a physics mover
  double robot_height_ = 0;
  std::pair<int, int> best_pair_;
};

std::string Format(double v, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace

std::string CollisionCheckOptions::Check() const {
  if (!(step_s > 0)) return "step_s must be > 0";
  if (!(tolerance_m >= 0 && physics_tolerance_m >= 0)) return "tolerances must be >= 0";
  return "";
}

std::optional<Overlap> FindOverlap(const Scenario& scenario, const World& world,
                                   const RobotMotion& robot,
                                   const std::vector<const Motion*>& movers,
                                   const CollisionCheckOptions& o) {
  mmvo::CheckOptions(o, "collision check options");
  if (movers.size() != scenario.movers.size()) {
    throw std::invalid_argument("FindOverlap: one motion per scenario mover expected");
  }
  Sweep sweep(scenario, world);
  const int steps = int(std::floor(scenario.duration_s / o.step_s + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    if (auto overlap = sweep.At(i * o.step_s, robot, movers, o)) return overlap;
  }
  return std::nullopt;
}

std::optional<Overlap> FindOverlap(const Scenario& scenario, const CollisionCheckOptions& o) {
  const World world = BuildWorld(scenario, /*textures=*/false);
  const RobotMotion robot(scenario.robot, scenario.duration_s);
  const std::vector<std::unique_ptr<Motion>> owned = MakeAllMoverMotions(scenario, world, robot);
  std::vector<const Motion*> movers;
  for (const auto& m : owned) movers.push_back(m.get());
  return FindOverlap(scenario, world, robot, movers, o);
}

void CheckCollisions(const Scenario& scenario, const World& world, const RobotMotion& robot,
                     const std::vector<const Motion*>& movers, const CollisionCheckOptions& o) {
  if (const auto overlap = FindOverlap(scenario, world, robot, movers, o)) {
    throw ScenarioError(overlap->where + ": " + overlap->first + " and " + overlap->second +
                        " interpenetrate by " + Format(overlap->depth_m * 100, 3) +
                        " cm at t = " + Format(overlap->time_s, 4) + " s");
  }
}

}  // namespace sim
