#include "mmvo/segmentation/correspondence.h"

#include <Eigen/Geometry>
#include <fstream>
#include <sstream>

#include "mmvo/io/input_error.h"

namespace mmvo {

bool FitRigidMotion(std::span<const Correspondence> correspondences, std::span<const int> indices,
                    Pose3* to_from_from) {
  if (indices.size() < 3) return false;
  Eigen::Matrix3Xd from(3, indices.size()), to(3, indices.size());
  for (size_t k = 0; k < indices.size(); ++k) {
    from.col(k) = correspondences[indices[k]].from;
    to.col(k) = correspondences[indices[k]].to;
  }
  // Collinear (or coincident) points leave the rotation about their line free.
  const Eigen::Matrix3Xd centred = from.colwise() - from.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  const Vec3 spread = svd.singularValues();
  if (!(spread(1) > 1e-9 * std::max(1.0, spread(0)))) return false;
  to_from_from->matrix() = Eigen::umeyama(from, to, /*with_scaling=*/false);
  return to_from_from->matrix().allFinite();
}

double NormalisedResidual2(const Correspondence& c, const Pose3& to_from_from) {
  return (to_from_from * c.from - c.to).squaredNorm() / (c.sigma * c.sigma);
}

std::vector<Correspondence> ReadCorrespondences(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::vector<Correspondence> correspondences;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    double v[7];
    int count = 0;
    while (count < 7 && fields >> v[count]) ++count;
    std::string rest;
    const bool trailing = !fields.eof() && (fields.clear(), fields >> rest);
    if (count == 0 && !trailing) continue;  // blank or comment
    auto bad = [&](const std::string& what) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": " + what +
                       " (expected `x y z x' y' z' [sigma]`)");
    };
    if (trailing) bad("unexpected '" + rest + "'");
    if (count < 6) bad("only " + std::to_string(count) + " numbers");
    Correspondence c{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
    if (count == 7) {
      if (!(v[6] > 0)) bad("sigma must be > 0");
      c.sigma = v[6];
    }
    correspondences.push_back(c);
  }
  return correspondences;
}

}  // namespace mmvo
