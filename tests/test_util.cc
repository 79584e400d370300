#include "test_util.h"

#include <fstream>
#include <sstream>

namespace hphs::test {

OccupancyGrid grid_from_ascii(const std::vector<std::string>& rows, double res) {
  OccupancyGrid g(res);
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows[0].size());
  g.ensure_contains({0, 0}, {w - 1, h - 1}, 0);
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x) {
      char c = rows[r][x];
      float v = c == '#' ? 3.0f : (c == '.' ? -3.0f : 0.0f);
      g.data()[g.index({x, h - 1 - r})] = v;
    }
  }
  return g;
}

Primitive box(double x0, double y0, double x1, double y1, double z0, double z1) {
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  p.size = {x1 - x0, y1 - y0};
  p.z_min = z0;
  p.z_max = z1;
  p.name = "box";
  return p;
}

Costmap bare_costmap(const OccupancyGrid& g) {
  CostmapOptions o;
  o.lethal_radius_m = 0.01;
  o.soft_radius_m = 0.01;
  o.unknown_cost = 0.0;
  Costmap cm(o);
  cm.update(g, {0, 0}, {0, 0});
  return cm;
}

std::vector<std::vector<std::string>> read_csv_rows(const std::string& path, size_t columns) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    f.resize(columns);
    rows.push_back(std::move(f));
  }
  return rows;
}

World square_room(double half) {
  World w;
  w.name = "room";
  const double t = 0.2;
  w.primitives = {box(-half - t, -half - t, half + t, -half), box(-half - t, half, half + t, half + t),
                  box(-half - t, -half, -half, half), box(half, -half, half + t, half)};
  return w;
}

}  // namespace hphs::test
