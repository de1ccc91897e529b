// Builds the triangles of the static world: walls along the free-space outline, floor and
// ceiling per corridor segment and open area, light panels, skirting, props; and a box per mover.
#include <cmath>
#include <map>
#include <tuple>

#include "sim/scenario/scenario_yaml.h"
#include "sim/world/floor_outline.h"
#include "sim/world/materials.h"
#include "sim/world/polyline.h"
#include "sim/world/props.h"
#include "sim/world/world.h"

namespace sim {
namespace {

// Coplanar floors (and ceilings) of overlapping regions are separated by this much per region
// so the nearer one wins deterministically; small against the 1 mm depth resolution.
constexpr float kLayerStep_m = 0.0002f;

Vec3f At(const Vec2& p, double z) { return Vec3f(float(p.x()), float(p.y()), float(z)); }

struct Region {
  const Corridor* corridor = nullptr;  // either a corridor ...
  const OpenArea* area = nullptr;      // ... or an open area
  std::unique_ptr<Polyline> centre;
  uint32_t wall = 0, floor = 0, ceiling = 0;
  double height = 0;

  bool Contains(const Vec2& p) const {
    if (corridor) return centre->Distance(p) <= corridor->width_m / 2 + 1e-6;
    const Vec2 ax(std::cos(area->yaw_rad), std::sin(area->yaw_rad));
    const Vec2 d = p - area->centre;
    return std::abs(d.dot(ax)) <= area->size.x() / 2 + 1e-6 &&
           std::abs(d.dot(LeftNormal(ax))) <= area->size.y() / 2 + 1e-6;
  }
};

Face PlanarFace(const Vec3f& origin, const Vec3f& u, const Vec3f& v, const Vec3f& n,
                uint32_t material) {
  return Face{origin, u, v, n, material};
}

class Builder {
 public:
  Builder(const Scenario& scenario, bool textures) : scenario_(scenario), materials_(textures) {}

  World Build() {
    world_.outline = BuildFloorOutline(scenario_.floor_plan);
    world_.ambient = float(scenario_.floor_plan.lighting.ambient);
    MakeRegions();
    AddWalls();
    AddFloorsAndCeilings();
    AddLights();
    if (scenario_.floor_plan.skirting.enabled) AddSkirting();
    AddProps(scenario_, world_.outline, materials_, world_.static_mesh);
    AddMovers();
    world_.materials = materials_.Take();
    return std::move(world_);
  }

 private:
  void MakeRegions() {
    for (const Corridor& c : scenario_.floor_plan.corridors) {
      Region r;
      r.corridor = &c;
      r.centre = std::make_unique<Polyline>(c.centre_line);
      r.height = c.height_m;
      r.wall = materials_.Get(c.wall);
      r.floor = materials_.Get(c.floor);
      r.ceiling = materials_.Get(c.ceiling);
      regions_.push_back(std::move(r));
    }
    for (const OpenArea& a : scenario_.floor_plan.open_areas) {
      Region r;
      r.area = &a;
      r.height = a.height_m;
      r.wall = materials_.Get(a.wall);
      r.floor = materials_.Get(a.floor);
      r.ceiling = materials_.Get(a.ceiling);
      regions_.push_back(std::move(r));
    }
    for (const Region& r : regions_)
      world_.max_height = std::max(world_.max_height, float(r.height));
  }

  const Region& RegionAt(const Vec2& p) const {
    for (const Region& r : regions_) {
      if (r.Contains(p)) return r;
    }
    return regions_.front();
  }

  // Walls rise from the floor to the highest ceiling (where a lower ceiling meets a higher one,
  // the part above the lower ceiling is hidden behind it). Texture u runs along the loop.
  void AddWalls() {
    const float top = world_.max_height;
    for (const auto& loop : world_.outline.loops) {
      double u = 0;
      for (size_t i = 0; i < loop.size(); ++i) {
        const Vec2& a = loop[i];
        const Vec2& b = loop[(i + 1) % loop.size()];
        const double length = (b - a).norm();
        const Vec2 d = (b - a) / length;
        const Vec2 inward = LeftNormal(d);
        const Region& region = RegionAt((a + b) / 2 + inward * 0.05);
        // u runs right to left along the loop as seen from inside (so prints read correctly).
        const Vec3f u_axis = -At(d, 0);
        const Face face = PlanarFace(At(a, 0) + u_axis * float(u), u_axis, Vec3f::UnitZ(),
                                     At(inward, 0), region.wall);
        world_.static_mesh.AddQuad(At(b, 0), At(a, 0), At(a, top), At(b, top), face);
        u += length;
      }
    }
  }

  // One rectangle per corridor segment, extended past inner corners by the mitre so corners
  // are covered; overlaps of one region share the world-xy texture frame, so they look alike.
  void AddFloorsAndCeilings() {
    for (size_t k = 0; k < regions_.size(); ++k) {
      const Region& r = regions_[k];
      const float lift = kLayerStep_m * k;
      for (const auto& quad : RegionQuads(r)) {
        AddFloorQuad(quad, lift, r.floor);
        AddCeilingQuad(quad, float(r.height) - lift, r.ceiling);
      }
    }
  }

  std::vector<std::array<Vec2, 4>> RegionQuads(const Region& r) const {
    std::vector<std::array<Vec2, 4>> quads;
    if (r.area) {
      const OpenArea& a = *r.area;
      const Vec2 ax(std::cos(a.yaw_rad), std::sin(a.yaw_rad));
      const Vec2 hx = ax * a.size.x() / 2, hy = LeftNormal(ax) * a.size.y() / 2;
      quads.push_back(
          {a.centre - hx - hy, a.centre + hx - hy, a.centre + hx + hy, a.centre - hx + hy});
      return quads;
    }
    const auto& pts = r.centre->points();
    const double half = r.corridor->width_m / 2;
    for (int i = 0; i + 1 < int(pts.size()); ++i) {
      const Vec2 d = (pts[i + 1] - pts[i]).normalized();
      const double back = i > 0 ? MitreExtension(pts[i - 1], pts[i], pts[i + 1], half) : 0;
      const double ahead =
          i + 2 < int(pts.size()) ? MitreExtension(pts[i], pts[i + 1], pts[i + 2], half) : 0;
      const Vec2 a = pts[i] - d * back, b = pts[i + 1] + d * ahead;
      const Vec2 n = LeftNormal(d) * half;
      quads.push_back({a - n, b - n, b + n, a + n});
    }
    return quads;
  }

  static double MitreExtension(const Vec2& a, const Vec2& b, const Vec2& c, double half) {
    const Vec2 d0 = (b - a).normalized(), d1 = (c - b).normalized();
    const double turn = std::acos(std::clamp(d0.dot(d1), -1.0, 1.0));
    return half * std::tan(turn / 2) + 0.01;
  }

  void AddFloorQuad(const std::array<Vec2, 4>& q, float z, uint32_t material) {
    const Face face =
        PlanarFace(Vec3f(0, 0, z), Vec3f::UnitX(), Vec3f::UnitY(), Vec3f::UnitZ(), material);
    world_.static_mesh.AddQuad(At(q[0], z), At(q[1], z), At(q[2], z), At(q[3], z), face);
  }

  void AddCeilingQuad(const std::array<Vec2, 4>& q, float z, uint32_t material) {
    const Face face =
        PlanarFace(Vec3f(0, 0, z), Vec3f::UnitX(), Vec3f::UnitY(), -Vec3f::UnitZ(), material);
    world_.static_mesh.AddQuad(At(q[3], z), At(q[2], z), At(q[1], z), At(q[0], z), face);
  }

  // Light panels every spacing_m along each corridor's centre line and on a grid over each open
  // area; each is also a point light just below the panel.
  void AddLights() {
    const Lighting& lighting = scenario_.floor_plan.lighting;
    const uint32_t emitter = materials_.Emitter(1.0f);
    for (const Region& r : regions_) {
      for (const Vec2& p : LightPositions(r, lighting.spacing_m)) {
        const float z = float(r.height) - 0.002f;
        const float h = float(lighting.panel_size_m / 2);
        const Face face =
            PlanarFace(Vec3f(0, 0, z), Vec3f::UnitX(), Vec3f::UnitY(), -Vec3f::UnitZ(), emitter);
        const Vec3f c = At(p, z);
        world_.static_mesh.AddQuad(c + Vec3f(-h, h, 0), c + Vec3f(h, h, 0), c + Vec3f(h, -h, 0),
                                   c + Vec3f(-h, -h, 0), face);
        // Scaled so a panel 2.5 m above a floor point gives it irradiance 1 x intensity before the
        // light's reach window (LightGrid) fades it.
        world_.lights.push_back({c - Vec3f(0, 0, 0.05f), float(lighting.intensity * 2.5 * 2.5)});
      }
    }
  }

  std::vector<Vec2> LightPositions(const Region& r, double spacing) const {
    std::vector<Vec2> out;
    if (r.corridor) {
      for (double s = spacing / 2; s < r.centre->Length(); s += spacing) {
        out.push_back(r.centre->PointAt(s));
      }
      return out;
    }
    const OpenArea& a = *r.area;
    const Vec2 ax(std::cos(a.yaw_rad), std::sin(a.yaw_rad)), ay = LeftNormal(ax);
    const int nx = std::max(1, int(a.size.x() / spacing)),
              ny = std::max(1, int(a.size.y() / spacing));
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        out.push_back(a.centre + ax * (a.size.x() * ((i + 0.5) / nx - 0.5)) +
                      ay * (a.size.y() * ((j + 0.5) / ny - 0.5)));
      }
    }
    return out;
  }

  void AddSkirting() {
    const Skirting& sk = scenario_.floor_plan.skirting;
    const uint32_t material = materials_.Get(sk.texture);
    for (const auto& loop : world_.outline.loops) {
      for (size_t i = 0; i < loop.size(); ++i) {
        const Vec2& a = loop[i];
        const Vec2& b = loop[(i + 1) % loop.size()];
        const Vec2 d = (b - a).normalized(), inward = LeftNormal(d);
        const Vec2 mid = (a + b) / 2 + inward * (sk.depth_m / 2);
        Eigen::Matrix3f axes;
        axes.col(0) = At(d, 0);
        axes.col(1) = At(inward, 0);
        axes.col(2) = Vec3f::UnitZ();
        const Vec3f half(float((b - a).norm() / 2), float(sk.depth_m / 2), float(sk.height_m / 2));
        world_.static_mesh.AddBox(At(mid, sk.height_m / 2), axes, half, material, 0);
      }
    }
  }

  void AddMovers() {
    for (const Mover& mover : scenario_.movers) {
      Mesh mesh;
      const Vec3f half = (mover.size / 2).cast<float>();
      mesh.AddBox(Vec3f::Zero(), Eigen::Matrix3f::Identity(), half, materials_.Get(mover.texture),
                  0.37f * mover.id);
      world_.mover_meshes.push_back(std::move(mesh));
    }
  }

  const Scenario& scenario_;
  World world_;
  MaterialTable materials_;
  std::vector<Region> regions_;
};

}  // namespace

uint32_t MaterialTable::Get(const TextureSpec& spec) {
  const auto key = std::make_tuple(spec.name, spec.seed, spec.scale, spec.contrast, spec.albedo);
  const auto it = by_spec_.find(key);
  if (it != by_spec_.end()) return it->second;
  if (!textures_ && !IsTextureName(spec.name)) MakeTexture(spec);  // throws, naming the known
  materials_.push_back(Material{textures_ ? MakeTexture(spec) : nullptr, 0.0f});
  return by_spec_[key] = uint32_t(materials_.size() - 1);
}

uint32_t MaterialTable::Emitter(float radiance) {
  materials_.push_back(Material{nullptr, radiance});
  return uint32_t(materials_.size() - 1);
}

World BuildWorld(const Scenario& scenario, bool textures) {
  return Builder(scenario, textures).Build();
}

}  // namespace sim
