#include "sim/mapping/scan_matcher.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hphs {

namespace {

// A cell's occupancy probability from its log-odds, as the matcher reads it.
float probability_of(float log_odds) {
  return static_cast<float>(1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(log_odds))));
}

// The occupancy probabilities of the map's cells around the robot,
// computed once per match (the search reads each cell dozens of times);
// a never-observed cell (log-odds 0) and anything outside is 0.5, as in
// Hector SLAM's map.
class Patch {
 public:
  Patch(const OccupancyGrid& map, CellIndex lo, CellIndex hi) : lo_(lo), w_(hi.x - lo.x + 1), h_(hi.y - lo.y + 1) {
    p_.resize(static_cast<size_t>(w_) * h_);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        p_[static_cast<size_t>(y) * w_ + x] = probability_of(map.log_odds({lo.x + x, lo.y + y}));
      }
    }
  }
  double operator()(CellIndex c) const {
    const int x = c.x - lo_.x, y = c.y - lo_.y;
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return 0.5;
    return p_[static_cast<size_t>(y) * w_ + x];
  }

 private:
  CellIndex lo_;
  int w_, h_;
  std::vector<float> p_;
};

// The same probabilities over the same square, each computed when read:
// the refinement reads a few thousand cells of a finer map, fewer than the
// square holds.
class LazyPatch {
 public:
  LazyPatch(const OccupancyGrid& map, CellIndex lo, CellIndex hi)
      : map_(map), lo_(lo), w_(hi.x - lo.x + 1), h_(hi.y - lo.y + 1) {}
  double operator()(CellIndex c) const {
    const int x = c.x - lo_.x, y = c.y - lo_.y;
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return 0.5;
    return probability_of(map_.log_odds(c));
  }

 private:
  const OccupancyGrid& map_;
  CellIndex lo_;
  int w_, h_;
};

// Bilinear interpolation of the probability at p (metres) and its
// gradient (Hector SLAM, Eq. 4-6), on the lattice of cell centres.
template <class Probability>
double interpolate(const Probability& probability, double res, Vec2 p, Eigen::Vector2d* grad) {
  const double gx = p.x / res - 0.5, gy = p.y / res - 0.5;
  const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
  const double fx = gx - x0, fy = gy - y0;
  const double m00 = probability({x0, y0}), m10 = probability({x0 + 1, y0});
  const double m01 = probability({x0, y0 + 1}), m11 = probability({x0 + 1, y0 + 1});
  const double value = (1 - fy) * ((1 - fx) * m00 + fx * m10) + fy * ((1 - fx) * m01 + fx * m11);
  (*grad)(0) = ((1 - fy) * (m10 - m00) + fy * (m11 - m01)) / res;
  (*grad)(1) = ((1 - fx) * (m01 - m00) + fx * (m11 - m10)) / res;
  return value;
}

}  // namespace

ScanMatch match_scan(const OccupancyGrid& map, const Scan& scan, const Pose2& prediction,
                     const ScanMatcherOptions& o, const OccupancyGrid* fine) {
  ScanMatch out;
  out.pose = prediction;
  // The returns in the sensor frame, half a cell behind the surface.
  std::vector<Vec2> pts;
  const double half = 0.5 * map.resolution();
  for (int k = 0; k < scan.columns(); ++k) {
    const float r = scan.band_range_m[k];
    if (r == Scan::kNoReturn || r > o.max_range_m) continue;
    const double d = r + half, a = scan.azimuth_rad[k];
    pts.push_back({d * std::cos(a), d * std::sin(a)});
  }
  out.returns = static_cast<int>(pts.size());
  if (out.returns < o.min_returns || map.width() == 0) return out;

  // 1. Correlative search over a window of poses.
  const double res = map.resolution();
  const double linear_window =
      std::max(o.linear_window_m, std::min(o.max_linear_window_m, o.window_sigmas * o.position_sigma_m));
  const double angular_window_deg = std::max(
      o.angular_window_deg, std::min(o.max_angular_window_deg, o.window_sigmas * rad_to_deg(o.heading_sigma_rad)));
  const int lin = static_cast<int>(std::ceil(linear_window / res));
  double reach = 0.0;
  for (const Vec2& p : pts) reach = std::max(reach, norm(p));
  reach += linear_window + 2.0 * res;
  const CellIndex c0 = map.cell_of(prediction.position());
  const int rc = static_cast<int>(std::ceil(reach / res));
  const Patch probability(map, {c0.x - rc, c0.y - rc}, {c0.x + rc, c0.y + rc});
  const int ang = static_cast<int>(std::ceil(angular_window_deg / o.angular_step_deg));
  const double step = deg_to_rad(o.angular_step_deg);
  std::vector<CellIndex> cells(pts.size());
  const double wt = o.prior_weight / std::max(o.position_sigma_m, 0.5 * map.resolution());
  const double wr = o.prior_weight / std::max(o.heading_sigma_rad, deg_to_rad(0.25));
  const double wt2 = wt * wt, wr2 = wr * wr;
  // The prior's terms of the cost (see the header), for a pose.
  auto prior = [&](const Pose2& q) {
    const double dyaw = wrap_angle(q.yaw - prediction.yaw);
    return wt2 * ((q.x - prediction.x) * (q.x - prediction.x) + (q.y - prediction.y) * (q.y - prediction.y)) +
           wr2 * dyaw * dyaw;
  };
  double best = -1e300;
  Pose2 best_pose = prediction;
  std::vector<double> window(static_cast<size_t>(2 * lin + 1) * (2 * lin + 1));
  for (int a = -ang; a <= ang; ++a) {
    const double yaw = prediction.yaw + a * step;
    const double rotation_cost = wr2 * (a * step) * (a * step);
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (size_t i = 0; i < pts.size(); ++i) {
      cells[i] = map.cell_of({prediction.x + c * pts[i].x - s * pts[i].y, prediction.y + s * pts[i].x + c * pts[i].y});
    }
    std::fill(window.begin(), window.end(), 0.0);
    for (int dy = -lin; dy <= lin; ++dy) {
      for (int dx = -lin; dx <= lin; ++dx) {
        double sum = 0.0;
        for (const CellIndex& cell : cells) sum += probability({cell.x + dx, cell.y + dy});
        const double score = sum / static_cast<double>(cells.size());
        // Ties go to the pose nearest the prediction: the order of the
        // loops would otherwise decide.
        const double penalty = 1e-6 * (dx * dx + dy * dy + a * a) + rotation_cost +
                               wt2 * res * res * static_cast<double>(dx * dx + dy * dy);
        if (score - penalty > best) {
          best = score - penalty;
          best_pose = {prediction.x + dx * res, prediction.y + dy * res, wrap_angle(yaw)};
        }
      }
    }
  }

  // 2. Gauss-Newton refinement (Hector SLAM, Eq. 12-13), each return's
  // residual weighted 1/N, plus the prior's residuals (wt dx, wt dy, wr dyaw),
  // on the finer map when there is one (Hector's coarse-to-fine: the search
  // lands within a coarse cell, the fine map's slopes take it the rest).
  const OccupancyGrid& rmap = fine != nullptr ? *fine : map;
  const double rres = rmap.resolution();
  const CellIndex f0 = rmap.cell_of(prediction.position());
  const int frc = static_cast<int>(std::ceil(reach / rres));
  const LazyPatch refine_probability(rmap, {f0.x - frc, f0.y - frc}, {f0.x + frc, f0.y + frc});
  Pose2 xi = best_pose;
  const double inv_n = 1.0 / static_cast<double>(pts.size());
  for (int it = 0; it < o.refine_iterations; ++it) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double c = std::cos(xi.yaw), s = std::sin(xi.yaw);
    for (const Vec2& p : pts) {
      const Vec2 w{xi.x + c * p.x - s * p.y, xi.y + s * p.x + c * p.y};
      Eigen::Vector2d grad;
      const double m = interpolate(refine_probability, rres, w, &grad);
      // dS/dxi = [1 0 -sin(yaw) px - cos(yaw) py; 0 1 cos(yaw) px - sin(yaw) py]
      Eigen::Vector3d J(grad(0), grad(1), grad(0) * (-s * p.x - c * p.y) + grad(1) * (c * p.x - s * p.y));
      H += J * J.transpose();
      g += J * (1.0 - m);
    }
    H *= inv_n;
    g *= inv_n;
    H(0, 0) += wt2;
    H(1, 1) += wt2;
    H(2, 2) += wr2;
    g(0) -= wt2 * (xi.x - prediction.x);
    g(1) -= wt2 * (xi.y - prediction.y);
    g(2) -= wr2 * wrap_angle(xi.yaw - prediction.yaw);
    if (H.determinant() < 1e-12 * inv_n * inv_n * inv_n) break;
    const Eigen::Vector3d d = H.ldlt().solve(g);
    // A step larger than the search resolution means the linearisation is
    // off: keep the search's answer.
    if (!d.allFinite() || std::hypot(d(0), d(1)) > 2.0 * res || std::fabs(d(2)) > 2.0 * step) break;
    xi = {xi.x + d(0), xi.y + d(1), wrap_angle(xi.yaw + d(2))};
    if (std::hypot(d(0), d(1)) < 1e-4 && std::fabs(d(2)) < 1e-5) break;
  }
  // The refined pose is kept only if its cost on the refining map is no
  // higher; the score reported (and held against min_score) is the fit
  // alone, on the search's map.
  auto score_at = [&](const auto& prob, double r, const Pose2& q) {
    const double c = std::cos(q.yaw), s = std::sin(q.yaw);
    double sum = 0.0;
    for (const Vec2& p : pts) {
      Eigen::Vector2d grad;
      sum += interpolate(prob, r, {q.x + c * p.x - s * p.y, q.y + s * p.x + c * p.y}, &grad);
    }
    return sum / static_cast<double>(pts.size());
  };
  const double refined = score_at(refine_probability, rres, xi), searched = score_at(refine_probability, rres, best_pose);
  const bool take_refined = refined - prior(xi) >= searched - prior(best_pose);
  out.pose = take_refined ? xi : best_pose;
  out.score = fine == nullptr ? (take_refined ? refined : searched) : score_at(probability, res, out.pose);
  out.ok = out.score >= o.min_score;
  if (!out.ok) out.pose = prediction;
  return out;
}

}  // namespace hphs
