// ROS map_server maps (map.yaml + PGM/PNG image) as scenes.
//
// Pixels are classified exactly as map_server's image loader does; the
// pixels that are not free (occupied, and unknown: outside the scene)
// become wall loops at the boundary of the free space, traced by OpenCV's
// contours and simplified to a tolerance. See worlds/README.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/truth/world.h"

namespace hphs {

enum class MapPixel : uint8_t { kFree, kOccupied, kUnknown };

// A map_server map after classification. Row 0 is the image's top row.
struct MapServerImage {
  std::string yaml_path;
  int width = 0;
  int height = 0;
  std::vector<MapPixel> pixels;  // row-major, width * height
  double resolution = 0.0;       // m per pixel
  Pose2 origin;                  // pose of the lower-left pixel's lower-left corner
  MapPixel at(int col, int row) const { return pixels[static_cast<size_t>(row) * width + col]; }
  // Centre of a pixel in the world frame.
  Vec2 pixel_center(double col, double row) const;
};

struct MapImportOptions {
  double z_min_m = 0.0;    // height range given to every wall loop
  double z_max_m = 2.0;
  double tolerance_m = 0.05;  // Douglas-Peucker tolerance of the loops
  double min_start_clearance_m = 0.3;  // for the automatic start
};

// Reads map.yaml and its image; throws InputError naming file, line, key.
MapServerImage read_map_server(const std::string& yaml_path);

// The scene: wall loops (chains), small blobs as boxes, the automatic
// start (the free pixel farthest from every non-free pixel, the first in
// row-major order on ties; yaw 0).
World world_from_map(const MapServerImage& map, const MapImportOptions& options = {});

// True when a YAML file is a map_server map (has an `image` key).
bool is_map_server_yaml(const std::string& path);

}  // namespace hphs
