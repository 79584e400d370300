// An off-screen drawing surface in world coordinates, drawn in memory with
// OpenCV's anti-aliased primitives (no display, no GPU, no GL). This header and
// canvas.cc are the only places that know how pixels are made; nothing
// here exposes an OpenCV type.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/core/geometry.h"

namespace hphs {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

// 8-bit RGB pixels, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
  Rgb at(int x, int y) const {
    size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

class Canvas {
 public:
  // width x height output pixels showing the world rectangle `view`.
  // Drawing happens at `supersample` times the size and is averaged down,
  // which smooths lines and discs further. Throws std::runtime_error for an
  // image without pixels.
  Canvas(int width, int height, Box2 view, int supersample = 2);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void clear(Rgb colour);
  // An RGB raster (top row first) stretched over `extent`, nearest-neighbour.
  void raster(const std::vector<uint8_t>& rgb, int width, int height, Box2 extent);
  // A line through the points with a colour per point (blended between),
  // width in output pixels.
  void polyline(const std::vector<Vec2>& points, const std::vector<Rgb>& colours, double width_px,
                bool closed = false);
  void polyline(const std::vector<Vec2>& points, Rgb colour, double width_px, bool closed = false);
  // A filled convex polygon, alpha in [0, 1].
  void fill(const std::vector<Vec2>& convex, Rgb colour, double alpha = 1.0);
  // A filled disc of a radius in output pixels (markers) or metres.
  void dot(Vec2 centre, double radius_px, Rgb colour);
  void circle(Vec2 centre, double radius_m, Rgb colour, double width_px);

  // Pixels per metre of the output image.
  double scale() const { return scale_; }
  // Output pixel of a world point (x right, y down).
  Vec2 to_pixel(Vec2 p) const;
  Image finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_, ss_;
  Box2 view_;
  double scale_;
};

}  // namespace hphs
