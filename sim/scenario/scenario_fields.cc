// The field tables of the sensor and surface structs (texture, camera, lidar, skirting,
// lighting), the docs forms of ranges and defaults, and the key tables of docs/scenarios.md.
// The tables of the floor plan's parts are in floor_plan_parse.cc, those of the robot, the
// movers and the top level in scenario_parse.cc, beside their context-dependent checks.
#include "sim/scenario/scenario_fields.h"

#include <cmath>

#include "sim/texture/texture.h"

namespace sim::internal {
namespace {

constexpr int kMaxImageSide = 16384;  // [px] beyond any camera we simulate
constexpr int kMaxSupersampling = 8;  // 64 rays per pixel is plenty for anti-aliasing

std::string ReadTextureName(const Value& value) {
  const std::string name = value.String();
  if (IsTextureName(name)) return name;
  const std::string hint = ClosestMatch(name, TextureNames());
  value.Fail("expected a texture name (one of " + OneOf(TextureNames()) + "), got " +
             value.Describe() + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

// Checks between camera keys, after all of them are read: either key may be the default one.
void CheckCamera(const MapReader& map, const CameraModel& camera) {
  if (camera.cx < 0 || camera.cx > camera.width) {
    map.At("cx").Fail("expected the principal point inside the image, cx in [0, " +
                      std::to_string(camera.width) + "], got " + FormatNumber(camera.cx));
  }
  if (camera.cy < 0 || camera.cy > camera.height) {
    map.At("cy").Fail("expected the principal point inside the image, cy in [0, " +
                      std::to_string(camera.height) + "], got " + FormatNumber(camera.cy));
  }
  if (camera.exposure_s > 1.0 / camera.fps) {
    map.At("exposure_s")
        .Fail("expected exposure_s <= 1 / fps = " + FormatNumber(1.0 / camera.fps) + " s, got " +
              FormatNumber(camera.exposure_s));
  }
}

void CheckLidar(const MapReader& map, const LidarModel& lidar) {
  if (lidar.range_max_m <= lidar.range_min_m) {
    map.At(map.Has("range_max_m") ? "range_max_m" : "range_min_m")
        .Fail("expected range_max_m > range_min_m = " + FormatNumber(lidar.range_min_m) + ", got " +
              FormatNumber(lidar.range_max_m));
  }
  if (lidar.sweep_s > 1.0 / lidar.rate_hz) {
    map.At(map.Has("sweep_s") ? "sweep_s" : "rate_hz")
        .Fail("expected sweep_s <= 1 / rate_hz = " + FormatNumber(1.0 / lidar.rate_hz) +
              " s, got " + FormatNumber(lidar.sweep_s));
  }
}

void CheckLighting(const MapReader& map, const Lighting& lighting) {
  if (lighting.panel_size_m > lighting.spacing_m) {
    map.At("panel_size_m")
        .Fail("expected panel_size_m <= spacing_m (" + FormatNumber(lighting.spacing_m) +
              " m), got " + FormatNumber(lighting.panel_size_m));
  }
}

// One markdown row per field: | `prefix.key` | type | unit | default | range | meaning |.
template <class S>
std::string Rows(const std::string& prefix, const FieldTable<S>& table, const S& defaults) {
  std::string text;
  for (const Field<S>& f : table) {
    std::string default_text = f.doc.default_text;
    if (default_text.empty())
      default_text = f.required || !f.default_of ? "-" : f.default_of(defaults);
    std::string range = f.doc.range.empty() ? f.range_text : f.doc.range;
    if (!f.doc.also.empty()) range += (range.empty() ? "" : ", ") + f.doc.also;
    const std::string cells[] = {
        "`" + prefix + f.key + "`", f.type, f.doc.unit, default_text, range, f.doc.meaning};
    text += "|";
    for (const std::string& cell : cells) text += cell.empty() ? " |" : " " + cell + " |";
    text += "\n";
  }
  return text;
}

const std::string kHeader =
    "| Key | Type | Unit | Default | Range | Meaning |\n|---|---|---|---|---|---|\n";

}  // namespace

std::string DocRange(const Range& range) {
  const std::string text = range.Describe();
  return text.starts_with("in ") ? text.substr(3) : text;
}

std::string OneOf(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string DocPoint(const Vec2& p) {
  return "[" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + "]";
}

std::string DocSize(const Vec3& p) {
  return "[" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ", " + FormatNumber(p.z()) + "]";
}

std::string DocString(const std::string& text) { return text.empty() ? "`\"\"`" : text; }

std::string DocEach(const Range& range) {
  const std::string text = DocRange(range);
  return text.empty() ? "" : "each " + text;
}

std::string DocDegrees(double rad, const std::string& unit) {
  const std::string deg = FormatDegrees(rad);
  if (deg.size() <= 8) return deg;
  return deg + " (" + FormatNumber(rad) + (unit == "deg/s" ? " rad/s)" : " rad)");
}

std::string DocTexture(const TextureSpec& spec) {
  const TextureSpec plain;
  std::string text = spec.name + ", seed " + std::to_string(spec.seed);
  if (spec.scale != plain.scale) text += ", scale " + FormatNumber(spec.scale);
  if (spec.contrast != plain.contrast) text += ", contrast " + FormatNumber(spec.contrast);
  if (spec.albedo != plain.albedo) text += ", albedo " + FormatNumber(spec.albedo);
  return text;
}

TextureSpec ReadTexture(const Value& value, TextureSpec spec) {
  if (value.node().IsScalar()) {
    spec.name = ReadTextureName(value);
    return spec;
  }
  if (!value.node().IsMap()) value.Expected("a texture name or a map {name, seed, ...}");
  return ReadMap(value, TextureFields(), spec);
}

void WriteTexture(YamlWriter& w, const std::string& key, const TextureSpec& spec) {
  w.BeginFlowMap(key);
  WriteFields(w, TextureFields(), spec);
  w.EndMap();
}

CameraModel ReadCamera(const Value& value) {
  return ReadMap(value, CameraFields(), CameraModel{}, CheckCamera);
}

LidarModel ReadLidar(const Value& value) {
  return ReadMap(value, LidarFields(), LidarModel{}, CheckLidar);
}

Skirting ReadSkirting(const Value& value) { return ReadMap(value, SkirtingFields()); }

Lighting ReadLighting(const Value& value) {
  return ReadMap(value, LightingFields(), Lighting{}, CheckLighting);
}

const FieldTable<TextureSpec>& TextureFields() {
  using T = TextureSpec;
  static const FieldTable<T> table = [] {
    Field<T> name = StringField<T>(
        "name", &T::name,
        {.meaning = "generator", .default_text = "the slot's", .range = "a texture name"});
    name.parse = [](const Value& v, T& s) { s.name = ReadTextureName(v); };
    return FieldTable<T>{
        name,
        UnsignedField<T>("seed", &T::seed,
                         {.meaning = "generator seed", .default_text = "the slot's"}),
        NumberField<T>("scale", &T::scale, Range::Positive(),
                       {.meaning = "feature size multiplier (2 = features twice as large)"}),
        NumberField<T>("contrast", &T::contrast, Range::NonNegative(),
                       {.meaning = "multiplies the deviation from the mean albedo"}),
        NumberField<T>("albedo", &T::albedo, Range::Closed(0, 1),
                       {.meaning = "mean albedo; 0 = the generator's own default"}),
    };
  }();
  return table;
}

const FieldTable<Skirting>& SkirtingFields() {
  using S = Skirting;
  static const FieldTable<S> table = {
      BoolField<S>("enabled", &S::enabled, {}),
      NumberField<S>("height_m", &S::height_m, Range::Positive(), {.unit = "m"}),
      NumberField<S>("depth_m", &S::depth_m, Range::Positive(),
                     {.unit = "m", .meaning = "out of the wall"}),
      TextureField<S>("texture", &S::texture, {}),
  };
  return table;
}

const FieldTable<Lighting>& LightingFields() {
  using L = Lighting;
  static const FieldTable<L> table = {
      NumberField<L>("spacing_m", &L::spacing_m, Range::Positive(),
                     {.unit = "m", .meaning = "between panels along a corridor"}),
      NumberField<L>("panel_size_m", &L::panel_size_m, Range::Positive(),
                     {.unit = "m", .meaning = "square panel edge", .also = "<= `spacing_m`"}),
      NumberField<L>("intensity", &L::intensity, Range::NonNegative(),
                     {.meaning = "scale of every panel's emitted power"}),
      NumberField<L>("ambient", &L::ambient, Range::Closed(0, 1),
                     {.meaning = "uniform irradiance fraction (inter-reflection stand-in)"}),
  };
  return table;
}

const FieldTable<CameraModel>& CameraFields() {
  using C = CameraModel;
  static const FieldTable<C> table = {
      IntegerField<C>("width", &C::width, 1, kMaxImageSide,
                      {.unit = "px", .meaning = "image width (ZED VGA)"}),
      IntegerField<C>("height", &C::height, 1, kMaxImageSide,
                      {.unit = "px", .meaning = "image height"}),
      NumberField<C>(
          "fx", &C::fx, Range::Positive(),
          {.unit = "px", .meaning = "focal length (about 87 deg horizontal field of view)"}),
      NumberField<C>("fy", &C::fy, Range::Positive(), {.unit = "px"}),
      NumberField<C>("cx", &C::cx, {},
                     {.unit = "px",
                      .meaning = "principal point, pixel centres at +0.5 (`calib.txt` holds cx - "
                                 "0.5, the OpenCV convention)",
                      .also = "[0, `width`]"}),
      NumberField<C>("cy", &C::cy, {},
                     {.unit = "px", .meaning = "the same for v", .also = "[0, `height`]"}),
      NumberField<C>("baseline_m", &C::baseline_m, Range::Positive(),
                     {.unit = "m", .meaning = "stereo baseline (ZED)"}),
      NumberField<C>("fps", &C::fps, Range::Positive(), {.unit = "1/s", .meaning = "frame rate"}),
      IntegerField<C>("supersampling", &C::supersampling, 1, kMaxSupersampling,
                      {.meaning = "n x n stratified samples per pixel"}),
      NumberField<C>("exposure_s", &C::exposure_s, Range::Positive(),
                     {.unit = "s",
                      .meaning = "shutter time (motion blur, noise level)",
                      .range = "(0, 1 / `fps`]"}),
      BoolField<C>("motion_blur", &C::motion_blur,
                   {.meaning = "sample ray times over the exposure"}),
      NumberField<C>("full_well_e", &C::full_well_e, Range::Positive(),
                     {.unit = "e-", .meaning = "electrons at white (shot noise)"}),
      NumberField<C>("read_noise_e", &C::read_noise_e, Range::NonNegative(),
                     {.unit = "e-", .meaning = "read noise standard deviation"}),
      NumberField<C>("exposure_gain", &C::exposure_gain, Range::Positive(),
                     {.meaning = "radiance to sensor scale (auto-exposure stand-in)"}),
      NumberField<C>("gamma", &C::gamma, Range::Positive(),
                     {.meaning = "output encoding gamma (8-bit = 255 v^(1/gamma))"}),
      NumberField<C>("vignetting", &C::vignetting, {0, 1, false, true},
                     {.meaning = "relative fall-off at the image corner"}),
      BoolField<C>("noise", &C::noise, {.meaning = "false = noise-free images (for tests)"}),
      NumberField<C>("mount_height_m", &C::mount_height_m, Range::Positive(),
                     {.unit = "m", .meaning = "left optical centre above the floor"}),
      NumberField<C>("mount_forward_m", &C::mount_forward_m, {},
                     {.unit = "m", .meaning = "ahead of the robot base origin"}),
      DegreesField<C>("mount_pitch_deg", &C::mount_pitch_rad, Range::Open(-90, 90),
                      {.unit = "deg", .meaning = "downward pitch (positive = down)"}),
  };
  return table;
}

const FieldTable<LidarModel>& LidarFields() {
  using L = LidarModel;
  static const FieldTable<L> table = {
      BoolField<L>("enabled", &L::enabled, {.meaning = "write the scans with the dataset"}),
      IntegerField<L>("beams", &L::beams, 2, 100000,
                      {.meaning = "beams per scan, evenly over `fov_deg` (over the full turn "
                                  "when it is 360)"}),
      DegreesField<L>("fov_deg", &L::fov_rad, {0, 360, true, false},
                      {.unit = "deg", .meaning = "angle_max - angle_min"}),
      NumberField<L>("range_min_m", &L::range_min_m, Range::NonNegative(),
                     {.unit = "m", .meaning = "closer returns are -inf (REP 117)"}),
      NumberField<L>("range_max_m", &L::range_max_m, Range::Positive(),
                     {.unit = "m",
                      .meaning = "no return within it is +inf (REP 117)",
                      .range = "> `range_min_m`"}),
      NumberField<L>("rate_hz", &L::rate_hz, Range::Positive(),
                     {.unit = "1/s", .meaning = "scans per second, the first at t = 0"}),
      NumberField<L>("sweep_s", &L::sweep_s, Range::Positive(),
                     {.unit = "s",
                      .meaning = "one mirror turn; a beam comes `sweep_s` x its angle step / 360 "
                                 "deg after the one before (1/1440 of it at 0.25 deg)",
                      .range = "(0, 1 / `rate_hz`]"}),
      NumberField<L>("sigma_near_m", &L::sigma_near_m, Range::NonNegative(),
                     {.unit = "m", .meaning = "range noise standard deviation up to `split_m`"}),
      NumberField<L>("sigma_far_m", &L::sigma_far_m, Range::NonNegative(),
                     {.unit = "m", .meaning = "and beyond it"}),
      NumberField<L>("split_m", &L::split_m, Range::Positive(), {.unit = "m"}),
      NumberField<L>("mount_height_m", &L::mount_height_m, Range::Positive(),
                     {.unit = "m", .meaning = "scan plane above the floor"}),
      NumberField<L>("mount_forward_m", &L::mount_forward_m, {},
                     {.unit = "m", .meaning = "ahead of the robot base origin"}),
      BoolField<L>("noise", &L::noise, {.meaning = "false = exact ranges (for tests)"}),
  };
  return table;
}

}  // namespace sim::internal

namespace sim {

std::vector<KeyTable> ScenarioKeyTables() {
  using namespace internal;
  const Scenario top;
  const FloorPlan plan;
  return {
      {"Top level", kHeader + Rows("", ScenarioFields(), top)},
      {"Floor plan", kHeader + Rows("floor_plan.", FloorPlanFields(), plan)},
      {"Corridors, open areas, skirting and lighting",
       kHeader + Rows("floor_plan.corridors[].", CorridorFields(), Corridor{}) +
           Rows("floor_plan.open_areas[].", OpenAreaFields(), OpenArea{}) +
           Rows("floor_plan.skirting.", SkirtingFields(), plan.skirting) +
           Rows("floor_plan.lighting.", LightingFields(), plan.lighting)},
      {"Props", kHeader + Rows("floor_plan.props[].", PropFields(), Prop{})},
      {"Textures", kHeader + Rows("", TextureFields(), TextureSpec{})},
      {"Camera", kHeader + Rows("camera.", CameraFields(), top.camera)},
      {"Lidar", kHeader + Rows("lidar.", LidarFields(), top.lidar)},
      {"Robot", kHeader + Rows("robot.", RobotFields(), top.robot)},
      {"Movers", kHeader + Rows("movers[].", MoverFields(), Mover{})},
      {"Scripts", kHeader + Rows("movers[].script.", ScriptFields(), MoverScript{})},
      {"Expectations", kHeader + Rows("expect.", ExpectFields(), Expectations{}) +
                           Rows("expect.bounds[].", BoundFields(), MetricBound{})},
  };
}

}  // namespace sim
