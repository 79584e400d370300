// libhphs_video.so: OpenCV's videoio behind the table of app/video_module.h.
#include "app/video_module.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace {

struct Encoder {
  cv::VideoWriter writer;
  cv::Size size;
};

void* open_encoder(const char* path, double fps, int width, int height) {
  auto* e = new Encoder;
  e->size = cv::Size(width, height);
  e->writer.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, e->size);
  if (!e->writer.isOpened()) {
    delete e;
    return nullptr;
  }
  return e;
}

void write_rgb(void* encoder, const uint8_t* rgb, int stride) {
  auto* e = static_cast<Encoder*>(encoder);
  cv::Mat in(e->size.height, e->size.width, CV_8UC3, const_cast<uint8_t*>(rgb), static_cast<size_t>(stride));
  cv::Mat bgr;
  cv::cvtColor(in, bgr, cv::COLOR_RGB2BGR);
  e->writer.write(bgr);
}

void close_encoder(void* encoder) {
  auto* e = static_cast<Encoder*>(encoder);
  e->writer.release();
  delete e;
}

long count_frames(const char* path) {
  cv::VideoCapture check(path, cv::CAP_FFMPEG);
  if (!check.isOpened()) return -1;
  return static_cast<long>(check.get(cv::CAP_PROP_FRAME_COUNT));
}

const hphs::VideoModuleApi kApi = {hphs::kVideoModuleVersion, open_encoder, write_rgb, close_encoder, count_frames};

}  // namespace

extern "C" __attribute__((visibility("default"))) const hphs::VideoModuleApi* hphs_video_module() { return &kApi; }
