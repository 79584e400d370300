#include "sim/truth/generate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

#include "sim/core/file_io.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace {

// Draws from mt19937_64 directly (its sequence is fixed by the standard;
// the standard distributions are not).
struct Rng {
  explicit Rng(uint64_t seed) : g(seed) {}
  int below(int n) { return static_cast<int>(g() % static_cast<uint64_t>(n)); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53; }
  std::mt19937_64 g;
};

Primitive wall(Vec2 a, Vec2 b, double thickness, double height, const std::string& name) {
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.name = name;
  p.center = 0.5 * (a + b);
  Vec2 d = b - a;
  p.size = {norm(d) + thickness, thickness};  // overlap at the corners
  p.yaw = std::atan2(d.y, d.x);
  p.z_min = 0.0;
  p.z_max = height;
  return p;
}

// Horizontal / vertical wall segments on a grid of `cols` x `rows` cells of
// side `cell`, with the lower-left corner at `origin`. h[r][c]: wall on the
// bottom edge of cell (c, r) (r = rows: the top border); v[r][c]: on the
// left edge (c = cols: the right border). Runs of wall are merged.
void emit_walls(World* w, Vec2 origin, double cell, const GenerateOptions& o,
                const std::vector<std::vector<char>>& h, const std::vector<std::vector<char>>& v) {
  int n = 0;
  for (size_t r = 0; r < h.size(); ++r) {
    for (size_t c = 0; c < h[r].size();) {
      if (!h[r][c]) {
        ++c;
        continue;
      }
      size_t e = c;
      while (e < h[r].size() && h[r][e]) ++e;
      Vec2 a{origin.x + c * cell, origin.y + r * cell}, b{origin.x + e * cell, origin.y + r * cell};
      w->primitives.push_back(wall(a, b, o.wall_m, o.wall_height_m, "wall_" + std::to_string(n++)));
      c = e;
    }
  }
  for (size_t c = 0; c < v[0].size(); ++c) {
    for (size_t r = 0; r < v.size();) {
      if (!v[r][c]) {
        ++r;
        continue;
      }
      size_t e = r;
      while (e < v.size() && v[e][c]) ++e;
      Vec2 a{origin.x + c * cell, origin.y + r * cell}, b{origin.x + c * cell, origin.y + e * cell};
      w->primitives.push_back(wall(a, b, o.wall_m, o.wall_height_m, "wall_" + std::to_string(n++)));
      r = e;
    }
  }
}

// A random spanning tree of the cols x rows cell grid (randomised
// depth-first search from cell (0, 0)); each tree edge sets its entry in
// h (between rows) or v (between columns) to `mark`.
void spanning_tree(int cols, int rows, Rng* rng, std::vector<std::vector<char>>* h,
                   std::vector<std::vector<char>>* v, char mark) {
  std::vector<char> seen(static_cast<size_t>(cols) * rows, 0);
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  seen[0] = 1;
  while (!stack.empty()) {
    auto [c, r] = stack.back();
    const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
    int options[4], n = 0;
    for (int k = 0; k < 4; ++k) {
      int nc = c + dc[k], nr = r + dr[k];
      if (nc >= 0 && nr >= 0 && nc < cols && nr < rows && !seen[nr * cols + nc]) options[n++] = k;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    int k = options[rng->below(n)];
    int nc = c + dc[k], nr = r + dr[k];
    if (k == 0) (*v)[r][c + 1] = mark;
    if (k == 1) (*v)[r][c] = mark;
    if (k == 2) (*h)[r + 1][c] = mark;
    if (k == 3) (*h)[r][c] = mark;
    seen[nr * cols + nc] = 1;
    stack.push_back({nc, nr});
  }
}

World generate_maze(const GenerateOptions& o, int cols, int rows, double cell) {
  Rng rng(o.seed);
  // Walls everywhere, then carve a spanning tree by depth-first search.
  std::vector<std::vector<char>> h(rows + 1, std::vector<char>(cols, 1));
  std::vector<std::vector<char>> v(rows, std::vector<char>(cols + 1, 1));
  spanning_tree(cols, rows, &rng, &h, &v, 0);
  World w;
  w.name = "maze_" + std::to_string(o.seed);
  w.start = {0.5 * cell, 0.5 * cell, 0.0};
  emit_walls(&w, {0.0, 0.0}, cell, o, h, v);
  return w;
}

World generate_rooms(const GenerateOptions& o, int cols, int rows, double room) {
  Rng rng(o.seed);
  std::vector<std::vector<char>> h(rows + 1, std::vector<char>(cols, 1));
  std::vector<std::vector<char>> v(rows, std::vector<char>(cols + 1, 1));
  // Doors: a random spanning tree (randomised depth-first), then extra ones.
  std::vector<std::vector<char>> door_h(rows + 1, std::vector<char>(cols, 0)), door_v(rows, std::vector<char>(cols + 1, 0));
  spanning_tree(cols, rows, &rng, &door_h, &door_v, 1);
  for (int r = 1; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) door_h[r][c] |= rng.below(4) == 0;
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 1; c < cols; ++c) door_v[r][c] |= rng.below(4) == 0;
  }
  World w;
  w.name = "rooms_" + std::to_string(o.seed);
  w.start = {0.5 * room, 0.5 * room, 0.0};
  // Walls with door gaps: each wall edge of a room is split around its door.
  int n = 0;
  const double t = o.wall_m, hgt = o.wall_height_m, half_door = 0.5 * o.door_m;
  auto edge = [&](Vec2 a, Vec2 b, bool has_door) {
    if (!has_door) {
      w.primitives.push_back(wall(a, b, t, hgt, "wall_" + std::to_string(n++)));
      return;
    }
    double len = distance(a, b);
    double at = rng.uniform(half_door + 0.5, len - half_door - 0.5);  // the door's centre along the edge
    Vec2 u = (1.0 / len) * (b - a);
    w.primitives.push_back(wall(a, a + (at - half_door) * u, t, hgt, "wall_" + std::to_string(n++)));
    w.primitives.push_back(wall(a + (at + half_door) * u, b, t, hgt, "wall_" + std::to_string(n++)));
  };
  for (int r = 0; r <= rows; ++r) {
    for (int c = 0; c < cols; ++c) edge({c * room, r * room}, {(c + 1) * room, r * room}, door_h[r][c]);
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c <= cols; ++c) edge({c * room, r * room}, {c * room, (r + 1) * room}, door_v[r][c]);
  }
  // Furniture off the room centres and the door lanes: a low box (seen by
  // the lower beams only, still hit by the body), a table top (0.7-0.78 m),
  // a pillar; never in the start room.
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (r == 0 && c == 0) continue;
      const Vec2 corner{c * room + 1.0, r * room + 1.0};
      Primitive p;
      p.name = "furniture_" + std::to_string(n++);
      switch (rng.below(4)) {
        case 0:
          p.type = PrimitiveType::kBox;
          p.center = corner + Vec2{0.4, 0.3};
          p.size = {0.8, 0.6};
          p.z_max = 0.35;
          break;
        case 1:
          p.type = PrimitiveType::kBox;
          p.center = corner + Vec2{0.5, 0.4};
          p.size = {1.0, 0.8};
          p.z_min = 0.7;
          p.z_max = 0.78;
          break;
        case 2:
          p.type = PrimitiveType::kCylinder;
          p.center = corner + Vec2{0.25, 0.25};
          p.radius = 0.25;
          p.z_max = 2.5;
          break;
        default:
          continue;  // an empty room
      }
      w.primitives.push_back(p);
    }
  }
  return w;
}

// Hazards: the cases that break naive references and mappers. A hall (the
// left 60 %) with solid blocks, pillars, free-standing thin walls close to
// the outer wall (shadow pockets behind them, some too narrow for the
// robot) and low obstacles (0.1 to 0.3 m, under the LiDAR's upper beams);
// a partition with a door onto a corridor 0.2 to 0.4 m wider than the
// robot (0.6 m across for the paper's) that leads to a room, and a slit
// narrower than the robot (0.5 to 0.83 of its width: 0.3 to 0.5 m for the
// paper's) into a second room the robot can only look into.
World generate_hazards(const GenerateOptions& o) {
  Rng rng(o.seed);
  const double W = o.width_m, H = o.height_m, t = o.wall_m, hgt = o.wall_height_m;
  World w;
  w.name = "hazards_" + std::to_string(o.seed);
  w.start = {1.0, 1.0, 0.0};
  int n = 0;
  auto add_wall = [&](Vec2 a, Vec2 b, double thick, const std::string& what) {
    w.primitives.push_back(wall(a, b, thick, hgt, what + "_" + std::to_string(n++)));
  };
  // Outer walls.
  add_wall({0, 0}, {W, 0}, t, "wall");
  add_wall({W, 0}, {W, H}, t, "wall");
  add_wall({W, H}, {0, H}, t, "wall");
  add_wall({0, H}, {0, 0}, t, "wall");
  // The partition at xp, split around a door at y_door (the corridor's
  // mouth) and a slit at y_slit; a wall at y = H / 2 on the right splits the
  // corridor's room from the slit's room.
  const double xp = std::round(0.6 * W * 10.0) / 10.0;
  const double r = o.robot_radius_m;
  const double corridor = 2.0 * r + rng.uniform(0.2, 0.4);
  const double slit = rng.uniform(0.3, 0.5) * (r / 0.3);
  const double y_door = rng.uniform(1.5, 0.5 * H - 1.5);
  const double y_slit = rng.uniform(0.5 * H + 1.0, H - 1.0);
  // wall() lengthens a segment by half the thickness at each end (corners
  // overlap), so the pieces stop half a thickness short: the door's and the
  // slit's free widths are exactly `corridor` and `slit`.
  add_wall({xp, 0}, {xp, y_door - 0.5 * corridor - 0.5 * t}, t, "partition");
  add_wall({xp, y_door + 0.5 * corridor + 0.5 * t}, {xp, y_slit - 0.5 * slit - 0.5 * t}, t, "partition");
  add_wall({xp, y_slit + 0.5 * slit + 0.5 * t}, {xp, H}, t, "partition");
  add_wall({xp, 0.5 * H}, {W, 0.5 * H}, t, "partition");
  // The corridor: two walls from the door into the lower room, 3 m long
  // (shorter if the room is narrow).
  const double len = std::min(3.0, W - xp - 1.5);
  add_wall({xp, y_door - 0.5 * corridor - 0.5 * t}, {xp + len, y_door - 0.5 * corridor - 0.5 * t}, t, "corridor");
  add_wall({xp, y_door + 0.5 * corridor + 0.5 * t}, {xp + len, y_door + 0.5 * corridor + 0.5 * t}, t, "corridor");

  // The hall's furniture, each with a keep-out box so that the robot can
  // pass between any two (1.2 m) and the start stays clear.
  // The door's and the slit's aprons stay clear too: a block or a low box
  // in front of the door would close the corridor's room to the robot.
  std::vector<Box2> taken = {{0.0, 0.0, 2.2, 2.2},
                             {xp - 1.6, y_door - 0.5 * corridor - 0.8, xp, y_door + 0.5 * corridor + 0.8},
                             {xp - 1.6, y_slit - 0.5 * slit - 0.8, xp, y_slit + 0.5 * slit + 0.8}};
  auto fits = [&](Box2 b, double margin) {
    if (b.min_x < 0.3 || b.min_y < 0.3 || b.max_x > xp - 0.3 || b.max_y > H - 0.3) return false;
    for (const Box2& q : taken) {
      if (b.min_x - margin < q.max_x && b.max_x + margin > q.min_x && b.min_y - margin < q.max_y &&
          b.max_y + margin > q.min_y) {
        return false;
      }
    }
    return true;
  };
  auto place = [&](double sx, double sy, double margin, Vec2* c) {
    for (int tries = 0; tries < 60; ++tries) {
      Vec2 p{rng.uniform(0.5 * sx + 0.3, xp - 0.5 * sx - 0.3), rng.uniform(0.5 * sy + 0.3, H - 0.5 * sy - 0.3)};
      Box2 b{p.x - 0.5 * sx, p.y - 0.5 * sy, p.x + 0.5 * sx, p.y + 0.5 * sy};
      if (!fits(b, margin)) continue;
      taken.push_back(b);
      *c = p;
      return true;
    }
    return false;
  };
  const double area = xp * H;
  // Thin walls along the outer walls (0.4 to 1.0 m from them): pockets.
  const int thin = std::max(1, static_cast<int>(area / 150.0));
  for (int i = 0; i < thin; ++i) {
    const double gap = rng.uniform(0.4, 1.0), l = rng.uniform(2.0, 3.5), th = rng.uniform(0.05, 0.1);
    const bool bottom = rng.below(2) == 0;
    for (int tries = 0; tries < 30; ++tries) {
      const double x = rng.uniform(2.5, std::max(2.6, xp - l - 0.5));
      const double y = bottom ? gap + 0.5 * th : H - gap - 0.5 * th;
      Box2 b{x, y - 0.5 * th - gap, x + l, y + 0.5 * th + gap};
      if (!bottom) b = {x, y - 0.5 * th - gap, x + l, H};
      if (b.max_x > xp - 0.3 || !fits({b.min_x, std::max(b.min_y, 0.31), b.max_x, std::min(b.max_y, H - 0.31)}, 1.0)) {
        continue;
      }
      taken.push_back(b);
      add_wall({x, y}, {x + l, y}, th, "thin");
      break;
    }
  }
  // A solid of the hall: a box of size (sx, sy), or a cylinder of radius r.
  auto add_solid = [&](const std::string& what, PrimitiveType type, Vec2 c, Vec2 size, double r, double z_max) {
    Primitive p;
    p.type = type;
    p.name = what + "_" + std::to_string(n++);
    p.center = c;
    p.size = size;
    p.radius = r;
    p.z_max = z_max;
    w.primitives.push_back(p);
  };
  const int blocks = std::max(1, static_cast<int>(area / 80.0));
  for (int i = 0; i < blocks; ++i) {
    const double sx = rng.uniform(1.0, 2.0), sy = rng.uniform(1.0, 2.0);
    Vec2 c;
    if (place(sx, sy, 1.2, &c)) add_solid("block", PrimitiveType::kBox, c, {sx, sy}, 0.0, hgt);
  }
  const int pillars = std::max(2, static_cast<int>(area / 40.0));
  for (int i = 0; i < pillars; ++i) {
    const double r = rng.uniform(0.15, 0.3);
    Vec2 c;
    if (place(2 * r, 2 * r, 1.2, &c)) add_solid("pillar", PrimitiveType::kCylinder, c, {}, r, hgt);
  }
  const int low = std::max(2, static_cast<int>(area / 40.0));
  for (int i = 0; i < low; ++i) {
    const double sx = rng.uniform(0.4, 0.8), sy = rng.uniform(0.4, 0.8);
    Vec2 c;
    if (place(sx, sy, 1.2, &c)) add_solid("low", PrimitiveType::kBox, c, {sx, sy}, 0.0, rng.uniform(0.1, 0.3));
  }
  return w;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

World generate_world(const GenerateOptions& o) {
  if (o.kind != "maze" && o.kind != "rooms" && o.kind != "hazards") {
    throw InputError("--kind: unknown world kind '" + o.kind + "' (maze, rooms or hazards)");
  }
  if (o.kind == "hazards") {
    if (!(o.robot_radius_m > 0.0) || o.robot_radius_m > 1.0) {
      throw InputError("robot radius " + num(o.robot_radius_m) + " m: a hazards world is sized for a body of 0 to 1 m radius");
    }
    if (o.width_m < 12.0 || o.height_m < 8.0) {
      throw InputError("--size: " + num(o.width_m) + "x" + num(o.height_m) + " m is smaller than 12x8 m (hazards)");
    }
    World w = generate_hazards(o);
    validate_world(w, "generated world");
    return w;
  }
  const double cell = o.kind == "maze" ? o.cell_m : 2.0 * o.cell_m;
  const int cols = static_cast<int>(std::floor(o.width_m / cell));
  const int rows = static_cast<int>(std::floor(o.height_m / cell));
  if (cols < 1 || rows < 1) {
    throw InputError("--size: " + num(o.width_m) + "x" + num(o.height_m) + " m is smaller than one " +
                     (o.kind == "maze" ? "corridor cell" : "room") + " of " + num(cell) + " m");
  }
  if (o.kind == "rooms" && cell < o.door_m + 1.2) throw InputError("--size: rooms too small for their doors");
  World w = o.kind == "maze" ? generate_maze(o, cols, rows, cell) : generate_rooms(o, cols, rows, cell);
  validate_world(w, "generated world");
  return w;
}

namespace {

// A single-quoted YAML scalar.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void save_world(const World& w, const std::string& path, const std::string& header) {
  std::string out;
  if (!header.empty()) out += "# " + header + "\n";
  out += "name: " + quoted(w.name) + "\n";
  out += "start: {x_m: " + num(w.start.x) + ", y_m: " + num(w.start.y) + ", yaw_rad: " + num(w.start.yaw) + "}\n";
  out += "primitives:\n";
  for (const Primitive& p : w.primitives) {
    out += "  - {";
    if (p.type == PrimitiveType::kBox) {
      out += "type: box, name: " + quoted(p.name) + ", center_m: [" + num(p.center.x) + ", " + num(p.center.y) +
             "], size_m: [" + num(p.size.x) + ", " + num(p.size.y) + "], yaw_rad: " + num(p.yaw);
    } else if (p.type == PrimitiveType::kCylinder) {
      out += "type: cylinder, name: " + quoted(p.name) + ", center_m: [" + num(p.center.x) + ", " + num(p.center.y) +
             "], radius_m: " + num(p.radius);
    } else {
      out += std::string("type: ") + (p.type == PrimitiveType::kChain ? "chain" : "polygon") +
             ", name: " + quoted(p.name) + ", vertices_m: [";
      for (size_t i = 0; i < p.vertices.size(); ++i) {
        out += (i ? ", [" : "[") + num(p.vertices[i].x) + ", " + num(p.vertices[i].y) + "]";
      }
      out += "]";
    }
    out += ", z_min_m: " + num(p.z_min) + ", z_max_m: " + num(p.z_max) + "}\n";
  }
  write_file_atomic(path, out);
}

}  // namespace hphs
