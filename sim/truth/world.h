// A 2.5-D scene: planar primitives, each extruded over a height range.
//
// The format on disk (worlds/*.yaml) is documented in worlds/README.md.
// A World is plain data; the physics and the ground truth are built from it.
#pragma once

#include <string>
#include <vector>

#include "sim/core/geometry.h"

namespace hphs {

// kChain is a closed loop of two-sided wall segments with no inside: the
// contour of an imported occupancy map, where one loop may enclose free
// space (a room) as well as obstacle pixels.
enum class PrimitiveType { kBox, kPolygon, kCylinder, kChain };

struct Primitive {
  PrimitiveType type = PrimitiveType::kBox;
  std::string name;            // optional label, e.g. "home07/Wall_10"
  Vec2 center;                 // box, cylinder (m)
  Vec2 size;                   // box: full extents along its own x and y (m)
  double yaw = 0.0;            // box: heading of its x side (rad)
  double radius = 0.0;         // cylinder (m)
  std::vector<Vec2> vertices;  // polygon: simple, counter-clockwise after loading;
                               // chain: the loop's corners, any winding (m)
  double z_min = 0.0;          // vertical extent above the floor (m)
  double z_max = 0.0;

  // The outline as a closed loop (box corners and polygon vertices
  // counter-clockwise, chain corners as given); empty for a cylinder.
  std::vector<Vec2> outline() const;
  Box2 bounds() const;
  // Distance from p to the primitive's footprint (0 inside; a chain has
  // no inside, only its segments).
  double distance_to(Vec2 p) const;
  bool overlaps_height(double lo, double hi) const { return z_max > lo && z_min < hi; }
};

struct World {
  std::string name;
  Pose2 start;
  std::vector<Primitive> primitives;
  Box2 bounds() const;  // of all primitives
};

// Loads and validates a world file; throws InputError naming file, line, key.
World load_world(const std::string& path);

// The largest scene side accepted (m): the map and the ground truth are
// dense grids, 0.05 m cells over 1 km take 400 M cells.
constexpr double kMaxSceneExtentM = 1000.0;

// Validates an in-memory world (used by the loader and by generators):
// non-degenerate primitives, a scene at most kMaxSceneExtentM wide, start inside the scene and outside every
// primitive that crosses [band_lo, band_hi]. Throws InputError.
void validate_world(const World& world, const std::string& source, double band_lo = 0.1,
                    double band_hi = 0.8);

// Signed area of a polygon (positive when counter-clockwise).
double polygon_area(const std::vector<Vec2>& poly);
bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p);

}  // namespace hphs
