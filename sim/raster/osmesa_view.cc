#include "sim/raster/osmesa_view.h"

#include <GL/osmesa.h>

#include <stdexcept>

#include "sim/raster/gl_draw.h"

namespace sim {
namespace internal {

void LoadMatrix(GLenum mode, const Eigen::Matrix4d& m) {
  glMatrixMode(mode);
  glLoadMatrixd(m.data());  // Eigen's default storage is column-major, as GL expects
}

void DrawMesh(const Mesh& mesh, const Pose3& world_from_mesh,
              const std::function<uint32_t(size_t)>& colour_of) {
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  const Eigen::Matrix4d m = world_from_mesh.matrix();
  glMultMatrixd(m.data());
  glBegin(GL_TRIANGLES);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const uint32_t rgb = colour_of(t);
    if (rgb == kSkip) continue;
    glColor3ub(GLubyte(rgb >> 16), GLubyte(rgb >> 8), GLubyte(rgb));
    for (int c = 0; c < 3; ++c) {
      const Vec3f& v = mesh.vertices[mesh.triangles[t][c]];
      glVertex3f(v.x(), v.y(), v.z());
    }
  }
  glEnd();
  glPopMatrix();
}

}  // namespace internal

namespace {

constexpr double kNear = 0.05, kFar = 200.0;  // clipping depths [m]

OSMesaContext Context(void* p) { return static_cast<OSMesaContext>(p); }

// Instance colours: 0x01RRGG-style ids, so black (0) stays "no surface".
uint32_t IdColour(int instance) { return 0x010000u | uint32_t(instance & 0xFFFF); }

// GL eye frame (x right, y up, looking down -z) from the optical frame (x right, y down, z ahead).
Eigen::Matrix4d EyeFromOptical() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(1, 1) = -1;
  m(2, 2) = -1;
  return m;
}

}  // namespace

std::vector<double> PinholeProjection(const mmvo::PinholeCamera& c, double near_m, double far_m) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  // x_clip = (2 fx / W) x_e + (1 - 2 cx / W) z_e, w_clip = -z_e: x_ndc = 2 u / W - 1.
  p(0, 0) = 2 * c.fx / c.width;
  p(0, 2) = 1 - 2 * c.cx / c.width;
  // y_ndc = 1 - 2 v / H: window y counts from the bottom, image v from the top.
  p(1, 1) = 2 * c.fy / c.height;
  p(1, 2) = 2 * c.cy / c.height - 1;
  p(2, 2) = -(far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2 * far_m * near_m / (far_m - near_m);
  p(3, 2) = -1;
  return std::vector<double>(p.data(), p.data() + 16);
}

OsmesaView::OsmesaView(const World& world, std::vector<int> mover_ids, int width, int height)
    : world_(world), mover_ids_(std::move(mover_ids)), width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::invalid_argument("OsmesaView: empty canvas");
  if (mover_ids_.size() != world.mover_meshes.size()) {
    throw std::invalid_argument("OsmesaView: one id per mover mesh expected");
  }
  canvas_.assign(size_t(width) * height * 4, 0);  // first: nothing to release if it throws
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 32, 0, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create a context with a 32-bit depth");
}

OsmesaView::~OsmesaView() {
  if (context_) OSMesaDestroyContext(Context(context_));
}

void OsmesaView::Begin(float r, float g, float b) {
  if (!OSMesaMakeCurrent(Context(context_), canvas_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  glViewport(0, 0, width_, height_);
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);  // Embree hits both sides of a triangle
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClearColor(r, g, b, 0);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::vector<uint8_t> OsmesaView::ReadRgb() const {
  glFinish();
  std::vector<uint8_t> rgb(size_t(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const uint8_t* row = &canvas_[size_t(height_ - 1 - y) * width_ * 4];  // bottom row first
    for (int x = 0; x < width_; ++x) {
      for (int c = 0; c < 3; ++c) rgb[(size_t(y) * width_ + x) * 3 + c] = row[4 * x + c];
    }
  }
  return rgb;
}

RasterTruth OsmesaView::Render(const mmvo::PinholeCamera& camera, const Pose3& world_from_cam,
                               const std::vector<Pose3>& world_from_objects) {
  if (camera.width != width_ || camera.height != height_) {
    throw std::invalid_argument("OsmesaView::Render: camera and canvas sizes differ");
  }
  if (world_from_objects.size() != world_.mover_meshes.size()) {
    throw std::invalid_argument("OsmesaView::Render: one pose per mover expected");
  }
  Begin(0, 0, 0);
  const std::vector<double> projection = PinholeProjection(camera, kNear, kFar);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  internal::LoadMatrix(GL_MODELVIEW, EyeFromOptical() * world_from_cam.inverse().matrix());
  internal::DrawMesh(world_.static_mesh, Pose3::Identity(), [](size_t) { return IdColour(0); });
  for (size_t k = 0; k < world_.mover_meshes.size(); ++k) {
    const uint32_t colour = IdColour(mover_ids_[k]);
    internal::DrawMesh(world_.mover_meshes[k], world_from_objects[k],
                       [colour](size_t) { return colour; });
  }
  glFinish();
  std::vector<float> window_depth(size_t(width_) * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, window_depth.data());
  RasterTruth truth{mmvo::ImageF(width_, height_), mmvo::Image16(width_, height_)};
  for (int y = 0; y < height_; ++y) {
    const int gl_row = height_ - 1 - y;
    for (int x = 0; x < width_; ++x) {
      const size_t i = size_t(gl_row) * width_ + x;
      const uint8_t* rgba = &canvas_[4 * i];
      if (rgba[0] == 0) continue;  // nothing drawn: the clear colour
      const double d = window_depth[i];
      const double z_ndc = 2 * d - 1;
      truth.depth_m.at(x, y) = float(2 * kFar * kNear / ((kFar + kNear) - z_ndc * (kFar - kNear)));
      truth.instance.at(x, y) = uint16_t(rgba[1] << 8 | rgba[2]);
    }
  }
  return truth;
}

}  // namespace sim
