#include "app/render/canvas.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cmath>
#include <mutex>
#include <cstdlib>
#include <stdexcept>

namespace hphs {

namespace {

// Contexts are kept in a process-wide pool and reused: creating one
// (llvmpipe's set-up) and its first draws (shader compilation) cost tens
// of milliseconds, which a video would pay on every frame. A context is
// current in one thread at a time; a Canvas takes one and gives it back.
struct ContextPool {
  std::mutex mutex;
  std::vector<OSMesaContext> idle;
  ~ContextPool() {
    for (OSMesaContext c : idle) OSMesaDestroyContext(c);
  }
};

ContextPool& pool() {
  static ContextPool p;
  return p;
}

OSMesaContext acquire_context() {
  {
    std::lock_guard<std::mutex> lock(pool().mutex);
    if (!pool().idle.empty()) {
      OSMesaContext c = pool().idle.back();
      pool().idle.pop_back();
      return c;
    }
  }
  // A map is small work for llvmpipe; its worker threads cost more to
  // start than they save (measured: 150 -> 120 ms for the maze's map.png).
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  return OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
}

void release_context(OSMesaContext c) {
  if (c == nullptr) return;
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  std::lock_guard<std::mutex> lock(pool().mutex);
  pool().idle.push_back(c);
}

}  // namespace

struct Canvas::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> buffer;  // RGBA, bottom row first
  GLuint texture = 0;
};

Canvas::Canvas(int width, int height, Box2 view, int supersample)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height), ss_(supersample), view_(view) {
  const int w = width_ * ss_, h = height_ * ss_;
  impl_->buffer.assign(static_cast<size_t>(w) * h * 4, 0);
  impl_->ctx = acquire_context();
  if (impl_->ctx == nullptr) throw std::runtime_error("OSMesa: cannot create a rendering context");
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
    release_context(impl_->ctx);
    throw std::runtime_error("OSMesa: cannot bind the pixel buffer");
  }
  scale_ = std::min(width_ / (view.max_x - view.min_x), height_ / (view.max_y - view.min_y));
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // World units, x right, y up, the view's lower-left at the origin of the
  // buffer: one world metre is scale_ * ss_ buffer pixels.
  glOrtho(view.min_x, view.min_x + w / (scale_ * ss_), view.max_y - h / (scale_ * ss_), view.max_y, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
}

Canvas::~Canvas() {
  if (impl_->texture) glDeleteTextures(1, &impl_->texture);
  glFinish();
  release_context(impl_->ctx);
}

void Canvas::clear(Rgb c) {
  glClearColor(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas::raster(const std::vector<uint8_t>& rgb, int w, int h, Box2 e) {
  if (impl_->texture == 0) glGenTextures(1, &impl_->texture);
  glBindTexture(GL_TEXTURE_2D, impl_->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  // Texture row 0 is the raster's top row.
  glBegin(GL_QUADS);
  glTexCoord2f(0, 1);
  glVertex2d(e.min_x, e.min_y);
  glTexCoord2f(1, 1);
  glVertex2d(e.max_x, e.min_y);
  glTexCoord2f(1, 0);
  glVertex2d(e.max_x, e.max_y);
  glTexCoord2f(0, 0);
  glVertex2d(e.min_x, e.max_y);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

void Canvas::polyline(const std::vector<Vec2>& pts, const std::vector<Rgb>& colours, double width_px,
                      bool closed) {
  if (pts.size() < 2) return;
  glEnable(GL_LINE_SMOOTH);
  glLineWidth(static_cast<float>(width_px * ss_));
  glBegin(closed ? GL_LINE_LOOP : GL_LINE_STRIP);
  for (size_t i = 0; i < pts.size(); ++i) {
    const Rgb& c = colours[std::min(i, colours.size() - 1)];
    glColor4ub(c.r, c.g, c.b, 255);
    glVertex2d(pts[i].x, pts[i].y);
  }
  glEnd();
  // Round joints, so a thick polyline has no notches at its bends.
  if (width_px * ss_ > 2.0) {
    glEnable(GL_POINT_SMOOTH);
    glPointSize(static_cast<float>(width_px * ss_));
    glBegin(GL_POINTS);
    for (size_t i = 0; i < pts.size(); ++i) {
      const Rgb& c = colours[std::min(i, colours.size() - 1)];
      glColor4ub(c.r, c.g, c.b, 255);
      glVertex2d(pts[i].x, pts[i].y);
    }
    glEnd();
  }
}

void Canvas::polyline(const std::vector<Vec2>& pts, Rgb colour, double width_px, bool closed) {
  polyline(pts, std::vector<Rgb>{colour}, width_px, closed);
}

void Canvas::fill(const std::vector<Vec2>& convex, Rgb c, double alpha) {
  glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(255 * alpha)));
  glBegin(GL_POLYGON);
  for (const Vec2& p : convex) glVertex2d(p.x, p.y);
  glEnd();
}

void Canvas::dot(Vec2 centre, double radius_px, Rgb c) {
  std::vector<Vec2> poly;
  const double r = radius_px / scale_;
  for (int k = 0; k < 32; ++k) {
    double a = 2 * kPi * k / 32;
    poly.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  fill(poly, c);
}

void Canvas::circle(Vec2 centre, double radius_m, Rgb c, double width_px) {
  std::vector<Vec2> poly;
  for (int k = 0; k < 48; ++k) {
    double a = 2 * kPi * k / 48;
    poly.push_back({centre.x + radius_m * std::cos(a), centre.y + radius_m * std::sin(a)});
  }
  polyline(poly, c, width_px, true);
}

Vec2 Canvas::to_pixel(Vec2 p) const {
  return {(p.x - view_.min_x) * scale_, (view_.max_y - p.y) * scale_};
}

Image Canvas::finish() {
  glFinish();
  const int w = width_ * ss_;
  Image out;
  out.width = width_;
  out.height = height_;
  out.rgb.assign(static_cast<size_t>(width_) * height_ * 3, 0);
  // Box filter over ss x ss buffer pixels; the buffer's row 0 is the bottom.
  const int n = ss_ * ss_;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < ss_; ++dy) {
        int by = (height_ - 1 - y) * ss_ + dy;
        const uint8_t* row = &impl_->buffer[(static_cast<size_t>(by) * w + x * ss_) * 4];
        for (int dx = 0; dx < ss_; ++dx) {
          for (int k = 0; k < 3; ++k) sum[k] += row[dx * 4 + k];
        }
      }
      uint8_t* o = &out.rgb[(static_cast<size_t>(y) * width_ + x) * 3];
      for (int k = 0; k < 3; ++k) o[k] = static_cast<uint8_t>((sum[k] + n / 2) / n);
    }
  }
  return out;
}

}  // namespace hphs
