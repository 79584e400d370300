#include "planner/hphs/sampling.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hphs {

std::vector<double> bin_slice(const Scan& scan, const LidarSamplingOptions& o) {
  std::vector<double> r(o.bins, o.max_range_m);
  // The bins cover the full circle once: bin i is centred on -180 + i * 360 / bins
  // degrees, and the last neighbours the first. (The published code's 361 bins
  // over -180..180 leave the last bin empty, so it always read the maximum
  // range, and never compare the pair across -180.)
  const double per_bin = 360.0 / o.bins;
  const double z_sensor = scan.mount_height_m;
  // A column's bin, once per column (every channel of it shares it).
  std::vector<int> bin_of(static_cast<size_t>(scan.columns()));
  for (int k = 0; k < scan.columns(); ++k) {
    const double deg = wrap_angle(scan.azimuth_rad[k]) * 180.0 / kPi;
    int bin = static_cast<int>(std::lround((deg + 180.0) / per_bin)) % o.bins;
    if (bin < 0) bin += o.bins;
    bin_of[k] = bin;
  }
  for (int c = 0; c < scan.channels(); ++c) {
    const double se = std::sin(scan.elevation_rad[c]), ce = std::cos(scan.elevation_rad[c]);
    for (int k = 0; k < scan.columns(); ++k) {
      float range = scan.range(c, k);
      if (range == Scan::kNoReturn) continue;
      double z = z_sensor + range * se;
      if (std::fabs(z - z_sensor) > o.slice_half_height_m) continue;
      double planar = range * ce;
      if (planar < o.min_range_m || planar > o.max_range_m) continue;
      r[bin_of[k]] = std::min(r[bin_of[k]], planar);
    }
  }
  return r;
}

std::vector<FrontierPoint> sample_binned(const std::vector<double>& r, const Pose2& pose,
                                         const LidarSamplingOptions& o) {
  std::vector<FrontierPoint> out;
  const int n = static_cast<int>(r.size());
  const double per_bin = 360.0 / n;  // the bins wrap around (see bin_slice)
  auto angle_of = [&](double bin) { return deg_to_rad(-180.0 + bin * per_bin); };
  auto point = [&](double range, double rel) {
    double a = pose.yaw + rel;
    return Vec2{pose.x + range * std::cos(a), pose.y + range * std::sin(a)};
  };
  // A jump between bins i and i + 1 that continues the near return's
  // surface: the near return, its other neighbour and the far return are
  // collinear. A wall seen at a few degrees of incidence makes range jumps
  // of metres between 1-degree bins without hiding anything.
  auto wrap = [n](int i) { return ((i % n) + n) % n; };
  auto one_surface = [&](int i) {
    if (o.surface_tolerance_m <= 0.0) return false;
    const int i1 = wrap(i + 1);
    const int near = r[i] < r[i1] ? i : i1, far = near == i ? i1 : i;
    const int before = near == i ? wrap(i - 1) : wrap(i + 2);  // the near surface's other neighbour
    if (r[far] >= o.max_range_m || r[before] >= o.max_range_m) return false;
    const Vec2 a = point(r[before], angle_of(before)), b = point(r[near], angle_of(near));
    const Vec2 c = point(r[far], angle_of(far));
    const Vec2 ab = b - a;
    const double len = norm(ab);
    if (len < 1e-6) return false;
    const double off = std::fabs(ab.x * (c.y - a.y) - ab.y * (c.x - a.x)) / len;
    return off < o.surface_tolerance_m;
  };
  // Eq. 1: a range jump between neighbouring bins (an occlusion edge),
  // the last and the first bin included.
  for (int i = 0; i < n; ++i) {
    const int i1 = wrap(i + 1);
    if (std::fabs(r[i1] - r[i]) >= o.r_gap_m && !one_surface(i)) {
      out.push_back({point(0.5 * (r[i] + r[i1]), angle_of(i + 0.5)), FrontierKind::kGap});
    }
  }
  // Eq. 2: a run of empty bins (no return up to the maximum range) spanning
  // theta_inf, over the front half only; a run still open at its end gives none.
  const double fov = o.open_sector_half_fov_deg;
  int first = static_cast<int>(std::ceil((180.0 - fov) / per_bin));
  int last = static_cast<int>(std::floor((180.0 + fov) / per_bin));
  int run_start = -1;
  for (int i = first; i <= last; ++i) {
    bool empty = r[i] >= o.max_range_m;
    if (empty && run_start < 0) run_start = i;
    if (!empty && run_start >= 0) {
      int len = i - run_start;
      if (len >= o.theta_inf_bins) {
        out.push_back({point(o.max_range_m, angle_of(0.5 * (run_start + i - 1))), FrontierKind::kOpenSector});
      }
      run_start = -1;
    }
  }
  return out;
}

namespace {

// What cv::drawContours(img, contours, -1, 0, thickness) clears, drawn
// faster. A contour from findContours (CHAIN_APPROX_NONE) steps between
// 8-neighbours and is drawn closed: one thick line per step, a rectangle
// and a disc at its end, so every point gets a disc. Since every point is
// also the start of a step, the union is that of cv::line's thick lines
// (a disc at either end) over the steps, and a line between neighbours in
// pixel coordinates is the same set of pixels wherever it lies: each of
// the eight directions is drawn once by OpenCV into a stamp, and the
// contours are stamped (clipped at the image's edge, as OpenCV clips its
// spans). A contour of one point is its disc. The pixels are OpenCV's own;
// drawing each step through OpenCV was an eighth of an indoor 2 run.
class ContourEraser {
 public:
  explicit ContourEraser(int thickness) : thickness_(thickness) {
    const int r = thickness + 2;
    const int size = 2 * r + 1;
    for (int k = 0; k < 9; ++k) {
      cv::Mat scratch(size, size, CV_8UC1, cv::Scalar(0));
      const cv::Point c(r, r);
      if (k < 8) {
        cv::line(scratch, c, c + cv::Point(kDx[k], kDy[k]), cv::Scalar(255), thickness, cv::LINE_8);
      } else {
        cv::drawContours(scratch, std::vector<std::vector<cv::Point>>{{c}}, -1, cv::Scalar(255), thickness);
      }
      for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
          if (scratch.at<uchar>(y, x)) stamps_[k].push_back({x - r, y - r});
        }
      }
    }
    // Along a contour, step i's stamp sits one step from step i - 1's and
    // covers most of it: only the pixels the earlier one left need drawing.
    for (int k0 = 0; k0 < 8; ++k0) {
      for (int k1 = 0; k1 < 8; ++k1) {
        for (const cv::Point& o : stamps_[k1]) {
          // o relative to the new point is o + d(k0) relative to the old one.
          const cv::Point old(o.x + kDx[k0], o.y + kDy[k0]);
          if (std::find(stamps_[k0].begin(), stamps_[k0].end(), old) == stamps_[k0].end()) {
            fresh_[k0][k1].push_back(o);
          }
        }
      }
    }
  }
  int thickness() const { return thickness_; }
  void erase(cv::Mat* img, const std::vector<std::vector<cv::Point>>& contours) {
    // The stamps as offsets into this image's rows, for the points whose
    // stamp lies inside the image (nearly all): no per-pixel clip there.
    const int step = static_cast<int>(img->step[0]);
    if (step != step_) {
      step_ = step;
      const auto linear = [step](const std::vector<cv::Point>& pts, std::vector<int>* out) {
        out->clear();
        for (const cv::Point& o : pts) out->push_back(o.y * step + o.x);
      };
      for (int k = 0; k < 9; ++k) linear(stamps_[k], &linear_[k]);
      for (int k0 = 0; k0 < 8; ++k0) {
        for (int k1 = 0; k1 < 8; ++k1) linear(fresh_[k0][k1], &linear_fresh_[k0][k1]);
      }
    }
    const int r = thickness_ + 2;
    uchar* base = img->data;
    const auto put = [&](cv::Point at, const std::vector<cv::Point>& pts, const std::vector<int>& offsets) {
      if (at.x >= r && at.y >= r && at.x < img->cols - r && at.y < img->rows - r) {
        uchar* c = base + static_cast<ptrdiff_t>(at.y) * step + at.x;
        for (const int o : offsets) c[o] = 0;
      } else {
        stamp(img, at, pts);
      }
    };
    for (const std::vector<cv::Point>& ct : contours) {
      if (ct.size() == 1) {
        put(ct[0], stamps_[8], linear_[8]);
        continue;
      }
      int prev = -1;  // the direction of the stamp drawn last, if it was a step's
      for (size_t i = 0; i < ct.size(); ++i) {
        const cv::Point& a = ct[i == 0 ? ct.size() - 1 : i - 1];
        const cv::Point& b = ct[i];
        const int k = direction(b - a);
        if (k >= 0 && prev >= 0) {
          put(a, fresh_[prev][k], linear_fresh_[prev][k]);  // a is the last stamp's point plus d(prev)
        } else if (k >= 0) {
          put(a, stamps_[k], linear_[k]);
        } else {  // not a step between neighbours (not from findContours): OpenCV's line
          cv::line(*img, a, b, cv::Scalar(0), thickness_, cv::LINE_8);
        }
        prev = k;
      }
    }
  }

 private:
  static constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  static int direction(cv::Point d) {
    for (int k = 0; k < 8; ++k) {
      if (d.x == kDx[k] && d.y == kDy[k]) return k;
    }
    return -1;
  }
  static void stamp(cv::Mat* img, cv::Point at, const std::vector<cv::Point>& offsets) {
    for (const cv::Point& o : offsets) {
      const int x = at.x + o.x, y = at.y + o.y;
      if (x >= 0 && y >= 0 && x < img->cols && y < img->rows) img->at<uchar>(y, x) = 0;
    }
  }
  int thickness_;
  std::vector<cv::Point> stamps_[9];   // per direction (kDx, kDy), then the disc of a one-point contour
  std::vector<cv::Point> fresh_[8][8]; // [k0][k1]: stamp k1's pixels that stamp k0, one step k0 back, left
  int step_ = -1;                      // the row stride the offsets below were made for
  std::vector<int> linear_[9];         // stamps_ as offsets from the point's pixel
  std::vector<int> linear_fresh_[8][8];
};

}  // namespace

std::vector<FrontierPoint> sample_lidar_frontiers(const Scan& scan, const LidarSamplingOptions& o) {
  return sample_binned(bin_slice(scan, o), scan.pose, o);
}

std::vector<FrontierPoint> sample_image_frontiers(const OccupancyGrid& map, Vec2 centre, double half_m,
                                                  const ImageSamplingOptions& o, const CellBox* known) {
  // One thread per run: OpenCV's worker pool spins (sched_yield) for
  // images this small and costs more than it saves.
  static const bool single_threaded = [] {
    cv::setNumThreads(1);
    return true;
  }();
  (void)single_threaded;
  std::vector<FrontierPoint> out;
  CellIndex c = map.cell_of(centre);
  int h = static_cast<int>(std::ceil(half_m / map.resolution()));
  int x0 = std::max(map.origin_x(), c.x - h), y0 = std::max(map.origin_y(), c.y - h);
  int x1 = std::min(map.origin_x() + map.width() - 1, c.x + h);
  int y1 = std::min(map.origin_y() + map.height() - 1, c.y + h);
  if (x1 - x0 < 3 || y1 - y0 < 3) return out;
  // The image is drawn over the window's part that holds known cells and a
  // margin of unknown ones: outside it the image is uniform, so Canny finds
  // no edge there and none inside changes (its 3 x 3 gradients and their
  // suppression reach two pixels), and the contours, taken with the crop's
  // offset, have the window's coordinates (the same moments, to the bit).
  int ix0 = x0, iy0 = y0, ix1 = x1, iy1 = y1;
  if (known != nullptr) {
    constexpr int kMargin = 4;
    ix0 = std::max(x0, known->lo.x - kMargin);
    iy0 = std::max(y0, known->lo.y - kMargin);
    ix1 = std::min(x1, known->hi.x + kMargin);
    iy1 = std::min(y1, known->hi.y + kMargin);
    if (ix0 > ix1 || iy0 > iy1) return out;  // nothing known in the window: a uniform image
  }
  cv::Mat img(iy1 - iy0 + 1, ix1 - ix0 + 1, CV_8UC1);
  cv::Mat obstacles(img.size(), CV_8UC1);  // every pixel written below
  // Grey levels of map_server's convention, by CellState (unknown, free, occupied).
  static constexpr uchar kGrey[3] = {205, 255, 0};
  const int cols = img.cols;
  std::vector<uint8_t> classes(static_cast<size_t>(cols));
  for (int y = iy0; y <= iy1; ++y) {
    map.classify_span(map.index({ix0, y}), cols, classes.data());
    const uint8_t* __restrict__ cls = classes.data();
    uchar* __restrict__ row = img.ptr<uchar>(y - iy0);
    uchar* __restrict__ orow = obstacles.ptr<uchar>(y - iy0);
    for (int x = 0; x < cols; ++x) {  // branch-free and unaliased, so that it vectorises
      const uchar free = cls[x] == static_cast<uchar>(CellState::kFree);
      const uchar occupied = cls[x] == static_cast<uchar>(CellState::kOccupied);
      orow[x] = static_cast<uchar>(-occupied);  // 255 or 0
      row[x] = static_cast<uchar>(kGrey[0] + free * (kGrey[1] - kGrey[0]) - occupied * kGrey[0]);
    }
  }
  cv::Mat edges;
  cv::Canny(img, edges, 50, 150);
  // Grow the obstacles by drawing their contours thick, and remove those
  // edges: what is left separates free from unknown space.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(obstacles, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  thread_local std::optional<ContourEraser> eraser;  // its stamps are made once per thread
  if (!eraser || eraser->thickness() != o.obstacle_grow_px) eraser.emplace(o.obstacle_grow_px);
  eraser->erase(&edges, contours);
  contours.clear();
  cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE, cv::Point(ix0 - x0, iy0 - y0));
  for (const auto& ct : contours) {
    cv::Moments m = cv::moments(ct);
    double cx = 0, cy = 0;
    if (std::fabs(m.m00) > 1e-9) {
      cx = m.m10 / m.m00;
      cy = m.m01 / m.m00;
    } else {  // a line-like contour has zero area: use the mean of its points
      for (const cv::Point& p : ct) {
        cx += p.x;
        cy += p.y;
      }
      cx /= ct.size();
      cy /= ct.size();
    }
    Vec2 p{(x0 + cx + 0.5) * map.resolution(), (y0 + cy + 0.5) * map.resolution()};
    out.push_back({p, FrontierKind::kImage});
  }
  return out;
}

}  // namespace hphs
