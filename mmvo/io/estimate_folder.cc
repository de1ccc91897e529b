#include "mmvo/io/estimate_folder.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "mmvo/io/frame_files.h"
#include "mmvo/io/input_error.h"

namespace mmvo {

namespace fs = std::filesystem;

std::vector<LabelledFeature> ReadLabels(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::vector<LabelledFeature> features;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    LabelledFeature f;
    std::string extra;
    if (!(fields >> f.u >> f.v >> f.label) || (fields >> extra) ||
        f.label < LabelledFeature::kNoLabel) {
      throw InputError(path.string() + ":" + std::to_string(number) +
                       ": expected 'u v label' with an integer label >= -1 (-1 = no label), got '" +
                       line + "'");
    }
    features.push_back(f);
  }
  return features;
}

void WriteLabels(const fs::path& path, const std::vector<LabelledFeature>& features) {
  std::ofstream out(path);
  out << std::setprecision(7);
  for (const LabelledFeature& f : features) out << f.u << ' ' << f.v << ' ' << f.label << '\n';
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

fs::path LabelPath(const fs::path& estimate, int frame) {
  return estimate / "labels" / FrameFileName(frame, ".txt");
}

EstimateFolder ReadEstimateFolder(const fs::path& estimate, const fs::path& objects) {
  if (!fs::is_directory(estimate)) throw InputError(estimate.string() + ": not a folder");
  EstimateFolder folder;
  if (fs::exists(estimate / "cam0.tum")) folder.cam0 = ReadTum(estimate / "cam0.tum");
  if (objects != "objects" && !fs::is_directory(estimate / objects)) {
    throw InputError((estimate / objects).string() + ": not a folder (the objects asked for)");
  }
  if (!fs::is_directory(estimate / objects)) return folder;
  for (const auto& entry : fs::directory_iterator(estimate / objects)) {
    const std::string stem = entry.path().stem().string();
    const bool numeric = !stem.empty() && stem.find_first_not_of("0123456789") == std::string::npos;
    if (entry.path().extension() != ".tum" || !numeric) {
      throw InputError(entry.path().string() + ": expected " + objects.string() +
                       "/<label>.tum with a number");
    }
    folder.objects[std::stoi(stem)] = ReadTum(entry.path());
  }
  return folder;
}

}  // namespace mmvo
