#include "sim/dataset/overview.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "mmvo/io/check_options.h"
#include "sim/dataset/simulate.h"
#include "sim/raster/gl_draw.h"
#include "sim/raster/osmesa_view.h"
#include "sim/source/frame_source.h"

namespace sim {
namespace {

constexpr uint32_t kFloor = 0xE6E6E6, kRaised = 0x9A9A9A, kWall = 0x303030;
constexpr uint32_t kRobotPath = 0x1F5FD0, kRobot = 0x1F5FD0, kStart = 0x20A040;
// Mover colours, cycled (Tableau-like, distinguishable from the robot's blue).
constexpr uint32_t kMoverColours[] = {0xE15759, 0xF28E2B, 0x76B7B2, 0xB07AA1,
                                      0xEDC948, 0x9C755F, 0xFF9DA7, 0x59A14F};

void Colour(uint32_t rgb) { glColor3ub(GLubyte(rgb >> 16), GLubyte(rgb >> 8), GLubyte(rgb)); }

struct Bounds {
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  void Add(const Vec2& p) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
};

// Floor triangles light, other upward faces (pillar and skirting tops) darker; downward faces
// (ceiling, lights) and walls seen edge-on are left out.
uint32_t StaticColour(const Mesh& mesh, size_t t) {
  const Face& face = mesh.faces[t];
  if (face.normal.z() < 0.5) return 0;  // not drawn
  float top = 0;
  for (int c = 0; c < 3; ++c) top = std::max(top, mesh.vertices[mesh.triangles[t][c]].z());
  return top < 0.01f ? kFloor : kRaised;
}

void DrawPath(const std::vector<Vec2>& path, uint32_t rgb, float width) {
  glLineWidth(width);
  Colour(rgb);
  glBegin(GL_LINE_STRIP);
  for (const Vec2& p : path) glVertex3d(p.x(), p.y(), 0.5);
  glEnd();
}

// The robot's footprint as an arrow (0.5 m long, 0.4 m wide) pointing along its heading.
void DrawRobot(const Pose3& world_from_base, uint32_t rgb) {
  const Vec3 tip = world_from_base * Vec3(0.3, 0, 0), left = world_from_base * Vec3(-0.2, 0.2, 0),
             right = world_from_base * Vec3(-0.2, -0.2, 0);
  Colour(rgb);
  glBegin(GL_TRIANGLES);
  for (const Vec3& p : {tip, left, right}) glVertex3d(p.x(), p.y(), 0.9);
  glEnd();
}

}  // namespace

std::string OverviewOptions::Check() const {
  if (!(pixels_per_m > 0)) return "pixels_per_m must be > 0";
  if (!(margin_m >= 0)) return "margin_m must be >= 0";
  if (snapshots < 1) return "snapshots must be >= 1";
  if (max_side_px < 16) return "max_side_px must be >= 16";
  return "";
}

mmvo::ImageRgb RenderOverview(const Scenario& scenario, const OverviewOptions& o) {
  return RenderOverview(scenario, FrameSource(scenario, /*render=*/false), o);
}

mmvo::ImageRgb RenderOverview(const Scenario& scenario, const FrameSource& source,
                              const OverviewOptions& o) {
  mmvo::CheckOptions(o, "overview options");
  const World& world = source.world();
  Bounds bounds;
  for (const auto& loop : world.outline.loops) {
    for (const Vec2& p : loop) bounds.Add(p);
  }
  bounds.x0 -= o.margin_m, bounds.y0 -= o.margin_m, bounds.x1 += o.margin_m,
      bounds.y1 += o.margin_m;
  const double scale = std::min(
      o.pixels_per_m, o.max_side_px / std::max(bounds.x1 - bounds.x0, bounds.y1 - bounds.y0));
  const int width = std::max(1, int(std::lround((bounds.x1 - bounds.x0) * scale)));
  const int height = std::max(1, int(std::lround((bounds.y1 - bounds.y0) * scale)));
  OsmesaView canvas(world, std::vector<int>(world.mover_meshes.size(), 0), width, height);
  canvas.Begin(1, 1, 1);
  glDisable(GL_DEPTH_TEST);  // painter's order: floor, walls, paths, bodies
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(bounds.x0, bounds.x1, bounds.y0, bounds.y1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const Mesh& mesh = world.static_mesh;
  // Two passes so that raised tops (pillars, skirting) lie over the floor.
  for (const uint32_t pass : {kFloor, kRaised}) {
    internal::DrawMesh(mesh, Pose3::Identity(), [&](size_t t) {
      const uint32_t c = StaticColour(mesh, t);
      return c == pass ? c : internal::kSkip;
    });
  }
  glLineWidth(3);
  Colour(kWall);
  for (const auto& loop : world.outline.loops) {
    glBegin(GL_LINE_LOOP);
    for (const Vec2& p : loop) glVertex3d(p.x(), p.y(), 0.2);
    glEnd();
  }
  const int frames = FrameCount(scenario);
  std::vector<FrameTruth> truth;
  for (int i = 0; i < frames; ++i) truth.push_back(source.Truth(i));
  // Movers' paths wide and under the robot's, which often shares them (a lead box).
  for (size_t k = 0; k < world.mover_meshes.size(); ++k) {
    std::vector<Vec2> path;
    for (const FrameTruth& t : truth)
      path.push_back(t.world_from_objects[k].translation().head<2>());
    DrawPath(path, kMoverColours[k % std::size(kMoverColours)], 5);
  }
  std::vector<Vec2> robot_path;
  for (const FrameTruth& t : truth) robot_path.push_back(t.world_from_base.translation().head<2>());
  DrawPath(robot_path, kRobotPath, 2);
  // A 5 m scale bar in the lower left margin, with 1 m ticks.
  const Vec2 bar(bounds.x0 + 0.3 * o.margin_m, bounds.y0 + 0.4 * o.margin_m);
  DrawPath({bar, bar + Vec2(5, 0)}, kWall, 3);
  for (int m = 0; m <= 5; ++m) {
    DrawPath({bar + Vec2(m, 0), bar + Vec2(m, m % 5 ? 0.12 : 0.25)}, kWall, 2);
  }
  for (int s = 0; s < o.snapshots; ++s) {
    const int i =
        o.snapshots == 1 ? 0 : int(std::lround(double(s) * (frames - 1) / (o.snapshots - 1)));
    for (size_t k = 0; k < world.mover_meshes.size(); ++k) {
      const uint32_t c = kMoverColours[k % std::size(kMoverColours)];
      const Mesh& box = world.mover_meshes[k];
      const Eigen::Matrix3f world_from_box = truth[i].world_from_objects[k].linear().cast<float>();
      internal::DrawMesh(box, truth[i].world_from_objects[k], [&](size_t t) {
        // The face looking up now: a tumbled box shows the side it lies on.
        return (world_from_box * box.faces[t].normal).z() > 0.5f ? c : internal::kSkip;
      });
    }
    DrawRobot(truth[i].world_from_base, kRobot);
  }
  DrawRobot(truth.front().world_from_base, kStart);  // on top: the start stays visible
  const std::vector<uint8_t> rgb = canvas.ReadRgb();
  mmvo::ImageRgb image(width, height);
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    image.pixels[p] = {rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]};
  }
  return image;
}

}  // namespace sim
