#include "app/video.h"

#include <dlfcn.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "app/output_dir.h"
#include "app/render/map_render.h"
#include "app/video_module.h"
#include "sim/core/file_io.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

const VideoModuleApi& video_module() {
  static const VideoModuleApi* api = [] {
    std::vector<std::string> tried;
    if (const char* env = std::getenv("HPHS_VIDEO_MODULE")) tried.push_back(env);
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) tried.push_back((exe.parent_path() / "libhphs_video.so").string());
#ifdef HPHS_INSTALLED_VIDEO_MODULE
    if (!ec) tried.push_back((exe.parent_path() / HPHS_INSTALLED_VIDEO_MODULE).lexically_normal().string());  // cmake --install
#endif
#ifdef HPHS_VIDEO_MODULE_PATH
    tried.push_back(HPHS_VIDEO_MODULE_PATH);  // the build tree's, for the tests
#endif
    std::string where;
    for (const std::string& p : tried) {
      where += (where.empty() ? "" : ", ") + p;
      void* lib = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (lib == nullptr) continue;
      auto entry = reinterpret_cast<const VideoModuleApi* (*)()>(dlsym(lib, kVideoModuleEntry));
      if (entry != nullptr && entry()->version == kVideoModuleVersion) return entry();
    }
    throw std::runtime_error("--video: cannot load the video module libhphs_video.so (looked in " + where + ")");
  }();
  return *api;
}

struct VideoRecorder::Impl {
  void* encoder = nullptr;
  std::string path, tmp;
  bool done = false;
  double fps;
  RenderOptions render{12.0, 2};
  int width = 0, height = 0;
  void close() {
    if (encoder != nullptr) video_module().close(encoder);
    encoder = nullptr;
  }
  // Gives the unfinished film up: nothing stays under any name.
  void abandon() {
    close();
    std::error_code ec;
    fs::remove(tmp, ec);
    done = true;
  }
};

VideoRecorder::VideoRecorder(const std::string& path, const World& world, const std::string& label,
                             int every_cycles, double fps, bool overwrite)
    : impl_(std::make_unique<Impl>()), world_(world), label_(label), every_(every_cycles) {
  impl_->path = path;
  impl_->fps = fps;
  check_output_file("--video", path, overwrite);
  // Encoded under a temporary name with the same extension (the container
  // follows it) and moved into place by finish(), so a killed run never
  // leaves an unplayable file under the user's name.
  impl_->tmp = temp_name_beside(path, "partial", fs::path(path).extension().string());
  // Open before the run starts, so a bad path fails up front, not in the loop.
  FrameContent empty;
  empty.world = &world_;
  Image probe = render_frame(empty, impl_->render);
  // Encoders want even sizes.
  impl_->width = probe.width & ~1;
  impl_->height = probe.height & ~1;
  impl_->encoder = video_module().open(impl_->tmp.c_str(), fps, impl_->width, impl_->height);
  if (impl_->encoder == nullptr) {
    impl_->abandon();
    throw InputError("--video: " + path + ": cannot open the video for writing");
  }
}

VideoRecorder::~VideoRecorder() {
  if (!impl_->done) impl_->abandon();
}

void VideoRecorder::finish() {
  impl_->close();
  // The encoder reports no write errors: read the file back and count its
  // frames, so a full disk is an error rather than a truncated film.
  const long counted = video_module().count_frames(impl_->tmp.c_str());
  if (counted != frames_) {
    impl_->abandon();
    throw OutputError(impl_->path + ": cannot write the video (" + std::to_string(frames_) + " frames encoded, " +
                      std::to_string(counted) + " readable; is the disk full?)");
  }
  if (std::rename(impl_->tmp.c_str(), impl_->path.c_str()) != 0) {
    const int err = errno;
    impl_->abandon();
    errno = err;
    throw OutputError(os_error(impl_->path, "cannot move the video into place"));
  }
  impl_->done = true;
}

void VideoRecorder::on_cycle(const CycleView& v) {
  if (cycle_++ % every_ != 0) return;
  char title[200];
  std::snprintf(title, sizeof title, "%s | t %.1f s | %.1f m | completion %.1f%%", label_.c_str(), v.t, v.distance_m,
                100.0 * v.completion);
  FrameContent f = cycle_frame(world_, v, title);
  Image img = render_frame(f, impl_->render);
  if (img.width < impl_->width || img.height < impl_->height) throw std::runtime_error("--video: frame size changed");
  video_module().write_rgb(impl_->encoder, img.rgb.data(), img.width * 3);
  ++frames_;
}

}  // namespace hphs
