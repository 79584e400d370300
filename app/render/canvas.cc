#include "app/render/canvas.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace hphs {

namespace {

// Sub-pixel bits of the coordinates handed to OpenCV's drawing functions:
// 1/16 of a buffer pixel, so a line or a dot lands where the world point
// is, not on the nearest pixel.
constexpr int kShift = 4;
constexpr double kOne = 1 << kShift;

cv::Scalar colour_of(Rgb c) { return cv::Scalar(c.r, c.g, c.b); }

}  // namespace

// The drawing buffer: RGB, top row first, `supersample` times the output's
// size. Everything is drawn with OpenCV's anti-aliased primitives and the
// buffer is box-filtered down in finish().
struct Canvas::Impl {
  cv::Mat buffer;
  // A buffer pixel's fixed-point coordinates of a world point.
  cv::Point point(Vec2 p, const Box2& view, double buffer_scale) const {
    // OpenCV's pixel centres are at integer coordinates; the world's
    // view.min_x is the left edge of pixel 0, half a pixel left of its centre.
    const double x = (p.x - view.min_x) * buffer_scale - 0.5, y = (view.max_y - p.y) * buffer_scale - 0.5;
    return {static_cast<int>(std::lround(x * kOne)), static_cast<int>(std::lround(y * kOne))};
  }
};

Canvas::Canvas(int width, int height, Box2 view, int supersample)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height), ss_(std::max(1, supersample)), view_(view) {
  if (width_ <= 0 || height_ <= 0) throw std::runtime_error("canvas: the image has no pixels");
  impl_->buffer.create(height_ * ss_, width_ * ss_, CV_8UC3);
  impl_->buffer.setTo(cv::Scalar(0, 0, 0));
  scale_ = std::min(width_ / (view.max_x - view.min_x), height_ / (view.max_y - view.min_y));
}

Canvas::~Canvas() = default;

void Canvas::clear(Rgb c) { impl_->buffer.setTo(colour_of(c)); }

void Canvas::raster(const std::vector<uint8_t>& rgb, int w, int h, Box2 e) {
  if (w <= 0 || h <= 0 || rgb.size() < static_cast<size_t>(w) * h * 3) return;
  cv::Mat& buf = impl_->buffer;
  const double s = scale_ * ss_;
  // The buffer pixels whose centres lie inside the extent, each showing the
  // raster cell under its centre (nearest neighbour).
  const double left = (e.min_x - view_.min_x) * s, right = (e.max_x - view_.min_x) * s;
  const double top = (view_.max_y - e.max_y) * s, bottom = (view_.max_y - e.min_y) * s;
  const int x0 = std::max(0, static_cast<int>(std::ceil(left - 0.5)));
  const int x1 = std::min(buf.cols, static_cast<int>(std::ceil(right - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(top - 0.5)));
  const int y1 = std::min(buf.rows, static_cast<int>(std::ceil(bottom - 0.5)));
  if (x0 >= x1 || y0 >= y1) return;
  std::vector<int> column(static_cast<size_t>(x1 - x0));
  for (int x = x0; x < x1; ++x) {
    const int c = static_cast<int>(std::floor((x + 0.5 - left) / (right - left) * w));
    column[static_cast<size_t>(x - x0)] = 3 * std::clamp(c, 0, w - 1);
  }
  for (int y = y0; y < y1; ++y) {
    const int r = std::clamp(static_cast<int>(std::floor((y + 0.5 - top) / (bottom - top) * h)), 0, h - 1);
    const uint8_t* src = &rgb[static_cast<size_t>(r) * w * 3];
    uint8_t* dst = buf.ptr<uint8_t>(y) + 3 * x0;
    for (int c : column) {
      dst[0] = src[c];
      dst[1] = src[c + 1];
      dst[2] = src[c + 2];
      dst += 3;
    }
  }
}

void Canvas::polyline(const std::vector<Vec2>& pts, const std::vector<Rgb>& colours, double width_px,
                      bool closed) {
  if (pts.size() < 2 || colours.empty()) return;
  const double s = scale_ * ss_;
  const int thickness = std::max(1, static_cast<int>(std::lround(width_px * ss_)));
  // One segment at a time in the colour of its first point: a trajectory's
  // samples are a few buffer pixels apart, so its colour still runs
  // smoothly. OpenCV's thick lines have round ends, so the bends have no
  // notches.
  const size_t n = pts.size(), segments = closed ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) {
    const Rgb& c = colours[std::min(i, colours.size() - 1)];
    cv::line(impl_->buffer, impl_->point(pts[i], view_, s), impl_->point(pts[(i + 1) % n], view_, s), colour_of(c),
             thickness, cv::LINE_AA, kShift);
  }
}

void Canvas::polyline(const std::vector<Vec2>& pts, Rgb colour, double width_px, bool closed) {
  polyline(pts, std::vector<Rgb>{colour}, width_px, closed);
}

void Canvas::fill(const std::vector<Vec2>& convex, Rgb c, double alpha) {
  if (convex.size() < 3) return;
  const double s = scale_ * ss_;
  std::vector<cv::Point> poly;
  poly.reserve(convex.size());
  for (const Vec2& p : convex) poly.push_back(impl_->point(p, view_, s));
  cv::Mat& buf = impl_->buffer;
  if (alpha >= 1.0) {
    cv::fillConvexPoly(buf, poly, colour_of(c), cv::LINE_AA, kShift);
    return;
  }
  // Translucent: the polygon drawn opaque on a copy of the pixels it
  // covers, then blended in (the pixels outside it blend with themselves).
  cv::Rect box = cv::boundingRect(poly);
  box = cv::Rect(static_cast<int>(std::floor(box.x / kOne)) - 1, static_cast<int>(std::floor(box.y / kOne)) - 1,
                 static_cast<int>(std::ceil(box.width / kOne)) + 3, static_cast<int>(std::ceil(box.height / kOne)) + 3) &
        cv::Rect(0, 0, buf.cols, buf.rows);
  if (box.empty()) return;
  cv::Mat roi = buf(box);
  cv::Mat layer = roi.clone();
  for (cv::Point& p : poly) p -= cv::Point(box.x * (1 << kShift), box.y * (1 << kShift));
  cv::fillConvexPoly(layer, poly, colour_of(c), cv::LINE_AA, kShift);
  cv::addWeighted(layer, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void Canvas::dot(Vec2 centre, double radius_px, Rgb c) {
  const int r = std::max(1, static_cast<int>(std::lround(radius_px * ss_ * kOne)));
  cv::circle(impl_->buffer, impl_->point(centre, view_, scale_ * ss_), r, colour_of(c), cv::FILLED, cv::LINE_AA,
             kShift);
}

void Canvas::circle(Vec2 centre, double radius_m, Rgb c, double width_px) {
  const double s = scale_ * ss_;
  const int r = std::max(1, static_cast<int>(std::lround(radius_m * s * kOne)));
  const int thickness = std::max(1, static_cast<int>(std::lround(width_px * ss_)));
  cv::circle(impl_->buffer, impl_->point(centre, view_, s), r, colour_of(c), thickness, cv::LINE_AA, kShift);
}

Vec2 Canvas::to_pixel(Vec2 p) const {
  return {(p.x - view_.min_x) * scale_, (view_.max_y - p.y) * scale_};
}

Image Canvas::finish() {
  Image out;
  out.width = width_;
  out.height = height_;
  out.rgb.assign(static_cast<size_t>(width_) * height_ * 3, 0);
  cv::Mat small(height_, width_, CV_8UC3, out.rgb.data());
  if (ss_ == 1) {
    impl_->buffer.copyTo(small);
  } else {
    // An integer factor: INTER_AREA is the mean of each ss x ss block.
    cv::resize(impl_->buffer, small, small.size(), 0, 0, cv::INTER_AREA);
  }
  return out;
}

}  // namespace hphs
