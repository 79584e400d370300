#include "sim/truth/import/map_server.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stb/stb_image.h>
#include <opencv2/imgproc.hpp>

#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

Vec2 MapServerImage::pixel_center(double col, double row) const {
  // Row 0 is the top row; the origin is the lower-left corner of the image.
  double mx = (col + 0.5) * resolution;
  double my = (height - 1 - row + 0.5) * resolution;
  double c = std::cos(origin.yaw), s = std::sin(origin.yaw);
  return {origin.x + c * mx - s * my, origin.y + s * mx + c * my};
}

bool is_map_server_yaml(const std::string& path) {
  YAML::Node root = load_yaml_file(path);
  return root.IsMap() && root["image"];
}

namespace {

constexpr double kMaxMapPixels = 64e6;

// stb_image accepts a binary PGM/PPM cut short and pads it with zeros (a
// wall): such a file is refused here. The header is "P5" or "P6", then
// width, height and maximum value, separated by whitespace and '#'
// comments, then one whitespace byte; the pixels fill the rest.
bool pnm_truncated(const std::string& path, int w, int h, int channels, bool sixteen) {
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  if (!in || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '6')) return false;
  for (int field = 0; field < 3; ++field) {
    int c = in.get();
    while (c != EOF && (std::isspace(c) || c == '#')) {
      if (c == '#') {
        while (c != EOF && c != '\n') c = in.get();
      }
      c = in.get();
    }
    while (c != EOF && std::isdigit(c)) c = in.get();
    if (c == EOF) return true;
  }
  const std::streamoff data = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff need = static_cast<std::streamoff>(w) * h * channels * (sixteen ? 2 : 1);
  return size - data < need;
}

enum class Mode { kTrinary, kScale, kRaw };

// One pixel as map_server's image loader classifies it (ROS map_server,
// image_loader.cpp): the mean of the channels (the alpha channel counts in
// trinary mode, as there), negated if asked, occupancy (255 - v) / 255.
MapPixel classify(const uint8_t* px, int channels, Mode mode, bool negate, double occ_th,
                  double free_th) {
  bool has_alpha = channels == 2 || channels == 4;
  int avg_channels = (mode == Mode::kTrinary || !has_alpha) ? channels : channels - 1;
  int sum = 0;
  for (int k = 0; k < avg_channels; ++k) sum += px[k];
  double v = static_cast<double>(sum) / avg_channels;
  int alpha = has_alpha ? px[channels - 1] : 255;
  if (negate) v = 255.0 - v;
  if (mode == Mode::kRaw) {
    // The pixel value is the occupancy in percent; above 100 is unknown.
    if (v > 100.0) return MapPixel::kUnknown;
    if (v >= 100.0 * occ_th) return MapPixel::kOccupied;
    if (v <= 100.0 * free_th) return MapPixel::kFree;
    return MapPixel::kUnknown;
  }
  double occ = (255.0 - v) / 255.0;
  if (occ > occ_th) return MapPixel::kOccupied;
  if (occ < free_th) return MapPixel::kFree;
  if (mode == Mode::kTrinary || alpha == 0) return MapPixel::kUnknown;
  // Scale mode grades the pixels in between (1..99); a scene needs a
  // yes or no, so the upper half is occupied.
  double ratio = (occ - free_th) / (occ_th - free_th);
  return ratio >= 0.5 ? MapPixel::kOccupied : MapPixel::kFree;
}

}  // namespace

MapServerImage read_map_server(const std::string& yaml_path) {
  YAML::Node root = load_yaml_file(yaml_path);
  MapReader r(root, yaml_path, "");
  MapServerImage m;
  m.yaml_path = yaml_path;
  std::string image = r.require_string("image");
  m.resolution = r.require_number("resolution", Range::positive());
  std::vector<double> origin = r.require_numbers("origin", 3);
  m.origin = {origin[0], origin[1], origin[2]};
  bool negate = false;
  if (r.has("negate")) {
    // map_server writes 0 / 1; ROS 2 also accepts true / false.
    YAML::Node n = r.child("negate");
    int as_int = -1;
    try {
      as_int = n.as<int>();
    } catch (const YAML::Exception&) {
      try {
        as_int = n.as<bool>() ? 1 : 0;
      } catch (const YAML::Exception&) {
      }
    }
    if (as_int != 0 && as_int != 1) r.fail("negate", "must be 0 or 1 (or true / false)");
    negate = as_int == 1;
  }
  double occ_th = r.require_number("occupied_thresh", Range::closed(0.0, 1.0));
  double free_th = r.require_number("free_thresh", Range::closed(0.0, 1.0));
  if (free_th >= occ_th) r.fail("free_thresh", "must be below occupied_thresh");
  std::string mode_name = "trinary";
  r.get("mode", &mode_name);
  Mode mode = Mode::kTrinary;
  if (mode_name == "scale") {
    mode = Mode::kScale;
  } else if (mode_name == "raw") {
    mode = Mode::kRaw;
  } else if (mode_name != "trinary") {
    r.fail("mode", "unknown mode '" + mode_name + "' (trinary, scale or raw)");
  }
  r.finish();

  fs::path image_path(image);
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  if (!fs::is_regular_file(image_path)) {
    r.fail("image", "no image file '" + image_path.string() + "'");
  }
  // stb_image reads PNG, binary PGM/PPM (P5/P6), JPEG, BMP, TGA and GIF.
  // The size comes from the header first, so an oversized image is refused
  // before it is decoded (a 20000 x 20000 PNG decodes to 1.2 GB).
  const std::string file = image_path.string();
  int w = 0, h = 0, ch = 0;
  if (!stbi_info(file.c_str(), &w, &h, &ch) || w <= 0 || h <= 0) {
    r.fail("image", "cannot decode '" + file +
                        "' (corrupt, or not a PNG, binary PGM/PPM, JPEG, BMP, TGA or GIF image)");
  }
  if (static_cast<double>(w) * static_cast<double>(h) > kMaxMapPixels) {
    r.fail("image", "'" + file + "' is " + std::to_string(w) + " x " + std::to_string(h) +
                        " pixels, more than 64 megapixels");
  }
  std::vector<uint8_t> data;
  if (stbi_is_16_bit(file.c_str())) {
    uint16_t* d16 = stbi_load_16(file.c_str(), &w, &h, &ch, 0);
    if (d16 != nullptr) {
      data.resize(static_cast<size_t>(w) * h * ch);
      for (size_t k = 0; k < data.size(); ++k) data[k] = static_cast<uint8_t>(std::lround(d16[k] / 257.0));
      stbi_image_free(d16);
    }
  } else {
    uint8_t* d8 = stbi_load(file.c_str(), &w, &h, &ch, 0);
    if (d8 != nullptr) {
      data.assign(d8, d8 + static_cast<size_t>(w) * h * ch);
      stbi_image_free(d8);
    }
  }
  if (data.empty() || pnm_truncated(file, w, h, ch, stbi_is_16_bit(file.c_str()) != 0)) {
    r.fail("image", "cannot decode '" + file + "' (corrupt or truncated)");
  }
  m.width = w;
  m.height = h;
  m.pixels.resize(static_cast<size_t>(m.width) * m.height);
  bool any_free = false;
  for (int row = 0; row < m.height; ++row) {
    const uint8_t* line = &data[static_cast<size_t>(row) * w * ch];
    for (int col = 0; col < m.width; ++col) {
      MapPixel p = classify(line + col * ch, ch, mode, negate, occ_th, free_th);
      m.pixels[static_cast<size_t>(row) * m.width + col] = p;
      any_free = any_free || p == MapPixel::kFree;
    }
  }
  if (!any_free) r.fail("image", "'" + file + "' has no free pixel: no scene to explore");
  return m;
}

World world_from_map(const MapServerImage& map, const MapImportOptions& o) {
  World w;
  w.name = fs::path(map.yaml_path).stem().string();
  const double res = map.resolution;
  // Everything that is not free is a wall; a one-pixel frame closes the
  // free space at the image's edge.
  cv::Mat blocked(map.height + 2, map.width + 2, CV_8U, cv::Scalar(255));
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      if (map.at(col, row) == MapPixel::kFree) blocked.at<uint8_t>(row + 1, col + 1) = 0;
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(blocked, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  auto world_at = [&](cv::Point2f p) { return map.pixel_center(p.x - 1.0, p.y - 1.0); };
  int loops = 0, pieces = 0;
  for (size_t i = 0; i < contours.size(); ++i) {
    cv::Rect box = cv::boundingRect(contours[i]);
    // The frame's own outer border encloses nothing anyone can reach.
    if (hierarchy[i][3] < 0 && box == cv::Rect(0, 0, blocked.cols, blocked.rows)) continue;
    std::vector<cv::Point> simple;
    cv::approxPolyDP(contours[i], simple, o.tolerance_m / res, true);
    std::vector<Vec2> pts;
    for (const cv::Point& p : simple) {
      Vec2 q = world_at(cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y)));
      if (pts.empty() || distance(pts.back(), q) >= 0.01) pts.push_back(q);
    }
    while (pts.size() > 1 && distance(pts.back(), pts.front()) < 0.01) pts.pop_back();
    Primitive p;
    p.z_min = o.z_min_m;
    p.z_max = o.z_max_m;
    if (pts.size() >= 3) {
      p.type = PrimitiveType::kChain;
      p.name = "loop " + std::to_string(++loops);
      p.vertices = std::move(pts);
    } else {
      // A speck or a thin straight stroke: a box one pixel wide.
      p.type = PrimitiveType::kBox;
      p.name = "piece " + std::to_string(++pieces);
      Vec2 a = pts.front(), b = pts.back();
      p.center = 0.5 * (a + b);
      p.size = {distance(a, b) + res, res};
      p.yaw = pts.size() == 2 ? std::atan2(b.y - a.y, b.x - a.x) : map.origin.yaw;
    }
    w.primitives.push_back(std::move(p));
  }

  // The automatic start: the free pixel with the most clearance.
  cv::Mat free_mask;
  cv::bitwise_not(blocked, free_mask);
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double best = 0.0;
  cv::Point at;
  cv::minMaxLoc(dist, nullptr, &best, nullptr, &at);
  if (best * res < o.min_start_clearance_m) {
    throw InputError(map.yaml_path + ": no free pixel lies " + std::to_string(o.min_start_clearance_m) +
                     " m from a wall; no room for the robot to start");
  }
  Vec2 s = world_at(cv::Point2f(static_cast<float>(at.x), static_cast<float>(at.y)));
  w.start = {s.x, s.y, 0.0};
  return w;
}

}  // namespace hphs
