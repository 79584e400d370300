#include "app/debug_dump.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/render/map_render.h"
#include "sim/core/file_io.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

// Coordinates to the millimetre: enough to read, and short lines.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

std::string cycle_json(const CycleView& v) {
  using nlohmann::json;
  json j;
  j["t_s"] = mm(v.t);
  j["pose"] = {mm(v.pose.x), mm(v.pose.y), mm(v.pose.yaw)};
  j["decision"] = decision_name(v.decision);
  j["completion"] = std::round(v.completion * 1e5) / 1e5;
  j["distance_m"] = mm(v.distance_m);
  json frontiers = json::array();
  if (v.debug != nullptr) {
    const PlannerDebug& d = *v.debug;
    for (size_t i = 0; i < d.frontiers.size(); ++i) {
      json f = {mm(d.frontiers[i].x), mm(d.frontiers[i].y)};
      if (i < d.frontier_kinds.size()) {
        const int k = d.frontier_kinds[i];
        f.push_back(k >= 0 && k < static_cast<int>(d.kind_names.size()) ? json(d.kind_names[k]) : json(k));
      }
      frontiers.push_back(f);
    }
    json regions = json::array();
    for (size_t r = 0; r < d.regions.size(); ++r) {
      const Box2& b = d.regions[r];
      const int st = static_cast<int>(r < d.region_states.size() ? d.region_states[r] : RegionState::kFiltered);
      regions.push_back({mm(b.min_x), mm(b.min_y), mm(b.max_x), mm(b.max_y), st});
    }
    j["regions"] = regions;
    j["order"] = d.order;
    j["target"] = d.has_target ? json{mm(d.target.x), mm(d.target.y)} : json(nullptr);
  }
  j["frontiers"] = frontiers;
  return j.dump();
}

DebugRecorder::DebugRecorder(const std::string& dir, const World& world, const std::string& label,
                             double frame_period_s, bool overwrite)
    : out_(std::make_unique<OutputDir>("--debug-dir", dir, OutputKind::kDebug, overwrite)),
      world_(world),
      label_(label),
      period_s_(frame_period_s) {}

DebugRecorder::~DebugRecorder() = default;

void DebugRecorder::on_cycle(const CycleView& v) {
  cycles_ += cycle_json(v);
  cycles_ += '\n';
  if (v.t + 1e-9 >= next_frame_s_) {
    frame(v);
    next_frame_s_ = (std::floor(v.t / period_s_ + 1e-9) + 1.0) * period_s_;
  }
}

void DebugRecorder::frame(const CycleView& v) {
  char title[256];
  std::snprintf(title, sizeof title, "%s | t %.1f s | %.1f m | completion %.1f%% | %s", label_.c_str(), v.t,
                v.distance_m, 100.0 * v.completion,
                v.status == RunStatus::kRunning ? decision_name(v.decision) : status_name(v.status));
  char name[64];
  std::snprintf(name, sizeof name, "frame-%06lld.png", static_cast<long long>(std::llround(v.t * 10.0)));
  write_png(render_frame(cycle_frame(world_, v, title)), (fs::path(out_->partial()) / name).string());
  ++frames_;
}

void DebugRecorder::finish(const RunResult& r) {
  CycleView v;
  v.t = r.summary.sim_time_s;
  v.map = &r.map;
  if (!r.trajectory.empty()) v.pose = {r.trajectory.back().x, r.trajectory.back().y, r.trajectory.back().yaw};
  v.debug = &r.last_debug;
  v.trajectory = &r.trajectory;
  v.completion = r.summary.completion;
  v.distance_m = r.summary.distance_m;
  v.status = r.summary.status;
  frame(v);
  write_file_atomic((fs::path(out_->partial()) / "cycles.jsonl").string(), cycles_);
  out_->commit();
}

void DebugRecorder::discard() { out_->discard(); }

}  // namespace hphs
