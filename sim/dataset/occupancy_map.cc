#include "sim/dataset/occupancy_map.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace sim {

namespace fs = std::filesystem;

std::string OccupancyMapOptions::Check() const {
  if (!(resolution_m > 0) || !std::isfinite(resolution_m)) {
    return "resolution_m must be positive and finite";
  }
  if (!(margin_m >= 0) || !std::isfinite(margin_m)) return "margin_m must be >= 0 and finite";
  if (!(wall_thickness_m >= 0) || !std::isfinite(wall_thickness_m)) {
    return "wall_thickness_m must be >= 0 and finite";
  }
  return "";
}

OccupancyMap RasteriseFloor(const FloorOutline& outline, const OccupancyMapOptions& options) {
  mmvo::CheckOptions(options, "occupancy map options");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& loop : outline.loops) {
    for (const Vec2& p : loop) {
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
  }
  if (!(x1 >= x0)) throw std::invalid_argument("RasteriseFloor: empty floor outline");
  OccupancyMap map;
  map.resolution_m = options.resolution_m;
  map.origin_x = x0 - options.margin_m;
  map.origin_y = y0 - options.margin_m;
  const int width = int(std::ceil((x1 - x0 + 2 * options.margin_m) / options.resolution_m));
  const int height = int(std::ceil((y1 - y0 + 2 * options.margin_m) / options.resolution_m));
  map.cells = mmvo::Image8(width, height, 205);
  // Rows are independent: each cell depends only on its own centre.
  tbb::parallel_for(0, height, [&](int row) {
    const double y = map.origin_y + (height - 1 - row + 0.5) * options.resolution_m;
    for (int col = 0; col < width; ++col) {
      const Vec2 p(map.origin_x + (col + 0.5) * options.resolution_m, y);
      if (outline.Contains(p)) {
        map.cells.at(col, row) = 254;
      } else if (outline.DistanceToWall(p) <= options.wall_thickness_m) {
        map.cells.at(col, row) = 0;
      }
    }
  });
  return map;
}

void WriteOccupancyMap(const fs::path& folder, const OccupancyMap& map) {
  fs::create_directories(folder);
  {
    std::ofstream pgm(folder / "map.pgm", std::ios::binary);
    pgm << "P5\n" << map.cells.width << ' ' << map.cells.height << "\n255\n";
    pgm.write(reinterpret_cast<const char*>(map.cells.pixels.data()), map.cells.pixels.size());
    if (!pgm) throw std::runtime_error((folder / "map.pgm").string() + ": write failed");
  }
  std::ofstream yaml(folder / "map.yaml");
  yaml.precision(10);
  yaml << "image: map.pgm\nresolution: " << map.resolution_m << "\norigin: [" << map.origin_x
       << ", " << map.origin_y << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!yaml) throw std::runtime_error((folder / "map.yaml").string() + ": write failed");
}

}  // namespace sim
