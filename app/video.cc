#include "app/video.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "app/render/map_render.h"
#include "sim/yaml_reader.h"

namespace hphs {

struct VideoRecorder::Impl {
  cv::VideoWriter writer;
  std::string path;
  double fps;
  RenderOptions render{12.0, 2};
  cv::Size size;
};

VideoRecorder::VideoRecorder(const std::string& path, const World& world, const std::string& label,
                             int every_cycles, double fps)
    : impl_(std::make_unique<Impl>()), world_(world), label_(label), every_(every_cycles) {
  impl_->path = path;
  impl_->fps = fps;
  // Open before the run starts, so a bad path fails up front, not in the loop.
  FrameContent empty;
  empty.world = &world_;
  Image probe = render_frame(empty, impl_->render);
  impl_->size = cv::Size(probe.width & ~1, probe.height & ~1);
  impl_->writer.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, impl_->size);
  if (!impl_->writer.isOpened()) throw InputError("--video: " + path + ": cannot open the video for writing");
}

VideoRecorder::~VideoRecorder() = default;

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
