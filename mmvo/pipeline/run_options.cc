#include "mmvo/pipeline/run_options.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>
#include <variant>
#include <vector>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

using FieldRef = std::variant<int*, double*, uint32_t*, bool*, std::vector<double>*, std::string*>;
using FieldList = std::vector<std::pair<std::string, FieldRef>>;

// The fields of one odometry's options under `prefix` (the robot's and the objects').
void AddOdometryFields(const std::string& prefix, OdometryOptions& d, FieldList* fields) {
  const FieldList odometry = {
      {prefix + "match.radius_px", &d.match.radius_px},
      {prefix + "match.max_hamming", &d.match.max_hamming},
      {prefix + "match.ratio", &d.match.ratio},
      {prefix + "wide_radius_px", &d.wide_radius_px},
      {prefix + "min_matches_narrow", &d.min_matches_narrow},
      {prefix + "min_inliers", &d.min_inliers},
      {prefix + "pnp.threshold_px", &d.pnp.threshold_px},
      {prefix + "pnp.confidence", &d.pnp.confidence},
      {prefix + "pnp.max_iterations", &d.pnp.max_iterations},
      {prefix + "pnp.seed", &d.pnp.seed},
      {prefix + "adjustment.pixel_sigma_px", &d.adjustment.pixel_sigma_px},
      {prefix + "adjustment.chi2_stereo", &d.adjustment.chi2_stereo},
      {prefix + "adjustment.chi2_mono", &d.adjustment.chi2_mono},
      {prefix + "adjustment.pose_iterations", &d.adjustment.pose_iterations},
      {prefix + "adjustment.pose_rounds", &d.adjustment.pose_rounds},
      {prefix + "adjustment.local_iterations", &d.adjustment.local_iterations},
      {prefix + "adjustment.solver", &d.adjustment.solver},
      {prefix + "map.window_keyframes", &d.map.window_keyframes},
      {prefix + "map.retained_keyframes", &d.map.retained_keyframes},
      {prefix + "map.min_depth_m", &d.map.min_depth_m},
      {prefix + "map.max_depth_m", &d.map.max_depth_m},
      {prefix + "map.min_found_ratio", &d.map.min_found_ratio},
      {prefix + "map.min_visible_for_ratio", &d.map.min_visible_for_ratio},
      {prefix + "map.max_fixed_observations", &d.map.max_fixed_observations},
      {prefix + "keyframe_interval", &d.keyframe_interval},
      {prefix + "keyframe_min_matches", &d.keyframe_min_matches},
      {prefix + "keyframe_min_interval", &d.keyframe_min_interval},
      {prefix + "restart_on_loss", &d.restart_on_loss},
  };
  fields->insert(fields->end(), odometry.begin(), odometry.end());
}

void AddObjectFields(ObjectTrackerOptions& o, FieldList* fields) {
  ObjectTrackOptions& t = o.track;
  const FieldList objects = {
      {"objects.origin", &o.origin},
      {"objects.update", &o.update},
      {"objects.max_live_objects", &o.max_live_objects},
      {"objects.track.min_features", &t.min_features},
      {"objects.track.min_segment_poses", &t.min_segment_poses},
      {"objects.track.start_max_sigma_z_m", &t.start_max_sigma_z_m},
      {"objects.track.gate_margin_m", &t.gate_margin_m},
      {"objects.track.motion_prior_rotation_deg", &t.motion_prior_rotation_deg},
      {"objects.track.motion_prior_position_m", &t.motion_prior_position_m},
      {"objects.track.motion_prior_window", &t.motion_prior_window},
      {"objects.track.on_floor", &t.on_floor},
      {"objects.track.on_floor_max_tilt_deg", &t.on_floor_max_tilt_deg},
      {"objects.track.on_floor_max_sigma_z_m", &t.on_floor_max_sigma_z_m},
      {"objects.track.on_floor_prior_tilt_deg", &t.on_floor_prior_tilt_deg},
      {"objects.track.on_floor_prior_height_m", &t.on_floor_prior_height_m},
      {"objects.track.face_heading", &t.face_heading},
      {"objects.track.face_heading_min_points", &t.face_heading_min_points},
      {"objects.track.face_heading_min_fit", &t.face_heading_min_fit},
      {"objects.track.face_heading_min_sigma_deg", &t.face_heading_min_sigma_deg},
      {"objects.track.face_heading_drift_deg", &t.face_heading_drift_deg},
      {"objects.track.face_heading_jump_deg", &t.face_heading_jump_deg},
      {"objects.track.face_heading_huber", &t.face_heading_huber},
      {"objects.track.face_heading_cauchy", &t.face_heading_cauchy},
      {"objects.track.face_heading_step_huber", &t.face_heading_step_huber},
      {"objects.track.face_heading_turn_accel_deg_s2", &t.face_heading_turn_accel_deg_s2},
      {"objects.track.face_heading_turn_accel_huber", &t.face_heading_turn_accel_huber},
      {"objects.track.face_heading_recentre", &t.face_heading_recentre},
      {"objects.track.face_heading_recentre_min_share", &t.face_heading_recentre_min_share},
      {"objects.track.face_centre", &t.face_centre},
      {"objects.track.face_centre_drift_m", &t.face_centre_drift_m},
      {"objects.track.face_centre_jump_m", &t.face_centre_jump_m},
      {"objects.track.face_centre_odometry_m", &t.face_centre_odometry_m},
      {"objects.track.face_centre_odometry_sigmas", &t.face_centre_odometry_sigmas},
      {"objects.track.face_centre_huber", &t.face_centre_huber},
      {"objects.track.face_centre_measure.min_points", &t.face_centre_measure.min_points},
      {"objects.track.face_centre_measure.surface_sigma_m", &t.face_centre_measure.surface_sigma_m},
      {"objects.track.face_centre_measure.huber_sigmas", &t.face_centre_measure.huber_sigmas},
      {"objects.track.face_centre_measure.gate_m", &t.face_centre_measure.gate_m},
      {"objects.track.gap_turn_from_travel", &t.gap_turn_from_travel},
      {"objects.track.travel_window_s", &t.travel_window_s},
      {"objects.track.travel_min_m", &t.travel_min_m},
      {"objects.track.travel_heading", &t.travel_heading},
      {"objects.track.travel_heading_min_frames", &t.travel_heading_min_frames},
      {"objects.track.travel_heading_max_spread_deg", &t.travel_heading_max_spread_deg},
      {"objects.track.travel_heading_min_sigma_deg", &t.travel_heading_min_sigma_deg},
      {"objects.track.min_landmark_found", &t.min_landmark_found},
      {"objects.track.relocalise_max_distance", &t.relocalise_max_distance},
      {"objects.track.relocalise_ratio", &t.relocalise_ratio},
      {"objects.track.relocalise_min_inliers", &t.relocalise_min_inliers},
      {"objects.track.relocalise_attempts", &t.relocalise_attempts},
      {"objects.track.relocalise_upright", &t.relocalise_upright},
      {"objects.track.relocalise_pnp.threshold_px", &t.relocalise_pnp.threshold_px},
      {"objects.track.relocalise_pnp.confidence", &t.relocalise_pnp.confidence},
      {"objects.track.relocalise_pnp.max_iterations", &t.relocalise_pnp.max_iterations},
      {"objects.track.relocalise_pnp.seed", &t.relocalise_pnp.seed},
      {"objects.track.origin.voxel_m", &t.origin.voxel_m},
      {"objects.track.origin.trim_share", &t.origin.trim_share},
      {"objects.track.origin.min_seen_extent_m", &t.origin.min_seen_extent_m},
      {"objects.track.origin.min_side_views", &t.origin.min_side_views},
      {"objects.track.origin.yaw_step_deg", &t.origin.yaw_step_deg},
      {"objects.track.origin.core_factor", &t.origin.core_factor},
      {"objects.track.origin.core_min_radius_m", &t.origin.core_min_radius_m},
      {"objects.track.origin.floor_clearance_m", &t.origin.floor_clearance_m},
      {"objects.track.origin.side_tolerance_m", &t.origin.side_tolerance_m},
      {"objects.track.origin.face_band_m", &t.origin.face_band_m},
      {"objects.track.origin.face_share", &t.origin.face_share},
      {"objects.track.origin.surface_gap_m", &t.origin.surface_gap_m},
      {"objects.track.origin.stray_share", &t.origin.stray_share},
  };
  fields->insert(fields->end(), objects.begin(), objects.end());
  AddOdometryFields("objects.track.odometry.", t.odometry, fields);
}

// The one list of configurable fields, by dotted YAML path: reading and printing both use it,
// so the two can never disagree.
FieldList Fields(RunOptions& o) {
  FeatureOptions& f = o.frontend.features;
  StereoMatchOptions& s = o.frontend.stereo;
  LabelTrackerOptions& t = o.tracking;
  FieldList fields = {
      {"frontend.features.fast_threshold", &f.fast_threshold},
      {"frontend.features.min_fast_threshold", &f.min_fast_threshold},
      {"frontend.features.cell_px", &f.cell_px},
      {"frontend.features.max_per_cell", &f.max_per_cell},
      {"frontend.features.min_features", &f.min_features},
      {"frontend.features.border_px", &f.border_px},
      {"frontend.features.focus_fast_threshold", &f.focus_fast_threshold},
      {"frontend.features.focus_cell_px", &f.focus_cell_px},
      {"frontend.features.focus_max_per_cell", &f.focus_max_per_cell},
      {"frontend.stereo.patch_radius", &s.patch_radius},
      {"frontend.stereo.min_disparity_px", &s.min_disparity_px},
      {"frontend.stereo.max_disparity_px", &s.max_disparity_px},
      {"frontend.stereo.max_lr_difference_px", &s.max_lr_difference_px},
      {"frontend.stereo.uniqueness", &s.uniqueness},
      {"frontend.stereo.sigma_disparity_px", &s.sigma_disparity_px},
      {"frontend.grid_cell_px", &o.frontend.grid_cell_px},
  };
  AddOdometryFields("odometry.", o.odometry, &fields);
  const FieldList tracking = {
      {"tracking.keyframe_interval", &t.keyframe_interval},
      {"tracking.keyframe_min_matches", &t.keyframe_min_matches},
      {"tracking.keyframe_min_interval", &t.keyframe_min_interval},
      {"tracking.match.max_hamming", &t.match.max_hamming},
      {"tracking.match.ratio", &t.match.ratio},
      {"tracking.guided_matching", &t.guided_matching},
      {"tracking.guided_match.radius_px", &t.guided_match.radius_px},
      {"tracking.guided_match.max_hamming", &t.guided_match.max_hamming},
      {"tracking.guided_match.ratio", &t.guided_match.ratio},
      {"tracking.flow_px_per_frame", &t.flow_px_per_frame},
      {"tracking.max_flow_px", &t.max_flow_px},
      {"tracking.pixel_sigma", &t.pixel_sigma},
      {"tracking.segmentation.hypotheses", &t.segmentation.hypotheses},
      {"tracking.segmentation.max_rounds", &t.segmentation.max_rounds},
      {"tracking.segmentation.seed", &t.segmentation.seed},
      {"tracking.ego_ratio", &t.ego_ratio},
      {"tracking.same_motion_chi2", &t.same_motion_chi2},
      {"tracking.vote.weights", &t.vote.weights},
      {"tracking.vote.min_coefficient", &t.vote.min_coefficient},
      {"tracking.association.min_share", &t.association.min_share},
      {"tracking.association.min_votes", &t.association.min_votes},
      {"tracking.association.min_new_label_points", &t.association.min_new_label_points},
      {"tracking.evidence.inlier_chi2", &t.evidence.inlier_chi2},
      {"tracking.evidence.residual_cap_chi2", &t.evidence.residual_cap_chi2},
      {"tracking.evidence.penalty_per_parameter", &t.evidence.penalty_per_parameter},
      {"tracking.evidence.min_points", &t.evidence.min_points},
      {"tracking.evidence.keep_margin_chi2", &t.evidence.keep_margin_chi2},
      {"tracking.evidence.keep_still_movers", &t.evidence.keep_still_movers},
      {"tracking.knn.k", &t.knn.k},
      {"tracking.knn.max_distance_m", &t.knn.max_distance_m},
      {"tracking.knn.max_distance_per_m", &t.knn.max_distance_per_m},
      {"tracking.knn.image_radius_px", &t.knn.image_radius_px},
      {"tracking.knn.image_min_votes", &t.knn.image_min_votes},
      {"tracking.knn.min_agreement", &t.knn.min_agreement},
      {"tracking.knn.min_votes", &t.knn.min_votes},
      {"tracking.reid.recall_keyframes", &t.reid.recall_keyframes},
      {"tracking.reid.max_hamming", &t.reid.max_hamming},
      {"tracking.reid.ratio", &t.reid.ratio},
      {"tracking.reid.min_matches", &t.reid.min_matches},
      {"tracking.reid.min_share", &t.reid.min_share},
      {"tracking.reid.look_spacing_keyframes", &t.reid.look_spacing_keyframes},
      {"tracking.reid.max_looks", &t.reid.max_looks},
      {"tracking.reid.max_position_gap_m", &t.reid.max_position_gap_m},
      {"tracking.reid.max_mover_speed_mps", &t.reid.max_mover_speed_mps},
      {"tracking.focus.enabled", &t.focus.enabled},
      {"tracking.focus.max_features", &t.focus.max_features},
      {"tracking.focus.margin_px", &t.focus.margin_px},
      {"tracking.focus.margin_per_frame_px", &t.focus.margin_per_frame_px},
      {"tracking.focus.hold_frames", &t.focus.hold_frames},
      {"tracking.focus.max_area_px2", &t.focus.max_area_px2},
      {"tracking.scan_baseline_frames", &t.scan_baseline_frames},
      {"tracking.scan_min_frames", &t.scan_min_frames},
      {"tracking.scan.neighbour_radius_m", &t.scan.neighbour_radius_m},
      {"tracking.scan.neighbour_radius_per_m", &t.scan.neighbour_radius_per_m},
      {"tracking.scan.min_neighbours", &t.scan.min_neighbours},
      {"tracking.scan.shift_chi2", &t.scan.shift_chi2},
      {"tracking.scan.inlier_chi2", &t.scan.inlier_chi2},
      {"tracking.scan.residual_cap_chi2", &t.scan.residual_cap_chi2},
      {"tracking.scan.min_points", &t.scan.min_points},
      {"tracking.scan.max_extent_m", &t.scan.max_extent_m},
      {"tracking.scan.penalty_per_parameter", &t.scan.penalty_per_parameter},
      {"tracking.scan.min_gain_chi2", &t.scan.min_gain_chi2},
      {"tracking.scan.grow_rounds", &t.scan.grow_rounds},
      {"tracking.scan.grow_margin_chi2", &t.scan.grow_margin_chi2},
      {"tracking.scan.shed_margin_chi2", &t.scan.shed_margin_chi2},
      {"tracking.split_labels", &t.split_labels},
      {"tracking.rescan_confirms", &t.rescan_confirms},
      {"tracking.rescan_min_share", &t.rescan_min_share},
      {"tracking.split.link_m", &t.split.link_m},
      {"tracking.split.link_per_m", &t.split.link_per_m},
      {"tracking.split.min_points", &t.split.min_points},
      {"tracking.object_extent_m", &t.object_extent_m},
      {"tracking.retire_after_keyframes", &t.retire_after_keyframes},
      {"tracking.ground_band_m", &t.ground_band_m},
      {"tracking.mover_box_margin_m", &t.mover_box_margin_m},
  };
  fields.insert(fields.end(), tracking.begin(), tracking.end());
  AddObjectFields(o.objects, &fields);
  return fields;
}

std::string Where(const std::filesystem::path& path, const YAML::Mark& mark) {
  return path.string() + ":" + std::to_string(mark.line + 1) + ":" +
         std::to_string(mark.column + 1);
}

struct Leaf {
  YAML::Node value;
  YAML::Mark key_mark;
};

// Flattens a YAML map into dotted paths; anything but nested maps of scalars and lists of
// scalars is an error.
void Flatten(const std::filesystem::path& path, const YAML::Node& node, const std::string& prefix,
             std::map<std::string, Leaf>* leaves) {
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      throw InputError(Where(path, entry.first.Mark()) + ": expected an option name as key");
    }
    const std::string key = prefix + entry.first.Scalar();
    if (entry.second.IsMap()) {
      Flatten(path, entry.second, key + ".", leaves);
    } else if (entry.second.IsScalar() || entry.second.IsSequence()) {
      (*leaves)[key] = {entry.second, entry.first.Mark()};
    } else {
      throw InputError(Where(path, entry.second.Mark()) + ": key '" + key +
                       "': expected a number, a list of numbers or a map of options");
    }
  }
}

template <typename T>
void Assign(const std::filesystem::path& path, const std::string& key, const YAML::Node& node,
            T* field) {
  if constexpr (std::is_same_v<T, std::string>) {
    if (!node.IsScalar()) {
      throw InputError(Where(path, node.Mark()) + ": key '" + key + "': expected a name");
    }
    *field = node.Scalar();
    return;
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    if (!node.IsSequence()) {
      throw InputError(Where(path, node.Mark()) + ": key '" + key +
                       "': expected a list of numbers [a, b, ...]");
    }
    std::vector<double> values;
    for (const YAML::Node& item : node) {
      double value = 0;
      Assign(path, key, item, &value);
      values.push_back(value);
    }
    *field = std::move(values);
    return;
  }
  const char* expected = std::is_same_v<T, double> ? "a number"
                         : std::is_same_v<T, bool> ? "true or false"
                                                   : "an integer";
  if (node.IsSequence()) {
    throw InputError(Where(path, node.Mark()) + ": key '" + key + "': expected " + expected +
                     ", got a list");
  }
  try {
    if constexpr (std::is_same_v<T, uint32_t>) {
      const long long value = node.as<long long>();
      if (value < 0 || value > 0xFFFFFFFFll) throw YAML::Exception(node.Mark(), "range");
      *field = uint32_t(value);
    } else {
      *field = node.as<T>();
    }
  } catch (const YAML::Exception&) {
    throw InputError(Where(path, node.Mark()) + ": key '" + key + "': expected " + expected +
                     ", got '" + node.Scalar() + "'");
  }
}

// Nested maps of numbers, in the order of Fields(): the YAML twin of RunOptionsJson.
void EmitJson(const nlohmann::ordered_json& json, YAML::Emitter* out) {
  if (json.is_array()) {
    *out << YAML::Flow << YAML::BeginSeq;
    for (const auto& value : json) *out << value.get<double>();
    *out << YAML::EndSeq;
    return;
  }
  if (!json.is_object()) {
    if (json.is_string()) {
      *out << json.get<std::string>();
    } else if (json.is_boolean()) {
      *out << json.get<bool>();
    } else if (json.is_number_float()) {
      *out << json.get<double>();
    } else {
      *out << json.get<long long>();
    }
    return;
  }
  *out << YAML::BeginMap;
  for (const auto& [key, value] : json.items()) {
    *out << YAML::Key << key << YAML::Value;
    EmitJson(value, out);
  }
  *out << YAML::EndMap;
}

}  // namespace

std::string RunOptions::Check() const {
  if (std::string e = frontend.Check(); !e.empty()) return "frontend." + e;
  if (std::string e = odometry.Check(); !e.empty()) return "odometry." + e;
  if (std::string e = tracking.Check(); !e.empty()) return "tracking." + e;
  if (std::string e = objects.Check(); !e.empty()) return "objects." + e;
  return "";
}

void LoadRunOptions(const std::filesystem::path& path, RunOptions* options) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw InputError(path.string() + ": cannot open for reading");
  } catch (const YAML::Exception& e) {
    throw InputError(Where(path, e.mark) + ": " + e.msg);
  }
  if (root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap()) throw InputError(Where(path, root.Mark()) + ": expected a map of options");
  std::map<std::string, Leaf> leaves;
  Flatten(path, root, "", &leaves);
  std::set<std::string> used;
  for (auto& [key, field] : Fields(*options)) {
    const auto it = leaves.find(key);
    if (it == leaves.end()) continue;
    used.insert(key);
    const std::string& name = key;  // a lambda may not capture a binding before clang 16
    std::visit([&](auto* target) { Assign(path, name, it->second.value, target); }, field);
  }
  for (const auto& [key, leaf] : leaves) {
    if (used.count(key)) continue;
    // A value where a group of options belongs (odometry.pnp: 3) is a wrong type, not a typo.
    for (const auto& [known, field] : Fields(*options)) {
      if (known.rfind(key + ".", 0) == 0) {
        throw InputError(Where(path, leaf.value.Mark()) + ": key '" + key +
                         "': expected a map of options (" + key + ".*)");
      }
    }
    throw InputError(Where(path, leaf.key_mark) + ": key '" + key +
                     "': unknown option (mmvo run --print-config lists them all)");
  }
  if (std::string e = options->Check(); !e.empty()) {
    // Point at the line of the option the message names, when the file sets it.
    std::string where = path.string();
    for (const auto& [key, leaf] : leaves) {
      const std::string name = key.substr(key.rfind('.') + 1);
      if (e.find(name) != std::string::npos) {
        where = Where(path, leaf.key_mark) + ": key '" + key + "'";
        break;
      }
    }
    throw InputError(where + ": invalid options: " + e);
  }
}

std::string RunOptionsYaml(const RunOptions& options) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  EmitJson(RunOptionsJson(options), &out);
  return std::string(out.c_str()) + "\n";
}

nlohmann::ordered_json RunOptionsJson(const RunOptions& options) {
  RunOptions copy = options;
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const auto& [key, field] : Fields(copy)) {
    std::string pointer = "/" + key;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    std::visit([&](auto* value) { json[nlohmann::ordered_json::json_pointer(pointer)] = *value; },
               field);
  }
  return json;
}

}  // namespace mmvo
