#include "app/render/map_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string_view>

#include "sim/core/file_io.h"

// The PNG writer compiled here, private to this file (static): the shared
// libstb's symbols resolve to whichever loaded library exports them first
// (libdraco, through Assimp, carries its own copy), and so would its
// settings below.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace hphs {

namespace {

constexpr int kTitleHeight = 28;

// Paper's colours.
constexpr Rgb kFree{255, 255, 255};
constexpr Rgb kOccupied{0, 0, 0};
constexpr Rgb kUnknown{190, 190, 190};
// Free space connected to the start that no pose of the robot can map (the
// ground truth's free region minus its observable region), while unknown.
constexpr Rgb kNeverObservable{222, 196, 150};
constexpr Rgb kOutline{170, 200, 235};
constexpr Rgb kFrontier{245, 200, 0};
// Frontiers by kind, when the planner labels them (HPHS: gap, open sector, image).
constexpr Rgb kKindColours[] = {{245, 200, 0}, {0, 170, 220}, {240, 120, 170}, {120, 90, 40}};
constexpr int kKindCount = sizeof kKindColours / sizeof kKindColours[0];

Rgb frontier_colour(const PlannerDebug& d, size_t i) {
  if (d.kind_names.empty() || i >= d.frontier_kinds.size()) return kFrontier;
  return kKindColours[std::clamp(d.frontier_kinds[i], 0, kKindCount - 1)];
}
constexpr Rgb kTarget{150, 40, 200};
constexpr Rgb kRemaining{60, 180, 75};
constexpr Rgb kCurrent{20, 40, 140};
constexpr Rgb kRobot{220, 30, 30};
constexpr Rgb kLidar{230, 90, 40};

// Red at s = 0 through the rainbow to purple at s = 1 (hue 0 to 280 deg).
Rgb rainbow(double s) {
  double h = 280.0 * std::clamp(s, 0.0, 1.0) / 60.0;
  double x = 1.0 - std::fabs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  if (h < 1) { r = 1; g = x; }
  else if (h < 2) { r = x; g = 1; }
  else if (h < 3) { g = 1; b = x; }
  else if (h < 4) { g = x; b = 1; }
  else { r = x; b = 1; }
  const double v = 0.9;
  return {static_cast<uint8_t>(255 * v * r), static_cast<uint8_t>(255 * v * g),
          static_cast<uint8_t>(255 * v * b)};
}

Box2 view_of(const World& w) {
  Box2 b = w.bounds();
  const double m = 1.0;
  return {b.min_x - m, b.min_y - m, b.max_x + m, b.max_y + m};
}

// Returns whether any never-observable cell was drawn.
bool draw_map(Canvas& c, const OccupancyGrid& map, Box2 view, const std::vector<CellIndex>* never) {
  // Only the part of the grid inside the view.
  CellIndex lo = map.cell_of({view.min_x, view.min_y}), hi = map.cell_of({view.max_x, view.max_y});
  // At most about two raster cells per output pixel: a large map is
  // sampled, so the raster stays as small as the image.
  const double res = map.resolution();
  const int stride = std::max(1, static_cast<int>(std::floor(0.5 / (c.scale() * res))));
  const int w = (hi.x - lo.x) / stride + 1, h = (hi.y - lo.y) / stride + 1;
  std::vector<uint8_t> never_mask;
  if (never != nullptr && !never->empty()) {
    never_mask.assign(static_cast<size_t>(w) * h, 0);
    for (const CellIndex& n : *never) {
      if (n.x < lo.x || n.y > hi.y || (n.x - lo.x) % stride != 0 || (hi.y - n.y) % stride != 0) continue;
      const int col = (n.x - lo.x) / stride, row = (hi.y - n.y) / stride;
      if (col < w && row < h) never_mask[static_cast<size_t>(row) * w + col] = 1;
    }
  }
  bool drawn = false;
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int row = 0; row < h; ++row) {
    int gy = hi.y - row * stride;
    for (int x = 0; x < w; ++x) {
      CellState st = map.state({lo.x + x * stride, gy});
      Rgb v = st == CellState::kFree ? kFree : (st == CellState::kOccupied ? kOccupied : kUnknown);
      if (st == CellState::kUnknown && !never_mask.empty() && never_mask[static_cast<size_t>(row) * w + x]) {
        v = kNeverObservable;
        drawn = true;
      }
      uint8_t* p = &rgb[(static_cast<size_t>(row) * w + x) * 3];
      p[0] = v.r;
      p[1] = v.g;
      p[2] = v.b;
    }
  }
  const int top = hi.y, right = lo.x + (w - 1) * stride;
  c.raster(rgb, w, h, {lo.x * res, (top - (h - 1) * stride) * res, (right + stride) * res, (top + 1) * res});
  return drawn;
}

std::vector<Vec2> box_corners(const Box2& b) {
  return {{b.min_x, b.min_y}, {b.max_x, b.min_y}, {b.max_x, b.max_y}, {b.min_x, b.max_y}};
}

cv::Scalar bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }

}  // namespace

std::string run_title(const RunSummary& s) {
  char t[256];
  std::snprintf(t, sizeof t, "%s | %s | seed %llu | %.1f m | %.1f s | completion %.1f%% | %s", s.scene.c_str(),
                s.planner.c_str(), static_cast<unsigned long long>(s.seed), s.distance_m, s.sim_time_s,
                100.0 * s.completion, status_name(s.status));
  return t;
}

Image render_frame(const FrameContent& f, const RenderOptions& o) {
  const Box2 view = view_of(*f.world);
  // The image is capped in pixels (kMaxImagePixels, kMaxImageSide), so any
  // accepted world renders in bounded memory: a large scene gets fewer
  // pixels per metre, never a larger buffer.
  const double vw = view.max_x - view.min_x, vh = view.max_y - view.min_y;
  const double ppm = std::min({o.pixels_per_m, std::sqrt(kMaxImagePixels / (vw * vh)), kMaxImageSide / std::max(vw, vh)});
  const int w = std::max(1, static_cast<int>(std::ceil(vw * ppm)));
  const int h = std::max(1, static_cast<int>(std::ceil(vh * ppm)));
  Canvas c(w, h, view, o.supersample);
  c.clear(kUnknown);
  const bool never_drawn = f.map != nullptr && draw_map(c, *f.map, view, f.never_observable);
  // Thin enough that a mapped wall stays black between its two outlines.
  for (const Primitive& p : f.world->primitives) {
    if (p.type == PrimitiveType::kCylinder) {
      c.circle(p.center, p.radius, kOutline, 0.6);
    } else {
      c.polyline(p.outline(), kOutline, 0.6, true);
    }
  }
  const PlannerDebug* d = f.debug;
  if (d != nullptr) {
    for (size_t r = 0; r < d->regions.size(); ++r) {
      const RegionState st = r < d->region_states.size() ? d->region_states[r] : RegionState::kFiltered;
      std::vector<Vec2> q = box_corners(d->regions[r]);
      if (st == RegionState::kRemaining) c.fill(q, kRemaining, 0.18);
      if (st == RegionState::kVisiting) c.fill(q, kCurrent, 0.25);
      c.polyline(q, st == RegionState::kVisiting ? kCurrent : (st == RegionState::kRemaining ? kRemaining : kOutline),
                 st != RegionState::kFiltered ? 1.5 : 0.6, true);
    }
  }
  if (f.has_robot) {
    for (const Vec2& p : f.lidar_points) c.dot(p, 1.2, kLidar);
  }
  if (f.trajectory != nullptr && !f.trajectory->empty()) {
    const auto& tr = *f.trajectory;
    std::vector<Vec2> pts;
    std::vector<Rgb> cols;
    const double total = tr.back().t > 0 ? tr.back().t : 1.0;
    for (const TrajectoryRow& r : tr) {
      pts.push_back({r.x, r.y});
      cols.push_back(rainbow(f.has_robot ? r.t / std::max(total, 1.0) : r.t / total));
    }
    c.polyline(pts, cols, 2.5);
    c.dot(pts.front(), 5.0, cols.front());
    if (!f.has_robot) c.dot(pts.back(), 5.0, rainbow(1.0));
  }
  if (d != nullptr) {
    for (size_t i = 0; i < d->frontiers.size(); ++i) c.dot(d->frontiers[i], 3.0, frontier_colour(*d, i));
    if (d->has_target) c.dot(d->target, 5.0, kTarget);
  }
  if (f.has_robot) {
    c.dot(f.robot.position(), f.robot_radius_m * c.scale(), kRobot);
    Vec2 nose{f.robot.x + 0.6 * std::cos(f.robot.yaw), f.robot.y + 0.6 * std::sin(f.robot.yaw)};
    c.polyline({f.robot.position(), nose}, kOccupied, 2.0);
  }
  // Scale bar: 5 m, bottom left.
  Vec2 bar0{view.min_x + 0.5, view.min_y + 0.4};
  c.polyline({bar0, {bar0.x + 5.0, bar0.y}}, kOccupied, 2.0);
  Image map_img = c.finish();

  // Text (title, legend, scale label) with OpenCV on top of the pixels.
  cv::Mat rgb(map_img.height, map_img.width, CV_8UC3, map_img.rgb.data());
  // A narrow map gets its legend in a strip on its right, where it hides
  // nothing; a wide one carries it in its top-right corner.
  const int lw = 130;
  const bool side_legend = map_img.width < 5 * lw;
  cv::Mat out(map_img.height + kTitleHeight, map_img.width + (side_legend ? lw + 12 : 0), CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::cvtColor(rgb, out(cv::Rect(0, kTitleHeight, map_img.width, map_img.height)), cv::COLOR_RGB2BGR);
  // The title shrinks to fit narrow scenes.
  double font = 0.5;
  int baseline = 0;
  while (font > 0.25 && cv::getTextSize(f.title, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).width > out.cols - 16) {
    font -= 0.05;
  }
  cv::putText(out, f.title, cv::Point(8, 19), cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  Vec2 label = c.to_pixel({bar0.x + 5.2, bar0.y});
  cv::putText(out, "5 m", cv::Point(static_cast<int>(label.x), static_cast<int>(label.y) + kTitleHeight + 5),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  struct Entry {
    const char* text;
    Rgb colour;
  };
  std::vector<Entry> legend = {{"trajectory start", rainbow(0.0)}, {"trajectory end", rainbow(1.0)}};
  if (never_drawn) legend.push_back({"never observable", kNeverObservable});
  if (d != nullptr && !d->frontiers.empty()) {
    if (d->kind_names.empty()) {
      legend.push_back({"frontier", kFrontier});
    } else {
      for (size_t k = 0; k < d->kind_names.size(); ++k) {
        bool shown = std::find(d->frontier_kinds.begin(), d->frontier_kinds.end(), static_cast<int>(k)) !=
                     d->frontier_kinds.end();
        if (shown) legend.push_back({d->kind_names[k].c_str(), kKindColours[std::min<int>(k, kKindCount - 1)]});
      }
    }
  }
  if (d != nullptr && d->has_target) legend.push_back({"target", kTarget});
  if (d != nullptr && std::any_of(d->region_states.begin(), d->region_states.end(), [](RegionState st) { return st != RegionState::kFiltered; })) {
    legend.push_back({"subregion left", kRemaining});
    legend.push_back({"subregion now", kCurrent});
  }
  const int lh = 16 * static_cast<int>(legend.size()) + 6;
  cv::Rect box(out.cols - lw - 6, kTitleHeight + 6, lw, lh);
  const bool legend_fits = box.x >= 0 && box.y + box.height <= out.rows;
  if (!legend_fits) legend.clear();  // a scene too small for one
  cv::Mat roi = legend_fits ? out(box) : cv::Mat();
  if (legend_fits) {
    cv::addWeighted(roi, 0.25, cv::Mat(roi.size(), roi.type(), cv::Scalar(255, 255, 255)), 0.75, 0, roi);
    cv::rectangle(out, box, cv::Scalar(120, 120, 120), 1);
  }
  for (size_t i = 0; i < legend.size(); ++i) {
    int y = box.y + 14 + 16 * static_cast<int>(i);
    cv::circle(out, cv::Point(box.x + 10, y - 4), 5, bgr(legend[i].colour), -1, cv::LINE_AA);
    cv::putText(out, legend[i].text, cv::Point(box.x + 22, y), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  Image result;
  result.width = out.cols;
  result.height = out.rows;
  result.rgb.resize(static_cast<size_t>(out.cols) * out.rows * 3);
  cv::Mat back(out.rows, out.cols, CV_8UC3, result.rgb.data());
  cv::cvtColor(out, back, cv::COLOR_BGR2RGB);
  return result;
}

FrameContent cycle_frame(const World& world, const CycleView& v, const std::string& title) {
  FrameContent f;
  f.world = &world;
  f.map = v.map;
  f.trajectory = v.trajectory;
  f.debug = v.debug;
  f.has_robot = true;
  f.robot = v.pose;
  f.title = title;
  if (v.scan != nullptr) {
    const Scan& s = *v.scan;
    for (int k = 0; k < s.columns(); ++k) {
      float r = s.band_range_m[k];
      if (r == Scan::kNoReturn) continue;
      double a = s.pose.yaw + s.azimuth_rad[k];
      f.lidar_points.push_back({s.pose.x + r * std::cos(a), s.pose.y + r * std::sin(a)});
    }
  }
  return f;
}

void render_map_png(const RunResult& r, const World& world, const std::string& path, const RenderOptions& o) {
  FrameContent f;
  f.world = &world;
  f.map = &r.map;
  f.trajectory = &r.trajectory;
  f.debug = &r.last_debug;
  f.never_observable = &r.never_observable;
  f.title = run_title(r.summary);
  write_png(render_frame(f, o), path);
}

void write_png(const Image& img, const std::string& path) {
  // stb_image_write encodes into memory; the file is written atomically.
  std::string png;
  png.reserve(static_cast<size_t>(img.width) * img.height / 4);
  // No row filter, at stb's level 2: the maps are flat colour, which the
  // filters stb tries row by row (all five, keeping the best guess) only
  // perturb. On indoor 2's 995 x 1093 map: 72 ms and 143 kB against 208 ms
  // and 150 kB with stb's defaults (adaptive filter, level 8).
  stbi_write_force_png_filter = 0;
  stbi_write_png_compression_level = 2;
  auto append = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  if (img.width <= 0 || img.height <= 0 ||
      !stbi_write_png_to_func(append, &png, img.width, img.height, 3, img.rgb.data(), img.width * 3)) {
    throw OutputError(path + ": cannot encode the PNG");
  }
  write_file_atomic(path, png);
}

}  // namespace hphs
