#include "app/render_map.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace hphs {

namespace {

// Hue runs from red (0 deg) through the rainbow to purple (280 deg).
cv::Scalar trajectory_colour(double s) {
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<int>(140 * s), 255, 230));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

}  // namespace

void render_map_png(const RunResult& r, const World& world, const std::string& path, double ppm) {
  Box2 b = world.bounds();
  const double margin = 1.0;
  const double x0 = b.min_x - margin, y1 = b.max_y + margin;
  const int title_h = 28;
  const int w = static_cast<int>(std::ceil((b.max_x - b.min_x + 2 * margin) * ppm));
  const int h = static_cast<int>(std::ceil((b.max_y - b.min_y + 2 * margin) * ppm));
  cv::Mat img(h + title_h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat canvas = img(cv::Rect(0, title_h, w, h));
  const OccupancyGrid& map = r.map;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      Vec2 p{x0 + (u + 0.5) / ppm, y1 - (v + 0.5) / ppm};
      CellState st = map.state(map.cell_of(p));
      uchar g = st == CellState::kFree ? 255 : (st == CellState::kOccupied ? 0 : 190);
      canvas.at<cv::Vec3b>(v, u) = cv::Vec3b(g, g, g);
    }
  }
  auto px = [&](Vec2 p) {
    return cv::Point2d((p.x - x0) * ppm, (y1 - p.y) * ppm);
  };
  const int shift = 4;  // sub-pixel coordinates for anti-aliased drawing
  auto fixed = [&](cv::Point2d q) {
    return cv::Point(static_cast<int>(std::lround(q.x * (1 << shift))),
                     static_cast<int>(std::lround(q.y * (1 << shift))));
  };
  // The true scene, faintly.
  cv::Scalar outline(235, 200, 160);
  for (const Primitive& p : world.primitives) {
    if (p.type == PrimitiveType::kCylinder) {
      cv::circle(canvas, fixed(px(p.center)), static_cast<int>(p.radius * ppm * (1 << shift)), outline,
                 1, cv::LINE_AA, shift);
      continue;
    }
    std::vector<cv::Point> pts;
    for (Vec2 v : p.outline()) pts.push_back(fixed(px(v)));
    cv::polylines(canvas, pts, true, outline, 1, cv::LINE_AA, shift);
  }
  const auto& tr = r.trajectory;
  for (size_t i = 1; i < tr.size(); ++i) {
    double s = static_cast<double>(i) / tr.size();
    cv::line(canvas, fixed(px({tr[i - 1].x, tr[i - 1].y})), fixed(px({tr[i].x, tr[i].y})),
             trajectory_colour(s), 2, cv::LINE_AA, shift);
  }
  if (!tr.empty()) {
    cv::circle(canvas, fixed(px({tr.front().x, tr.front().y})), 5 << shift, trajectory_colour(0.0), -1,
               cv::LINE_AA, shift);
    cv::circle(canvas, fixed(px({tr.back().x, tr.back().y})), 5 << shift, trajectory_colour(1.0), -1,
               cv::LINE_AA, shift);
  }
  // Scale bar: 5 m.
  cv::Point2d bar0(10, h - 12);
  cv::line(canvas, bar0, bar0 + cv::Point2d(5 * ppm, 0), cv::Scalar(0, 0, 0), 2);
  cv::putText(canvas, "5 m", bar0 + cv::Point2d(5 * ppm + 6, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const RunSummary& s = r.summary;
  char title[256];
  std::snprintf(title, sizeof title, "%s | %s | seed %llu | %.1f m | %.1f s | completion %.1f%% | %s",
                s.scene.c_str(), s.planner.c_str(), static_cast<unsigned long long>(s.seed),
                s.distance_m, s.sim_time_s, 100.0 * s.completion, s.status.c_str());
  cv::putText(img, title, cv::Point(8, 19), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace hphs
