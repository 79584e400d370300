#include "sim/import/map_server.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/yaml_reader.h"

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

// Width and height from a PNG's IHDR or a PNM (P1-P6) header, without
// decoding; false for other formats (they are checked after decoding).
bool image_header_size(const std::string& path, long long* w, long long* h) {
  std::ifstream in(path, std::ios::binary);
  char head[32] = {0};
  in.read(head, sizeof head);
  const std::streamsize n = in.gcount();
  const unsigned char* u = reinterpret_cast<const unsigned char*>(head);
  if (n >= 24 && u[0] == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') {
    auto be32 = [&](int at) {
      return (static_cast<long long>(u[at]) << 24) | (u[at + 1] << 16) | (u[at + 2] << 8) | u[at + 3];
    };
    *w = be32(16);
    *h = be32(20);
    return true;
  }
  if (n >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6') {
    in.clear();
    in.seekg(2);
    long long vals[2] = {0, 0};
    for (long long& v : vals) {
      // Whitespace and '#' comments may sit between the fields.
      int c = in.get();
      while (c != EOF && (std::isspace(c) || c == '#')) {
        if (c == '#') {
          while (c != EOF && c != '\n') c = in.get();
        }
        c = in.get();
      }
      if (c == EOF || !std::isdigit(c)) return false;
      while (c != EOF && std::isdigit(c) && v < 1000000000LL) {
        v = v * 10 + (c - '0');
        c = in.get();
      }
    }
    *w = vals[0];
    *h = vals[1];
    return true;
  }
  return false;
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
  // The size is read from the header first, so an oversized image is
  // refused before it is decoded (a 20000 x 20000 PNG decodes to 1.2 GB).
  long long header_w = 0, header_h = 0;
  if (image_header_size(image_path.string(), &header_w, &header_h) &&
      static_cast<double>(header_w) * static_cast<double>(header_h) > kMaxMapPixels) {
    r.fail("image", "'" + image_path.string() + "' is " + std::to_string(header_w) + " x " + std::to_string(header_h) +
                        " pixels, more than 64 megapixels");
  }
  cv::Mat img;
  try {
    img = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    // OpenCV throws, rather than failing, on some corrupt headers (an
    // image wider than it accepts, found by fuzzing).
    img.release();
  }
  if (img.empty()) {
    r.fail("image", "cannot decode '" + image_path.string() + "' (corrupt or not an image)");
  }
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  if (img.depth() != CV_8U) r.fail("image", "'" + image_path.string() + "': unsupported pixel depth");
  if (static_cast<double>(img.cols) * img.rows > kMaxMapPixels) {
    r.fail("image", "'" + image_path.string() + "' is larger than 64 megapixels");
  }
  m.width = img.cols;
  m.height = img.rows;
  m.pixels.resize(static_cast<size_t>(m.width) * m.height);
  const int ch = img.channels();
  bool any_free = false;
  for (int row = 0; row < m.height; ++row) {
    const uint8_t* line = img.ptr<uint8_t>(row);
    for (int col = 0; col < m.width; ++col) {
      MapPixel p = classify(line + col * ch, ch, mode, negate, occ_th, free_th);
      m.pixels[static_cast<size_t>(row) * m.width + col] = p;
      any_free = any_free || p == MapPixel::kFree;
    }
  }
  if (!any_free) r.fail("image", "'" + image_path.string() + "' has no free pixel: no scene to explore");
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
