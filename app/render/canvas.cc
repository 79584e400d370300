#include "app/render/canvas.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <dlfcn.h>

#include <cmath>
#include <mutex>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hphs {

namespace {

// OSMesa (with the LLVM it links) is loaded when the first picture is
// drawn, not when the program starts: a run that draws nothing, and
// `hphs-sim --help`, never map it. Every GL and OSMesa entry point this
// file calls is looked up once, here.
struct GlApi {
  decltype(&::OSMesaCreateContextExt) OSMesaCreateContextExt = nullptr;
  decltype(&::OSMesaDestroyContext) OSMesaDestroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) OSMesaMakeCurrent = nullptr;
  decltype(&::glBegin) glBegin = nullptr;
  decltype(&::glBindTexture) glBindTexture = nullptr;
  decltype(&::glBlendFunc) glBlendFunc = nullptr;
  decltype(&::glClear) glClear = nullptr;
  decltype(&::glClearColor) glClearColor = nullptr;
  decltype(&::glColor4f) glColor4f = nullptr;
  decltype(&::glColor4ub) glColor4ub = nullptr;
  decltype(&::glDeleteTextures) glDeleteTextures = nullptr;
  decltype(&::glDisable) glDisable = nullptr;
  decltype(&::glEnable) glEnable = nullptr;
  decltype(&::glEnd) glEnd = nullptr;
  decltype(&::glFinish) glFinish = nullptr;
  decltype(&::glGenTextures) glGenTextures = nullptr;
  decltype(&::glLineWidth) glLineWidth = nullptr;
  decltype(&::glLoadIdentity) glLoadIdentity = nullptr;
  decltype(&::glMatrixMode) glMatrixMode = nullptr;
  decltype(&::glOrtho) glOrtho = nullptr;
  decltype(&::glPixelStorei) glPixelStorei = nullptr;
  decltype(&::glPointSize) glPointSize = nullptr;
  decltype(&::glTexCoord2f) glTexCoord2f = nullptr;
  decltype(&::glTexImage2D) glTexImage2D = nullptr;
  decltype(&::glTexParameteri) glTexParameteri = nullptr;
  decltype(&::glVertex2d) glVertex2d = nullptr;
  decltype(&::glViewport) glViewport = nullptr;
};

const GlApi& api() {
  static const GlApi loaded = [] {
    GlApi a;
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) throw std::runtime_error(std::string("OSMesa: cannot load libOSMesa: ") + dlerror());
    bool ok = true;
    a.OSMesaCreateContextExt = reinterpret_cast<decltype(&::OSMesaCreateContextExt)>(dlsym(lib, "OSMesaCreateContextExt"));
    ok = ok && a.OSMesaCreateContextExt != nullptr;
    a.OSMesaDestroyContext = reinterpret_cast<decltype(&::OSMesaDestroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
    ok = ok && a.OSMesaDestroyContext != nullptr;
    a.OSMesaMakeCurrent = reinterpret_cast<decltype(&::OSMesaMakeCurrent)>(dlsym(lib, "OSMesaMakeCurrent"));
    ok = ok && a.OSMesaMakeCurrent != nullptr;
    a.glBegin = reinterpret_cast<decltype(&::glBegin)>(dlsym(lib, "glBegin"));
    ok = ok && a.glBegin != nullptr;
    a.glBindTexture = reinterpret_cast<decltype(&::glBindTexture)>(dlsym(lib, "glBindTexture"));
    ok = ok && a.glBindTexture != nullptr;
    a.glBlendFunc = reinterpret_cast<decltype(&::glBlendFunc)>(dlsym(lib, "glBlendFunc"));
    ok = ok && a.glBlendFunc != nullptr;
    a.glClear = reinterpret_cast<decltype(&::glClear)>(dlsym(lib, "glClear"));
    ok = ok && a.glClear != nullptr;
    a.glClearColor = reinterpret_cast<decltype(&::glClearColor)>(dlsym(lib, "glClearColor"));
    ok = ok && a.glClearColor != nullptr;
    a.glColor4f = reinterpret_cast<decltype(&::glColor4f)>(dlsym(lib, "glColor4f"));
    ok = ok && a.glColor4f != nullptr;
    a.glColor4ub = reinterpret_cast<decltype(&::glColor4ub)>(dlsym(lib, "glColor4ub"));
    ok = ok && a.glColor4ub != nullptr;
    a.glDeleteTextures = reinterpret_cast<decltype(&::glDeleteTextures)>(dlsym(lib, "glDeleteTextures"));
    ok = ok && a.glDeleteTextures != nullptr;
    a.glDisable = reinterpret_cast<decltype(&::glDisable)>(dlsym(lib, "glDisable"));
    ok = ok && a.glDisable != nullptr;
    a.glEnable = reinterpret_cast<decltype(&::glEnable)>(dlsym(lib, "glEnable"));
    ok = ok && a.glEnable != nullptr;
    a.glEnd = reinterpret_cast<decltype(&::glEnd)>(dlsym(lib, "glEnd"));
    ok = ok && a.glEnd != nullptr;
    a.glFinish = reinterpret_cast<decltype(&::glFinish)>(dlsym(lib, "glFinish"));
    ok = ok && a.glFinish != nullptr;
    a.glGenTextures = reinterpret_cast<decltype(&::glGenTextures)>(dlsym(lib, "glGenTextures"));
    ok = ok && a.glGenTextures != nullptr;
    a.glLineWidth = reinterpret_cast<decltype(&::glLineWidth)>(dlsym(lib, "glLineWidth"));
    ok = ok && a.glLineWidth != nullptr;
    a.glLoadIdentity = reinterpret_cast<decltype(&::glLoadIdentity)>(dlsym(lib, "glLoadIdentity"));
    ok = ok && a.glLoadIdentity != nullptr;
    a.glMatrixMode = reinterpret_cast<decltype(&::glMatrixMode)>(dlsym(lib, "glMatrixMode"));
    ok = ok && a.glMatrixMode != nullptr;
    a.glOrtho = reinterpret_cast<decltype(&::glOrtho)>(dlsym(lib, "glOrtho"));
    ok = ok && a.glOrtho != nullptr;
    a.glPixelStorei = reinterpret_cast<decltype(&::glPixelStorei)>(dlsym(lib, "glPixelStorei"));
    ok = ok && a.glPixelStorei != nullptr;
    a.glPointSize = reinterpret_cast<decltype(&::glPointSize)>(dlsym(lib, "glPointSize"));
    ok = ok && a.glPointSize != nullptr;
    a.glTexCoord2f = reinterpret_cast<decltype(&::glTexCoord2f)>(dlsym(lib, "glTexCoord2f"));
    ok = ok && a.glTexCoord2f != nullptr;
    a.glTexImage2D = reinterpret_cast<decltype(&::glTexImage2D)>(dlsym(lib, "glTexImage2D"));
    ok = ok && a.glTexImage2D != nullptr;
    a.glTexParameteri = reinterpret_cast<decltype(&::glTexParameteri)>(dlsym(lib, "glTexParameteri"));
    ok = ok && a.glTexParameteri != nullptr;
    a.glVertex2d = reinterpret_cast<decltype(&::glVertex2d)>(dlsym(lib, "glVertex2d"));
    ok = ok && a.glVertex2d != nullptr;
    a.glViewport = reinterpret_cast<decltype(&::glViewport)>(dlsym(lib, "glViewport"));
    ok = ok && a.glViewport != nullptr;
    if (!ok) throw std::runtime_error("OSMesa: libOSMesa lacks an entry point this program needs");
    return a;
  }();
  return loaded;
}

// Contexts are kept in a process-wide pool and reused: creating one
// (llvmpipe's set-up) and its first draws (shader compilation) cost tens
// of milliseconds, which a video would pay on every frame. A context is
// current in one thread at a time; a Canvas takes one and gives it back.
struct ContextPool {
  std::mutex mutex;
  std::vector<OSMesaContext> idle;
  ~ContextPool() {
    for (OSMesaContext c : idle) api().OSMesaDestroyContext(c);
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
  return api().OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
}

void release_context(OSMesaContext c) {
  if (c == nullptr) return;
  api().OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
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
  if (!api().OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
    release_context(impl_->ctx);
    throw std::runtime_error("OSMesa: cannot bind the pixel buffer");
  }
  scale_ = std::min(width_ / (view.max_x - view.min_x), height_ / (view.max_y - view.min_y));
  api().glViewport(0, 0, w, h);
  api().glMatrixMode(GL_PROJECTION);
  api().glLoadIdentity();
  // World units, x right, y up, the view's lower-left at the origin of the
  // buffer: one world metre is scale_ * ss_ buffer pixels.
  api().glOrtho(view.min_x, view.min_x + w / (scale_ * ss_), view.max_y - h / (scale_ * ss_), view.max_y, -1, 1);
  api().glMatrixMode(GL_MODELVIEW);
  api().glLoadIdentity();
  api().glEnable(GL_BLEND);
  api().glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  api().glDisable(GL_DEPTH_TEST);
}

Canvas::~Canvas() {
  if (impl_->texture) api().glDeleteTextures(1, &impl_->texture);
  api().glFinish();
  release_context(impl_->ctx);
}

void Canvas::clear(Rgb c) {
  api().glClearColor(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f);
  api().glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas::raster(const std::vector<uint8_t>& rgb, int w, int h, Box2 e) {
  if (impl_->texture == 0) api().glGenTextures(1, &impl_->texture);
  api().glBindTexture(GL_TEXTURE_2D, impl_->texture);
  api().glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  api().glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  api().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  api().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  api().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  api().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  api().glEnable(GL_TEXTURE_2D);
  api().glColor4f(1, 1, 1, 1);
  // Texture row 0 is the raster's top row.
  api().glBegin(GL_QUADS);
  api().glTexCoord2f(0, 1);
  api().glVertex2d(e.min_x, e.min_y);
  api().glTexCoord2f(1, 1);
  api().glVertex2d(e.max_x, e.min_y);
  api().glTexCoord2f(1, 0);
  api().glVertex2d(e.max_x, e.max_y);
  api().glTexCoord2f(0, 0);
  api().glVertex2d(e.min_x, e.max_y);
  api().glEnd();
  api().glDisable(GL_TEXTURE_2D);
}

void Canvas::polyline(const std::vector<Vec2>& pts, const std::vector<Rgb>& colours, double width_px,
                      bool closed) {
  if (pts.size() < 2) return;
  api().glEnable(GL_LINE_SMOOTH);
  api().glLineWidth(static_cast<float>(width_px * ss_));
  api().glBegin(closed ? GL_LINE_LOOP : GL_LINE_STRIP);
  for (size_t i = 0; i < pts.size(); ++i) {
    const Rgb& c = colours[std::min(i, colours.size() - 1)];
    api().glColor4ub(c.r, c.g, c.b, 255);
    api().glVertex2d(pts[i].x, pts[i].y);
  }
  api().glEnd();
  // Round joints, so a thick polyline has no notches at its bends.
  if (width_px * ss_ > 2.0) {
    api().glEnable(GL_POINT_SMOOTH);
    api().glPointSize(static_cast<float>(width_px * ss_));
    api().glBegin(GL_POINTS);
    for (size_t i = 0; i < pts.size(); ++i) {
      const Rgb& c = colours[std::min(i, colours.size() - 1)];
      api().glColor4ub(c.r, c.g, c.b, 255);
      api().glVertex2d(pts[i].x, pts[i].y);
    }
    api().glEnd();
  }
}

void Canvas::polyline(const std::vector<Vec2>& pts, Rgb colour, double width_px, bool closed) {
  polyline(pts, std::vector<Rgb>{colour}, width_px, closed);
}

void Canvas::fill(const std::vector<Vec2>& convex, Rgb c, double alpha) {
  api().glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(255 * alpha)));
  api().glBegin(GL_POLYGON);
  for (const Vec2& p : convex) api().glVertex2d(p.x, p.y);
  api().glEnd();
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
  api().glFinish();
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
