// The floor plan as a ROS map_server occupancy grid (map/map.pgm + map/map.yaml), as the
// paper's laser map: free inside the floor outline, occupied for a wall's thickness outside it,
// unknown beyond.
#pragma once

#include <filesystem>
#include <string>

#include "mmvo/io/image.h"
#include "sim/world/world.h"

namespace sim {

struct OccupancyMapOptions {
  double resolution_m = 0.05;      // cell size [m]
  double margin_m = 1.0;           // unknown border around the outline [m]
  double wall_thickness_m = 0.15;  // occupied band outside the free space [m]
  std::string Check() const;       // empty when valid
};

struct OccupancyMap {
  mmvo::Image8 cells;  // row 0 = the top (largest y), as map_server reads PGM files
  double resolution_m = 0.05;
  double origin_x = 0, origin_y = 0;  // world position of the lower-left corner of cell (0, h-1)
};

// map_server conventions: free 254, occupied 0, unknown 205. Throws std::invalid_argument for
// options that Check() rejects or an empty outline.
OccupancyMap RasteriseFloor(const FloorOutline& outline, const OccupancyMapOptions& options = {});
// Writes folder/map.pgm and folder/map.yaml.
void WriteOccupancyMap(const std::filesystem::path& folder, const OccupancyMap& map);

}  // namespace sim
