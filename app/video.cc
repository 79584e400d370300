#include "app/video.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include <filesystem>

#include "app/output_dir.h"
#include "app/render/map_render.h"
#include "sim/file_io.h"
#include "sim/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

struct VideoRecorder::Impl {
  cv::VideoWriter writer;
  std::string path, tmp;
  bool done = false;
  double fps;
  RenderOptions render{12.0, 2};
  cv::Size size;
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
  impl_->size = cv::Size(probe.width & ~1, probe.height & ~1);
  impl_->writer.open(impl_->tmp, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, impl_->size);
  if (!impl_->writer.isOpened()) {
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
    impl_->done = true;
    throw InputError("--video: " + path + ": cannot open the video for writing");
  }
}

VideoRecorder::~VideoRecorder() {
  if (impl_->done) return;
  impl_->writer.release();
  std::error_code ec;
  fs::remove(impl_->tmp, ec);
}

void VideoRecorder::finish() {
  impl_->writer.release();
  // The encoder reports no write errors: read the file back and count its
  // frames, so a full disk is an error rather than a truncated film.
  cv::VideoCapture check(impl_->tmp, cv::CAP_FFMPEG);
  const double counted = check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : -1.0;
  check.release();
  if (counted != static_cast<double>(frames_)) {
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
    impl_->done = true;
    throw OutputError(impl_->path + ": cannot write the video (" + std::to_string(frames_) + " frames encoded, " +
                      std::to_string(static_cast<long long>(counted)) + " readable; is the disk full?)");
  }
  if (std::rename(impl_->tmp.c_str(), impl_->path.c_str()) != 0) {
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
    impl_->done = true;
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
  // Encoders want even sizes.
  cv::Mat rgb(img.height, img.width, CV_8UC3, img.rgb.data());
  cv::Mat bgr;
  cv::cvtColor(rgb(cv::Rect(0, 0, impl_->size.width, impl_->size.height)), bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(bgr);
  ++frames_;
}

}  // namespace hphs
