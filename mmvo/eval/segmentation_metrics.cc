#include "mmvo/eval/segmentation_metrics.h"

#include <algorithm>
#include <cmath>

#include "mmvo/geometry/assignment.h"

namespace mmvo {
namespace {

// Co-occurrence counts of (label, instance) pairs with the index maps of both.
struct Cooccurrence {
  std::vector<int> labels, instances;  // sorted distinct values
  std::vector<std::vector<double>> counts;

  void Add(const std::vector<int>& label, const std::vector<int>& instance) {
    std::set<int> l(labels.begin(), labels.end()), i(instances.begin(), instances.end());
    l.insert(label.begin(), label.end());
    i.insert(instance.begin(), instance.end());
    std::vector<std::vector<double>> grown(l.size(), std::vector<double>(i.size(), 0));
    const std::vector<int> new_labels(l.begin(), l.end()), new_instances(i.begin(), i.end());
    for (size_t a = 0; a < labels.size(); ++a) {
      for (size_t b = 0; b < instances.size(); ++b) {
        grown[Index(new_labels, labels[a])][Index(new_instances, instances[b])] = counts[a][b];
      }
    }
    labels = new_labels, instances = new_instances, counts = std::move(grown);
    for (size_t k = 0; k < label.size(); ++k) {
      counts[Index(labels, label[k])][Index(instances, instance[k])] += 1;
    }
  }

  // label -> instance for the pairs the Hungarian assignment keeps with a positive count.
  std::map<int, int> Match() const {
    std::map<int, int> match;
    if (labels.empty()) return match;
    const std::vector<int> assignment = MaximumAssignment(counts);
    for (size_t a = 0; a < labels.size(); ++a) {
      if (assignment[a] >= 0 && counts[a][assignment[a]] > 0) {
        match[labels[a]] = instances[assignment[a]];
      }
    }
    return match;
  }

  static size_t Index(const std::vector<int>& sorted, int value) {
    return size_t(std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin());
  }
};

}  // namespace

LabelledFrame AttachInstances(int frame, const std::vector<LabelledFeature>& features,
                              const Image16& instance) {
  LabelledFrame out;
  out.frame = frame;
  for (uint16_t id : instance.pixels) {
    if (id != 0) out.visible.insert(id);
  }
  for (const LabelledFeature& f : features) {
    const int x = int(std::floor(f.u)), y = int(std::floor(f.v));
    if (x < 1 || y < 1 || x + 1 >= instance.width || y + 1 >= instance.height) continue;
    const uint16_t id = instance.at(x, y);
    bool boundary = false;
    for (int dy = -1; dy <= 1 && !boundary; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) boundary |= instance.at(x + dx, y + dy) != id;
    }
    if (boundary) continue;
    if (f.label == LabelledFeature::kNoLabel) {
      out.unlabelled.push_back(id);
      continue;
    }
    out.labels.push_back(f.label);
    out.instances.push_back(id);
  }
  return out;
}

SegmentationMetrics EvaluateSegmentation(const std::vector<LabelledFrame>& frames) {
  SegmentationMetrics m;
  Cooccurrence sequence;
  std::set<int> movers_in_features;
  int misclassified = 0;
  std::map<int, int> last_label, first_visible, first_moving, detected_at;
  for (const LabelledFrame& f : frames) {
    sequence.Add(f.labels, f.instances);
    for (int id : f.instances) {
      if (id != 0) movers_in_features.insert(id);
    }
    for (int id : f.visible) {
      first_visible.emplace(id, f.frame);
      if (f.moving.count(id)) first_moving.emplace(id, f.frame);
    }
    Cooccurrence here;
    here.Add(f.labels, f.instances);
    const std::map<int, int> match = here.Match();
    for (size_t k = 0; k < f.labels.size(); ++k) {
      const auto it = match.find(f.labels[k]);
      misclassified += (it == match.end() || it->second != f.instances[k]) ? 1 : 0;
    }
    m.features += int(f.labels.size());
    m.unlabelled += int(f.unlabelled.size());
    for (int id : f.unlabelled) {
      if (id != 0) movers_in_features.insert(id);  // unlabelled is not a way to miss no mover
    }
    for (const auto& [label, id] : match) {
      if (id == 0 || label == 0) continue;
      const auto previous = last_label.find(id);
      if (previous != last_label.end() && previous->second != label) ++m.id_switches;
      last_label[id] = label;
      detected_at.emplace(id, f.frame);
    }
  }
  m.misclassification = m.features > 0 ? double(misclassified) / m.features : 0;
  m.instance_of_label = sequence.Match();
  std::set<int> matched_movers;
  // The label matched to instance 0 is the static scene whatever its number; a non-zero label
  // matched to nothing is a false object.
  for (const auto& [label, id] : m.instance_of_label) {
    if (id != 0) matched_movers.insert(id);
  }
  for (int label : sequence.labels) {
    if (label != 0 && !m.instance_of_label.count(label)) ++m.false_objects;
  }
  for (int id : movers_in_features) {
    if (!matched_movers.count(id)) ++m.missed_objects;
  }
  for (const auto& [id, visible_from] : first_visible) {
    const auto detected = detected_at.find(id);
    if (detected == detected_at.end()) {
      m.frames_to_detect[id] = m.frames_to_detect_from_visible[id] = -1;
      continue;
    }
    const auto moving = first_moving.find(id);
    const int from = moving != first_moving.end() ? moving->second : visible_from;
    m.frames_to_detect[id] = std::max(0, detected->second - from);
    m.frames_to_detect_from_visible[id] = std::max(0, detected->second - visible_from);
  }
  return m;
}

}  // namespace mmvo
