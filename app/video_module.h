// The video encoder lives in a module of its own, libhphs_video.so, loaded
// with dlopen() only when a run asks for --video: OpenCV's videoio pulls in
// FFmpeg and GStreamer (about 200 shared libraries), which every other run
// and `hphs-sim --help` would otherwise load at start-up. The module
// exports one C function returning this table.
#pragma once

#include <cstdint>

namespace hphs {

struct VideoModuleApi {
  int version;  // kVideoModuleVersion
  // An MPEG-4 encoder writing `path` (the container from its extension);
  // null if it cannot be opened.
  void* (*open)(const char* path, double fps, int width, int height);
  // One frame of width x height RGB pixels, rows of `stride` bytes.
  void (*write_rgb)(void* encoder, const uint8_t* rgb, int stride);
  // Closes the file and frees the encoder.
  void (*close)(void* encoder);
  // The number of frames a decoder reads back from `path`, -1 if none.
  long (*count_frames)(const char* path);
};

constexpr int kVideoModuleVersion = 1;
constexpr const char* kVideoModuleEntry = "hphs_video_module";

// Loads the module once (beside the executable, or $HPHS_VIDEO_MODULE);
// throws std::runtime_error naming where it looked.
const VideoModuleApi& video_module();

}  // namespace hphs
