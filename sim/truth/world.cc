#include "sim/truth/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/core/yaml_reader.h"

namespace hphs {

namespace {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * ab);
}

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

}  // namespace

double polygon_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

std::vector<Vec2> Primitive::outline() const {
  switch (type) {
    case PrimitiveType::kBox: {
      double c = std::cos(yaw), s = std::sin(yaw);
      double hx = 0.5 * size.x, hy = 0.5 * size.y;
      std::vector<Vec2> out;
      const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      for (const auto& k : corners) {
        out.push_back({center.x + c * k[0] - s * k[1], center.y + s * k[0] + c * k[1]});
      }
      return out;
    }
    case PrimitiveType::kPolygon:
    case PrimitiveType::kChain:
      return vertices;
    case PrimitiveType::kCylinder:
      return {};
  }
  return {};
}

Box2 Primitive::bounds() const {
  if (type == PrimitiveType::kCylinder) {
    return {center.x - radius, center.y - radius, center.x + radius, center.y + radius};
  }
  Box2 b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (Vec2 v : outline()) {
    b.min_x = std::min(b.min_x, v.x);
    b.min_y = std::min(b.min_y, v.y);
    b.max_x = std::max(b.max_x, v.x);
    b.max_y = std::max(b.max_y, v.y);
  }
  return b;
}

double Primitive::distance_to(Vec2 p) const {
  if (type == PrimitiveType::kCylinder) return std::max(0.0, distance(p, center) - radius);
  std::vector<Vec2> poly = outline();
  if (type != PrimitiveType::kChain && point_in_polygon(poly, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

Box2 World::bounds() const {
  Box2 b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Primitive& p : primitives) {
    Box2 q = p.bounds();
    b.min_x = std::min(b.min_x, q.min_x);
    b.min_y = std::min(b.min_y, q.min_y);
    b.max_x = std::max(b.max_x, q.max_x);
    b.max_y = std::max(b.max_y, q.max_y);
  }
  return b;
}

void validate_world(const World& world, const std::string& source, double band_lo,
                    double band_hi) {
  if (world.primitives.empty()) throw InputError(source + ": the world has no primitives");
  Box2 b = world.bounds();
  // The maps and the ground truth are dense grids over the scene.
  if (b.max_x - b.min_x > kMaxSceneExtentM || b.max_y - b.min_y > kMaxSceneExtentM) {
    throw InputError(source + ": the scene spans " + std::to_string(b.max_x - b.min_x) + " x " +
                     std::to_string(b.max_y - b.min_y) + " m, more than " + std::to_string(kMaxSceneExtentM) +
                     " m on a side");
  }
  const Pose2& s = world.start;
  if (s.x < b.min_x || s.x > b.max_x || s.y < b.min_y || s.y > b.max_y) {
    throw InputError(source + ": key 'start': start (" + std::to_string(s.x) + ", " +
                     std::to_string(s.y) + ") lies outside the scene");
  }
  for (const Primitive& p : world.primitives) {
    if (p.overlaps_height(band_lo, band_hi) && p.distance_to(s.position()) <= 0.0) {
      throw InputError(source + ": key 'start': start lies inside primitive '" + p.name + "'");
    }
  }
}

namespace {

Primitive parse_primitive(const YAML::Node& node, const std::string& file, const std::string& path) {
  MapReader r(node, file, path);
  Primitive p;
  std::string type = r.require_string("type");
  r.get("name", &p.name);
  if (p.name.empty()) p.name = path;
  if (type == "box") {
    p.type = PrimitiveType::kBox;
    std::vector<double> c = r.require_numbers("center_m", 2);
    std::vector<double> sz = r.require_numbers("size_m", 2);
    p.center = {c[0], c[1]};
    if (sz[0] <= 0.0 || sz[1] <= 0.0) r.fail("size_m", "box sides must be > 0");
    p.size = {sz[0], sz[1]};
    r.get("yaw_rad", &p.yaw);
  } else if (type == "cylinder") {
    p.type = PrimitiveType::kCylinder;
    std::vector<double> c = r.require_numbers("center_m", 2);
    p.center = {c[0], c[1]};
    p.radius = r.require_number("radius_m", Range::positive());
  } else if (type == "polygon" || type == "chain") {
    p.type = type == "polygon" ? PrimitiveType::kPolygon : PrimitiveType::kChain;
    YAML::Node verts = r.child("vertices_m");
    if (!verts || !verts.IsSequence() || verts.size() < 3) {
      r.fail("vertices_m", "a " + type + " needs a list of at least 3 [x, y] vertices");
    }
    for (const auto& v : verts) {
      if (!v.IsSequence() || v.size() != 2) r.fail_at(v, "vertices_m", "each vertex is [x, y]");
      double x = 0, y = 0;
      try {
        x = v[0].as<double>();
        y = v[1].as<double>();
      } catch (const YAML::Exception&) {
        r.fail_at(v, "vertices_m", "vertex coordinates must be numbers");
      }
      if (!std::isfinite(x) || !std::isfinite(y)) r.fail_at(v, "vertices_m", "vertex not finite");
      p.vertices.push_back({x, y});
    }
    if (p.type == PrimitiveType::kChain) {
      // Box2D welds corners closer than its linear slop (5 mm).
      for (size_t i = 0; i < p.vertices.size(); ++i) {
        if (distance(p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]) < 0.01) {
          r.fail_at(verts[i], "vertices_m", "chain corners closer than 0.01 m");
        }
      }
    }
  } else {
    r.fail("type", "unknown primitive type '" + type + "' (box, cylinder, polygon or chain)");
  }
  if (p.type == PrimitiveType::kPolygon) {
    double area = polygon_area(p.vertices);
    if (std::fabs(area) < 1e-6) r.fail("vertices_m", "polygon has zero area");
    if (area < 0) std::reverse(p.vertices.begin(), p.vertices.end());
    size_t n = p.vertices.size();
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        if (segments_cross(p.vertices[i], p.vertices[(i + 1) % n], p.vertices[j],
                           p.vertices[(j + 1) % n])) {
          r.fail("vertices_m", "polygon edges cross each other; it must be simple");
        }
      }
    }
  }
  // A primitive may reach below the floor (Gazebo models often do); only
  // its part above z = 0 is ever seen or hit.
  p.z_min = r.require_number("z_min_m");
  p.z_max = r.require_number("z_max_m", Range::positive());
  if (p.z_max <= p.z_min) r.fail("z_max_m", "must be greater than z_min_m");
  r.finish();
  return p;
}

}  // namespace

World load_world(const std::string& path) {
  YAML::Node root = load_yaml_file(path);
  MapReader r(root, path, "");
  World w;
  w.name = r.require_string("name");
  MapReader start = r.child_map("start");
  w.start.x = start.require_number("x_m");
  w.start.y = start.require_number("y_m");
  start.get("yaw_rad", &w.start.yaw);
  start.finish();
  YAML::Node prims = r.child("primitives");
  if (!prims) r.fail("primitives", "missing required key");
  if (!prims.IsSequence()) r.fail("primitives", "must be a list of primitives");
  for (size_t i = 0; i < prims.size(); ++i) {
    w.primitives.push_back(parse_primitive(prims[i], path, "primitives[" + std::to_string(i) + "]"));
  }
  r.finish();
  validate_world(w, path);
  return w;
}

}  // namespace hphs
