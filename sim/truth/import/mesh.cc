#include "sim/truth/import/mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, std::vector<Triangle3>* out) {
  const aiMatrix4x4 m = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no footprint
      Triangle3 t;
      for (int i = 0; i < 3; ++i) {
        aiVector3D v = m * mesh->mVertices[face.mIndices[i]];
        t[i] = {v.x, v.y, v.z};
      }
      out->push_back(t);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], m, out);
}

// COLLADA's number lists checked before Assimp reads them: Assimp 5.2
// loops, allocating until it runs out of memory, on an index list with a
// stray byte in it (found by fuzz_mesh).
void check_collada(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw InputError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": cannot read mesh: malformed XML: " +
                     doc.ErrorStr());
  }
  std::vector<const tinyxml2::XMLElement*> todo;
  if (doc.RootElement() != nullptr) todo.push_back(doc.RootElement());
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    const std::string name = e->Name();
    if (name == "p" || name == "v" || name == "vcount" || name == "h" || name == "float_array" ||
        name == "int_array") {
      const char* text = e->GetText();
      for (const char* c = text != nullptr ? text : ""; *c != '\0'; ++c) {
        if (!std::isdigit(static_cast<unsigned char>(*c)) && !std::isspace(static_cast<unsigned char>(*c)) &&
            std::string("+-.eE").find(*c) == std::string::npos && !(name == "float_array" && std::isalpha(static_cast<unsigned char>(*c)))) {
          throw InputError(path + ":" + std::to_string(e->GetLineNum()) + ": <" + name +
                           ">: cannot read mesh: not a list of numbers");
        }
      }
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
  }
}

// Where a triangle meets the plane z = h (h strictly inside its z range):
// a segment oriented so that the solid lies to its left, seen from above,
// when the triangle faces outward.
struct Segment {
  double x0, y0, x1, y1;
};

bool slice(const Triangle3& t, double h, Segment* s) {
  double pts[2][2];
  int n = 0;
  for (int i = 0; i < 3 && n < 2; ++i) {
    const Point3& a = t[i];
    const Point3& b = t[(i + 1) % 3];
    if ((a[2] < h) == (b[2] < h)) continue;
    double u = (h - a[2]) / (b[2] - a[2]);
    pts[n][0] = a[0] + u * (b[0] - a[0]);
    pts[n][1] = a[1] + u * (b[1] - a[1]);
    ++n;
  }
  if (n != 2) return false;
  // Normal n = (b - a) x (c - a); the segment runs along n rotated a
  // quarter turn counter-clockwise in the plane.
  double ux = t[1][0] - t[0][0], uy = t[1][1] - t[0][1], uz = t[1][2] - t[0][2];
  double vx = t[2][0] - t[0][0], vy = t[2][1] - t[0][1], vz = t[2][2] - t[0][2];
  double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz;
  double dx = pts[1][0] - pts[0][0], dy = pts[1][1] - pts[0][1];
  if (dx * -ny + dy * nx < 0) std::swap(pts[0], pts[1]);
  *s = {pts[0][0], pts[0][1], pts[1][0], pts[1][1]};
  return true;
}

struct Raster {
  double x0 = 0, y0 = 0, cell = 0.02;  // corner of cell (0, 0)
  int cols = 0, rows = 0;
  double col_of(double x) const { return (x - x0) / cell - 0.5; }
  double row_of(double y) const { return (y - y0) / cell - 0.5; }
};

// The cross-section at height h: cells inside by the nonzero winding rule
// (closed surfaces, overlapping parts united), plus every slice segment
// drawn one cell wide (open sheets, thin walls). A row whose windings do
// not cancel crosses an open surface and keeps only the drawn segments.
cv::Mat cross_section(const std::vector<Triangle3>& tris, double h, const Raster& g) {
  std::vector<Segment> segs;
  Segment s;
  for (const Triangle3& t : tris) {
    if (slice(t, h, &s)) segs.push_back(s);
  }
  cv::Mat m = cv::Mat::zeros(g.rows, g.cols, CV_8U);
  // Each segment visits only the rows whose centres it spans, so a large
  // mesh costs its crossings, not rows times segments.
  std::vector<std::vector<std::pair<double, int>>> rows(g.rows);
  for (const Segment& e : segs) {
    bool up = e.y1 > e.y0;
    double lo = up ? e.y0 : e.y1, hi = up ? e.y1 : e.y0;
    int r0 = std::max(0, static_cast<int>(std::ceil(g.row_of(lo))));
    int r1 = std::min(g.rows - 1, static_cast<int>(std::ceil(g.row_of(hi))) - 1);
    for (int r = r0; r <= r1; ++r) {
      const double y = g.y0 + (r + 0.5) * g.cell;
      if (!(y >= lo && y < hi)) continue;  // half-open: a shared end counts once
      rows[r].push_back({e.x0 + (y - e.y0) / (e.y1 - e.y0) * (e.x1 - e.x0), up ? 1 : -1});
    }
  }
  for (int r = 0; r < g.rows; ++r) {
    std::vector<std::pair<double, int>>& xs = rows[r];
    if (xs.empty()) continue;
    std::sort(xs.begin(), xs.end());
    int total = 0;
    for (const auto& x : xs) total += x.second;
    if (total != 0) continue;
    int winding = 0;
    uint8_t* row = m.ptr<uint8_t>(r);
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      winding += xs[i].second;
      if (winding == 0) continue;
      int c0 = std::max(0, static_cast<int>(std::ceil(g.col_of(xs[i].first))));
      int c1 = std::min(g.cols - 1, static_cast<int>(std::floor(g.col_of(xs[i + 1].first))));
      for (int c = c0; c <= c1; ++c) row[c] = 255;
    }
  }
  for (const Segment& e : segs) {
    cv::Point a(static_cast<int>(std::lround(g.col_of(e.x0))), static_cast<int>(std::lround(g.row_of(e.y0))));
    cv::Point b(static_cast<int>(std::lround(g.col_of(e.x1))), static_cast<int>(std::lround(g.row_of(e.y1))));
    cv::line(m, a, b, cv::Scalar(255), 1, cv::LINE_8);
  }
  return m;
}

bool proper_cross(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c, const cv::Point2d& d) {
  auto orient = [](const cv::Point2d& p, const cv::Point2d& q, const cv::Point2d& r) {
    double v = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    return (v > 1e-12) - (v < -1e-12);
  };
  int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  auto on = [](const cv::Point2d& p, const cv::Point2d& q, const cv::Point2d& r) {  // r on segment pq
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) ||
         (o4 == 0 && on(c, d, b));
}

double signed_area(const std::vector<cv::Point2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const cv::Point2d& u = p[i];
    const cv::Point2d& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}

// Simple: no two non-adjacent edges meet, no vertex repeats.
bool is_simple(const std::vector<cv::Point2d>& p) {
  const size_t n = p.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (p[i] == p[j]) return false;
      bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent && proper_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

// Outlines of a mask as hole-free pixel-centre contours: a region with a
// hole (a room's walls) is cut in two through the hole, the two halves
// sharing the column of the cut, until no hole is left.
void hole_free_outlines(const cv::Mat& mask, int depth, std::vector<std::vector<cv::Point>>* out) {
  cv::Mat labels;
  int n = cv::connectedComponents(mask, labels, 8, CV_32S);
  for (int k = 1; k < n; ++k) {
    cv::Mat part = labels == k;
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hier;
    cv::findContours(part.clone(), contours, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    int outer = -1;
    std::vector<int> hole_x;
    for (size_t i = 0; i < contours.size(); ++i) {
      if (hier[i][3] < 0 && outer < 0) outer = static_cast<int>(i);
      if (hier[i][3] >= 0) {
        cv::Rect hb = cv::boundingRect(contours[i]);
        hole_x.push_back(hb.x + hb.width / 2);
      }
    }
    if (outer < 0) continue;
    if (hole_x.empty() || depth >= 16) {  // past 16 cuts the holes are filled
      out->push_back(contours[outer]);
      continue;
    }
    // Through the median hole, so that many rooms in a row take few cuts.
    std::nth_element(hole_x.begin(), hole_x.begin() + hole_x.size() / 2, hole_x.end());
    int cut = hole_x[hole_x.size() / 2];
    cv::Mat left = part.clone(), right = part.clone();
    left.colRange(cut + 1, part.cols).setTo(0);
    right.colRange(0, cut).setTo(0);
    hole_free_outlines(left, depth + 1, out);
    hole_free_outlines(right, depth + 1, out);
  }
}

void add_polygons(const cv::Mat& band, const Raster& g, double z_lo, double z_hi, const std::string& name,
                  std::vector<Primitive>* out) {
  cv::Mat grown;
  // One cell of growth: thin sheets keep a thickness, and the pixel-centre
  // outline reaches half a cell beyond the cells it encloses.
  cv::dilate(band, grown, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  std::vector<std::vector<cv::Point>> outlines;
  hole_free_outlines(grown, 0, &outlines);
  auto to_world = [&](const std::vector<cv::Point>& px) {
    std::vector<cv::Point2d> w;
    for (const cv::Point& q : px) w.push_back({g.x0 + (q.x + 0.5) * g.cell, g.y0 + (q.y + 0.5) * g.cell});
    return w;
  };
  for (const auto& o : outlines) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(o, simple, 0.75, true);
    std::vector<cv::Point2d> poly = to_world(simple);
    if (!is_simple(poly) || std::fabs(signed_area(poly)) < 1e-6) {
      // Outlines that touch themselves (regions meeting at a corner) are
      // covered by their convex hull instead.
      std::vector<cv::Point> hull;
      cv::convexHull(o, hull);
      poly = to_world(hull);
      if (poly.size() < 3 || std::fabs(signed_area(poly)) < 1e-6) continue;
    }
    if (signed_area(poly) < 0) std::reverse(poly.begin(), poly.end());
    Primitive p;
    p.type = PrimitiveType::kPolygon;
    p.name = name;
    // At 0.1 mm: the mesh's float noise does not reach the world file.
    for (const auto& q : poly) p.vertices.push_back({std::round(q.x * 1e4) / 1e4, std::round(q.y * 1e4) / 1e4});
    p.z_min = z_lo;
    p.z_max = z_hi;
    out->push_back(std::move(p));
  }
}

}  // namespace

std::vector<Triangle3> read_mesh(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": no such mesh file");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".dae") check_collada(path);
  Assimp::Importer importer;
  // Gazebo reads COLLADA vertices with z up whatever <up_axis> says
  // (TurtleBot3's Y_UP hexagons stand upright there), so Assimp must not
  // turn them; it still applies <unit>.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    throw InputError(path + ": cannot read mesh: " + (why.empty() ? "unknown format" : why));
  }
  std::vector<Triangle3> tris;
  collect(scene, scene->mRootNode, aiMatrix4x4(), &tris);
  for (const Triangle3& t : tris) {
    for (const Point3& v : t) {
      for (double c : v) {
        if (!std::isfinite(c)) throw InputError(path + ": cannot read mesh: a vertex is not finite");
      }
    }
  }
  if (tris.empty()) throw InputError(path + ": the mesh holds no triangles");
  return tris;
}

std::vector<Primitive> mesh_footprint(const std::vector<Triangle3>& triangles, const std::string& name,
                                      const MeshFootprintOptions& o) {
  std::vector<Primitive> out;
  std::vector<double> z;
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  std::vector<Triangle3> tris;
  for (const Triangle3& t : triangles) {
    double top = std::max({t[0][2], t[1][2], t[2][2]});
    if (top <= 0.0) continue;  // below the floor: never seen, never hit
    tris.push_back(t);
    for (const Point3& v : t) {
      z.push_back(std::max(0.0, v[2]));
      min_x = std::min(min_x, v[0]);
      max_x = std::max(max_x, v[0]);
      min_y = std::min(min_y, v[1]);
      max_y = std::max(max_y, v[1]);
    }
  }
  if (tris.empty()) return out;
  std::sort(z.begin(), z.end());
  std::vector<double> levels;
  for (double h : z) {
    if (levels.empty() || h - levels.back() > o.level_tolerance_m) levels.push_back(h);
  }
  if (static_cast<int>(levels.size()) > o.max_levels) {
    // A curved mesh has a height for every ring of vertices: sampled evenly.
    double lo = levels.front(), hi = levels.back();
    levels.clear();
    for (int i = 0; i < o.max_levels; ++i) levels.push_back(lo + (hi - lo) * i / (o.max_levels - 1));
  }
  if (levels.size() < 2) return out;  // flat: no height to stand in the way

  Raster g;
  g.cell = o.cell_m;
  // Very large meshes get coarser cells: at most 4096 on a side.
  g.cell = std::max(g.cell, std::max(max_x - min_x, max_y - min_y) / 4096.0);
  g.x0 = min_x - 3 * g.cell;
  g.y0 = min_y - 3 * g.cell;
  g.cols = static_cast<int>(std::ceil((max_x - min_x) / g.cell)) + 6;
  g.rows = static_cast<int>(std::ceil((max_y - min_y) / g.cell)) + 6;

  cv::Mat band;
  double band_lo = 0, band_hi = 0;
  auto close_band = [&] {
    if (!band.empty() && cv::countNonZero(band) > 0) add_polygons(band, g, band_lo, band_hi, name, &out);
    band = cv::Mat();
  };
  for (size_t i = 0; i + 1 < levels.size(); ++i) {
    cv::Mat m = cross_section(tris, 0.5 * (levels[i] + levels[i + 1]), g);
    if (!band.empty()) {
      // The band goes on while the sections differ only by slivers at most
      // two cells wide (tessellation, a gentle slope): what differs has
      // nothing left after one erosion. A door, a shelf or a table top
      // differs by more and starts a new band.
      cv::Mat diff = band ^ m, core;
      cv::erode(diff, core, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
      if (cv::countNonZero(core) == 0) {
        band |= m;  // the band's footprint covers each of its sections
        band_hi = levels[i + 1];
        continue;
      }
      close_band();
    }
    band = m;
    band_lo = levels[i];
    band_hi = levels[i + 1];
  }
  close_band();
  return out;
}

}  // namespace hphs
