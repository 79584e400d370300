#include "app/outputs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/output_dir.h"
#include "app/render/map_render.h"
#include "sim/core/file_io.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

// Rounded so the files read well; the rounding is deterministic.
double round_to(double v, int digits) {
  double s = std::pow(10.0, digits);
  return std::round(v * s) / s;
}


void write_text(const fs::path& path, const std::string& text) { write_file_atomic(path.string(), text); }

}  // namespace

nlohmann::ordered_json summary_fields(const RunSummary& s, bool rounded) {
  auto r = [rounded](double v, int digits) { return rounded ? round_to(v, digits) : v; };
  auto time_or_null = [&](double t) {
    return t < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r(t, 2));
  };
  nlohmann::ordered_json j;
  j["scene"] = s.scene;
  j["planner"] = s.planner;
  j["robot"] = s.robot;
  j["seed"] = s.seed;
  j["status"] = status_name(s.status);
  j["sim_time_s"] = r(s.sim_time_s, 2);
  j["distance_m"] = r(s.distance_m, 3);
  j["explored_area_m2"] = r(s.explored_area_m2, 2);
  j["gt_area_m2"] = r(s.gt_area_m2, 2);
  j["completion"] = r(s.completion, 5);
  j["free_area_m2"] = r(s.free_area_m2, 2);
  j["completion_free"] = r(s.completion_free, 5);
  j["exploration_rate_m2_per_m"] = r(s.exploration_rate_m2_per_m, 4);
  j["t90_s"] = time_or_null(s.t90_s);
  j["t95_s"] = time_or_null(s.t95_s);
  j["t99_s"] = time_or_null(s.t99_s);
  j["d99_m"] = s.d99_m < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r(s.d99_m, 3));
  j["collisions"] = s.collisions;
  j["collisions_mapped"] = s.collisions_mapped;
  j["collisions_unmapped"] = s.collisions_unmapped;
  j["planner_cycles"] = s.planner_cycles;
  j["final_pose_error_m"] = r(s.final_pose_error_m, 4);
  j["final_heading_error_deg"] = r(s.final_heading_error_deg, 3);
  j["rms_position_error_m"] = r(s.rms_position_error_m, 4);
  j["map_occupied_accuracy"] = r(s.map_occupied_accuracy, 5);
  j["map_free_accuracy"] = r(s.map_free_accuracy, 5);
  j["scan_matches"] = s.scan_matches;
  j["scans_refused"] = s.scans_refused;
  j["stalls"] = s.stalls;
  return j;
}

std::string summary_json(const RunSummary& s) { return summary_fields(s).dump(2) + "\n"; }

std::string timing_json(const RunTiming& t) {
  nlohmann::ordered_json j;
  j["wall_s"] = round_to(t.wall_s, 4);
  j["real_time_factor"] = round_to(t.real_time_factor, 2);
  j["planner_ms_mean"] = round_to(t.planner_ms_mean, 4);
  j["planner_ms_p99"] = round_to(t.planner_ms_p99, 4);
  j["peak_rss_mb"] = round_to(t.peak_rss_mb, 1);
  j["render_ms"] = round_to(t.render_ms, 2);
  return j.dump(2) + "\n";
}

void write_map_server(const OccupancyGrid& map, const std::string& dir, const std::string& stem) {
  CellIndex lo, hi;
  if (!map.known_bounds(&lo, &hi)) {
    lo = {map.origin_x(), map.origin_y()};
    hi = lo;
  }
  const int margin = 10;
  lo = {lo.x - margin, lo.y - margin};
  hi = {hi.x + margin, hi.y + margin};
  const int w = hi.x - lo.x + 1, h = hi.y - lo.y + 1;
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  size_t header = pgm.size();
  pgm.resize(header + static_cast<size_t>(w) * h);
  for (int row = 0; row < h; ++row) {
    int gy = hi.y - row;  // row 0 is the top of the image
    for (int x = 0; x < w; ++x) {
      CellState st = map.state({lo.x + x, gy});
      unsigned char v = st == CellState::kFree ? 254 : (st == CellState::kOccupied ? 0 : 205);
      pgm[header + static_cast<size_t>(row) * w + x] = static_cast<char>(v);
    }
  }
  write_text(fs::path(dir) / (stem + ".pgm"), pgm);
  std::ostringstream yaml;
  yaml.precision(10);
  yaml << "image: " << stem << ".pgm\n"
       << "mode: trinary\n"
       << "resolution: " << map.resolution() << "\n"
       << "origin: [" << lo.x * map.resolution() << ", " << lo.y * map.resolution() << ", 0.0]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  write_text(fs::path(dir) / (stem + ".yaml"), yaml.str());
}

void write_run_files(const RunResult& r, const World& world, const std::string& dir, bool render) {
  const fs::path tmp(dir);
  write_text(tmp / "summary.json", summary_json(r.summary));
  {
    std::string csv = "t_s,x_m,y_m,yaw_rad\n";
    char line[128];
    for (const TrajectoryRow& p : r.trajectory) {
      std::snprintf(line, sizeof line, "%.2f,%.4f,%.4f,%.4f\n", p.t, p.x, p.y, p.yaw);
      csv += line;
    }
    write_text(tmp / "trajectory.csv", csv);
  }
  {
    std::string csv = "t_s,distance_m,explored_area_m2,completion\n";
    char line[128];
    for (const CoverageRow& c : r.coverage) {
      std::snprintf(line, sizeof line, "%.2f,%.3f,%.2f,%.5f\n", c.t, c.distance_m, c.explored_m2,
                    c.completion);
      csv += line;
    }
    write_text(tmp / "coverage.csv", csv);
  }
  write_map_server(r.map, tmp.string(), "map");
  auto t0 = std::chrono::steady_clock::now();
  if (render) render_map_png(r, world, (tmp / "map.png").string());
  RunTiming timing = r.timing;
  timing.render_ms =
      render ? std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() : 0.0;
  // Sampled again after the render, so the figure is the run's true peak.
  timing.peak_rss_mb = std::max(timing.peak_rss_mb, peak_rss_mb());
  write_text(tmp / "timing.json", timing_json(timing));
}

void write_run(const RunResult& r, const World& world, const std::string& dir, bool overwrite) {
  OutputDir out("--out", dir, OutputKind::kRun, overwrite);
  write_run_files(r, world, out.partial());
  out.commit();
}

}  // namespace hphs
