#include "app/aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "planner/common/registry.h"
#include "sim/core/file_io.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSceneOrder = {"maze", "office", "indoor_1", "indoor_2"};

int rank(const std::vector<std::string>& order, const std::string& s) {
  auto it = std::find(order.begin(), order.end(), s);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

// The paper's Table 1 and Table 2 (see ../shared/paper/reference-implementation.md).
struct PaperRow {
  double dist, dist_std, rate, time, time_std, completion;
};
const std::map<std::string, std::map<std::string, PaperRow>> kPaper = {
    {"maze",
     {{"frontier", {242.2, 42.5, 2.89, 345.2, 57.7, 1.000}},
      {"tdle", {235.6, 38.7, 2.97, 281.7, 52.4, 1.000}},
      {"tare", {145.2, 25.4, 4.82, 178.6, 20.9, 0.984}},
      {"hphs", {131.7, 21.7, 5.32, 171.3, 28.3, 1.000}}}},
    {"office",
     {{"frontier", {212.2, 22.2, 3.06, 293.7, 43.3, 1.000}},
      {"tdle", {294.5, 33.8, 2.21, 375.6, 46.7, 1.000}},
      {"tare", {191.6, 29.8, 3.35, 230.4, 35.4, 0.972}},
      {"hphs", {135.9, 22.5, 4.78, 167.7, 25.6, 0.994}}}},
    {"indoor_1",
     {{"frontier", {270.6, 42.1, 3.14, 390.5, 38.7, 1.000}},
      {"tdle", {290.5, 35.6, 2.93, 509.8, 33.8, 0.984}},
      {"tare", {190.3, 31.4, 4.31, 245.4, 31.5, 0.965}},
      {"hphs", {176.9, 24.7, 4.78, 223.9, 32.7, 0.995}}}},
    {"indoor_2",
     {{"frontier", {298.5, 42.1, 2.68, 405.5, 42.5, 1.000}},
      {"tdle", {390.6, 45.6, 1.49, 600.0, 0.0, 0.729}},
      {"tare", {235.6, 18.1, 3.31, 268.1, 27.5, 0.975}},
      {"hphs", {197.5, 25.9, 4.05, 208.2, 29.8, 0.998}}}},
};

struct Stats {
  double mean = 0, std = 0;
  size_t n = 0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= v.size();
  if (v.size() > 1) {
    for (double x : v) s.std += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(s.std / (v.size() - 1));  // sample standard deviation, as over 10 runs
  }
  return s;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

namespace {

nlohmann::json read_json_object(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() + ": not valid JSON");
  }
  if (!j.is_object()) throw InputError(file.string() + ": expected a JSON object of fields");
  return j;
}

// A field that must be there with the right type: a wrong value is an
// error naming the file and the key, never a silent 0 in a mean.
double json_number(const nlohmann::json& j, const fs::path& file, const char* key) {
  if (!j.contains(key)) throw InputError(file.string() + ": key '" + key + "': missing");
  const nlohmann::json& v = j[key];
  if (!v.is_number()) throw InputError(file.string() + ": key '" + key + "': expected a number, got " + v.dump());
  double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(file.string() + ": key '" + key + "': not a finite number");
  return d;
}

std::string json_string(const nlohmann::json& j, const fs::path& file, const char* key) {
  if (!j.contains(key)) throw InputError(file.string() + ": key '" + key + "': missing");
  const nlohmann::json& v = j[key];
  if (!v.is_string()) throw InputError(file.string() + ": key '" + key + "': expected a string, got " + v.dump());
  return v.get<std::string>();
}

const std::vector<std::string> kStatuses = {"complete", "timeout", "stuck"};

}  // namespace

std::vector<RunRecord> collect_runs(const std::string& dir) {
  std::vector<RunRecord> runs;
  fs::path root = fs::path(dir) / "runs";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw InputError(dir + ": no runs/ folder");
  // In name order, so that the same folders give the same table.
  auto sorted_dirs = [](const fs::path& p) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(p)) {
      if (e.is_directory()) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  // runs/<scene>/<planner>/seed-<k>/, or with a batch's robots: axis
  // runs/<robot>/<scene>/<planner>/seed-<k>/.
  std::vector<std::pair<std::string, fs::path>> run_dirs;  // (robot folder or "", run)
  for (const fs::path& top : sorted_dirs(root)) {
    for (const fs::path& second : sorted_dirs(top)) {
      for (const fs::path& third : sorted_dirs(second)) {
        if (fs::exists(third / "summary.json")) {
          run_dirs.push_back({"", third});
          continue;
        }
        for (const fs::path& fourth : sorted_dirs(third)) {
          if (fs::exists(fourth / "summary.json")) run_dirs.push_back({top.filename().string(), fourth});
        }
      }
    }
  }
  for (const auto& [robot_dir, run] : run_dirs) {
    const fs::path planner = run.parent_path();
    fs::path summary = run / "summary.json";
    RunRecord r;
    r.dir = run.string();
    nlohmann::json s = read_json_object(summary), t;
    if (fs::exists(run / "timing.json")) t = read_json_object(run / "timing.json");
    for (const auto* j : {&s, &t}) {
      for (auto it = j->begin(); it != j->end(); ++it) {
        r.fields[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
      }
    }
    r.scene = json_string(s, summary, "scene");
    // Runs made before robots had names carry none: the folder's, if any.
    r.robot = s.contains("robot") ? json_string(s, summary, "robot") : robot_dir;
    // The method is the folder's name: the batch's label, which is the
    // planner's name unless one planner runs under several configs.
    r.planner = planner.filename().string();
    r.fields["planner"] = r.planner;
    r.status = json_string(s, summary, "status");
    if (std::find(kStatuses.begin(), kStatuses.end(), r.status) == kStatuses.end()) {
      throw InputError(summary.string() + ": key 'status': unknown status '" + r.status + "'");
    }
    const double seed = json_number(s, summary, "seed");
    if (seed < 0 || seed != std::floor(seed)) throw InputError(summary.string() + ": key 'seed': not a seed");
    r.seed = static_cast<long>(seed);
    r.completion = json_number(s, summary, "completion");
    r.distance_m = json_number(s, summary, "distance_m");
    r.sim_time_s = json_number(s, summary, "sim_time_s");
    r.rate = json_number(s, summary, "exploration_rate_m2_per_m");
    if (s.contains("d99_m") && !s["d99_m"].is_null()) r.d99_m = json_number(s, summary, "d99_m");
    runs.push_back(r);
  }
  // Planners in the registry's order (hphs and its variant first, the
  // oracle last, plugins after them); labels it does not know, by name.
  const std::vector<std::string> planner_order = planner_registry().table_order();
  std::sort(runs.begin(), runs.end(), [&](const RunRecord& a, const RunRecord& b) {
    // The paper's robot first, then the others by name.
    auto ka = std::make_tuple(a.robot != "paper", a.robot, rank(kSceneOrder, a.scene), a.scene,
                              rank(planner_order, a.planner), a.planner, a.seed);
    auto kb = std::make_tuple(b.robot != "paper", b.robot, rank(kSceneOrder, b.scene), b.scene,
                              rank(planner_order, b.planner), b.planner, b.seed);
    return ka < kb;
  });
  return runs;
}

std::string summary_csv(const std::vector<RunRecord>& runs) {
  std::vector<std::string> keys = {"scene", "planner", "seed", "status", "sim_time_s", "distance_m",
                                   "explored_area_m2", "gt_area_m2", "completion", "exploration_rate_m2_per_m",
                                   "t90_s", "t95_s", "t99_s", "collisions", "planner_cycles"};
  std::set<std::string> seen(keys.begin(), keys.end());
  for (const RunRecord& r : runs) {
    for (const auto& kv : r.fields) {
      if (seen.insert(kv.first).second) keys.push_back(kv.first);
    }
  }
  std::string out;
  for (size_t i = 0; i < keys.size(); ++i) out += (i ? "," : "") + keys[i];
  out += "\n";
  for (const RunRecord& r : runs) {
    for (size_t i = 0; i < keys.size(); ++i) {
      auto it = r.fields.find(keys[i]);
      std::string v = it == r.fields.end() || it->second == "null" ? "" : it->second;
      out += (i ? "," : "") + v;
    }
    out += "\n";
  }
  return out;
}

namespace {

std::string one_robot_tables(const std::vector<RunRecord>& runs, const std::string& heading);

// Several robots: one row per robot, scene and method with what tells the
// robots apart (distance, time, completion, contacts, statuses), then each
// robot's own tables.
std::string robots_markdown(const std::vector<RunRecord>& runs, const std::vector<std::string>& robots) {
  std::ostringstream md;
  md << "# Exploration results by robot\n\n"
     << "Mean over the seeds of each robot, scene and method (completion: mean and lowest; contacts: mean "
        "contact episodes per run, and in brackets the mean of those at an obstacle the map already showed "
        "(collisions_mapped) / did not show (collisions_unmapped)).\n\n"
     << "| robot | scene | method | n | distance avg (m) | std | time avg (s) | completion avg | lowest | contacts "
        "(mapped / unmapped) | complete | timeout | stuck |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto field = [](const RunRecord& r, const char* k) {
    auto it = r.fields.find(k);
    return it == r.fields.end() ? 0.0 : std::atof(it->second.c_str());
  };
  for (const std::string& robot : robots) {
    std::vector<std::string> keys;  // scene|planner in the runs' order
    std::map<std::string, std::vector<const RunRecord*>> g;
    for (const RunRecord& r : runs) {
      if (r.robot != robot) continue;
      const std::string k = r.scene + "|" + r.planner;
      if (!g.count(k)) keys.push_back(k);
      g[k].push_back(&r);
    }
    for (const std::string& k : keys) {
      std::vector<double> d, t, c;
      double contacts = 0, mapped = 0, unmapped = 0, lowest = 1.0;
      int n[3] = {0, 0, 0};
      for (const RunRecord* r : g[k]) {
        d.push_back(r->distance_m);
        t.push_back(r->sim_time_s);
        c.push_back(r->completion);
        lowest = std::min(lowest, r->completion);
        contacts += field(*r, "collisions");
        mapped += field(*r, "collisions_mapped");
        unmapped += field(*r, "collisions_unmapped");
        n[r->status == "complete" ? 0 : r->status == "timeout" ? 1 : 2]++;
      }
      const double m = static_cast<double>(g[k].size());
      Stats sd = stats(d), st = stats(t), sc = stats(c);
      md << "| " << robot << " | " << k.substr(0, k.find('|')) << " | " << k.substr(k.find('|') + 1) << " | "
         << sd.n << " | " << fmt("%.1f", sd.mean) << " | " << fmt("%.1f", sd.std) << " | " << fmt("%.1f", st.mean)
         << " | " << fmt("%.2f %%", 100.0 * sc.mean) << " | " << fmt("%.2f %%", 100.0 * lowest) << " | "
         << fmt("%.1f", contacts / m) << " (" << fmt("%.1f", mapped / m) << " / " << fmt("%.1f", unmapped / m)
         << ") | " << n[0] << " | " << n[1] << " | " << n[2] << " |\n";
    }
  }
  for (const std::string& robot : robots) {
    std::vector<RunRecord> mine;
    for (const RunRecord& r : runs) {
      if (r.robot == robot) mine.push_back(r);
    }
    md << "\n" << one_robot_tables(mine, "# Robot: " + (robot.empty() ? std::string("(unnamed)") : robot));
  }
  return md.str();
}

}  // namespace

std::string table_markdown(const std::vector<RunRecord>& runs) {
  std::vector<std::string> robots;
  for (const RunRecord& r : runs) {
    if (std::find(robots.begin(), robots.end(), r.robot) == robots.end()) robots.push_back(r.robot);
  }
  if (robots.size() > 1) return robots_markdown(runs, robots);
  return one_robot_tables(runs, "# Exploration results");
}

namespace {

std::string one_robot_tables(const std::vector<RunRecord>& runs, const std::string& heading) {
  // Group: scene -> planner -> runs.
  std::vector<std::string> scenes, planners;
  std::map<std::string, std::map<std::string, std::vector<const RunRecord*>>> g;
  for (const RunRecord& r : runs) {
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
    if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
    g[r.scene][r.planner].push_back(&r);
  }
  const std::vector<std::string> planner_order = planner_registry().table_order();
  std::sort(planners.begin(), planners.end(), [&](const std::string& a, const std::string& b) {
    return std::make_pair(rank(planner_order, a), a) < std::make_pair(rank(planner_order, b), b);
  });
  std::ostringstream md;
  md << heading << "\n\n"
     << "Mean over the runs of each scene and method (n runs; std is the sample standard deviation). "
        "Paper: Table 1 and 2 of the HPHS paper. Ratios: distance / HPHS distance and distance / oracle "
        "distance on the same scene (the oracle knows the map: a short viewpoint tour of the ground truth; the "
        "ratio is marked invalid on a scene where an oracle run did not end complete). The oracle stops at 99 % "
        "of the observable area, the other methods at their own end: the last column compares the distance "
        "each had driven when its completion first reached 99 % (summary.json's d99_m), mean against mean, "
        "and then the largest ratio of one seed against the oracle's run of the same seed (- where a run "
        "never reached 99 %).\n\n"
     << "## Table 1\n\n"
     << "| scene | method | n | distance avg (m) | std | exploration rate (m²/m) | time avg (s) | std | "
        "paper distance | paper rate | paper time | distance / HPHS | distance / oracle | distance to 99 % / "
        "oracle's (largest seed) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& sc : scenes) {
    auto mean_distance = [&](const std::string& pl) {
      if (!g[sc].count(pl)) return 0.0;
      std::vector<double> d;
      for (const RunRecord* r : g[sc][pl]) d.push_back(r->distance_m);
      return stats(d).mean;
    };
    const double hphs_dist = mean_distance("hphs"), oracle_dist = mean_distance("oracle");
    // A ratio against an oracle that did not finish is no ratio at all.
    bool oracle_valid = g[sc].count("oracle") > 0;
    if (oracle_valid) {
      for (const RunRecord* r : g[sc]["oracle"]) oracle_valid = oracle_valid && r->status == "complete";
    }
    // Distance to 99 %: every run of the method and of the oracle must have
    // reached it; the largest ratio pairs runs by seed.
    std::map<long, double> oracle_d99;
    std::vector<double> od;
    bool oracle_d99_valid = oracle_valid;
    if (oracle_valid) {
      for (const RunRecord* r : g[sc]["oracle"]) {
        oracle_d99_valid = oracle_d99_valid && r->d99_m > 0;
        oracle_d99[r->seed] = r->d99_m;
        od.push_back(r->d99_m);
      }
    }
    auto d99_ratio = [&](const std::string& pl) -> std::string {
      if (!oracle_d99_valid) return "-";
      std::vector<double> pd;
      double worst = 0.0;
      bool paired = false;
      for (const RunRecord* r : g[sc][pl]) {
        if (r->d99_m < 0) return "-";
        pd.push_back(r->d99_m);
        auto it = oracle_d99.find(r->seed);
        if (it != oracle_d99.end()) {
          worst = std::max(worst, r->d99_m / it->second);
          paired = true;
        }
      }
      return fmt("%.2f", stats(pd).mean / stats(od).mean) + (paired ? " (" + fmt("%.2f", worst) + ")" : "");
    };
    for (const std::string& pl : planners) {
      if (!g[sc].count(pl)) continue;
      std::vector<double> d, t, rate;
      for (const RunRecord* r : g[sc][pl]) {
        d.push_back(r->distance_m);
        t.push_back(r->sim_time_s);
        rate.push_back(r->rate);
      }
      Stats sd = stats(d), st = stats(t), sr = stats(rate);
      md << "| " << sc << " | " << pl << " | " << sd.n << " | " << fmt("%.1f", sd.mean) << " | "
         << fmt("%.1f", sd.std) << " | " << fmt("%.2f", sr.mean) << " | " << fmt("%.1f", st.mean) << " | "
         << fmt("%.1f", st.std) << " | ";
      auto ps = kPaper.find(sc);
      if (ps != kPaper.end() && ps->second.count(pl)) {
        const PaperRow& p = ps->second.at(pl);
        md << fmt("%.1f", p.dist) << " ± " << fmt("%.1f", p.dist_std) << " | " << fmt("%.2f", p.rate) << " | "
           << fmt("%.1f", p.time) << " ± " << fmt("%.1f", p.time_std) << " | ";
      } else {
        md << "- | - | - | ";
      }
      md << (hphs_dist > 0 ? fmt("%.2f", sd.mean / hphs_dist) : std::string("-")) << " | "
         << (!g[sc].count("oracle") || oracle_dist <= 0 ? std::string("-")
                                                         : oracle_valid ? fmt("%.2f", sd.mean / oracle_dist)
                                                                        : std::string("invalid (oracle incomplete)"))
         << " | " << d99_ratio(pl) << " |\n";
    }
  }
  md << "\n## Table 2: average completion\n\n| method |";
  for (const std::string& sc : scenes) md << " " << sc << " | paper |";
  md << "\n|---|";
  for (size_t i = 0; i < scenes.size(); ++i) md << "---|---|";
  md << "\n";
  for (const std::string& pl : planners) {
    md << "| " << pl << " |";
    for (const std::string& sc : scenes) {
      std::vector<double> c;
      for (const RunRecord* r : g[sc][pl]) c.push_back(r->completion);
      md << " " << (c.empty() ? std::string("-") : fmt("%.1f %%", 100.0 * stats(c).mean)) << " |";
      auto ps = kPaper.find(sc);
      md << " "
         << (ps != kPaper.end() && ps->second.count(pl) ? fmt("%.1f %%", 100.0 * ps->second.at(pl).completion)
                                                          : std::string("-"))
         << " |";
    }
    md << "\n";
  }
  // Statuses, so a timeout or a stuck run does not hide in a mean.
  md << "\n## Run statuses\n\n| scene | method | complete | timeout | stuck |\n|---|---|---|---|---|\n";
  for (const std::string& sc : scenes) {
    for (const std::string& pl : planners) {
      if (!g[sc].count(pl)) continue;
      int n[3] = {0, 0, 0};
      for (const RunRecord* r : g[sc][pl]) n[r->status == "complete" ? 0 : r->status == "timeout" ? 1 : 2]++;
      md << "| " << sc << " | " << pl << " | " << n[0] << " | " << n[1] << " | " << n[2] << " |\n";
    }
  }
  return md.str();
}

}  // namespace

RegressionCheck check_regression(const std::vector<RunRecord>& runs, const std::string& path) {
  YAML::Node root = load_yaml_file(path);
  MapReader r(root, path, "");
  std::string note, source;
  r.get("margin_note", &note);  // how the limits were set, for people
  r.get("source", &source);
  // The seeds the limits were made from: only those runs are compared,
  // so a 10-seed reproduction checks like with like.
  std::set<long> seeds;
  YAML::Node seed_list = r.child("seeds");
  if (seed_list) {
    if (!seed_list.IsSequence() || seed_list.size() == 0) r.fail("seeds", "expected a list of seeds");
    for (const auto& sd : seed_list) {
      if (!sd.IsScalar()) r.fail_at(sd, "seeds", "expected a seed");
      try {
        if (!seeds.insert(static_cast<long>(parse_seed(sd.Scalar(), "seeds"))).second) {
          r.fail_at(sd, "seeds", "seed " + sd.Scalar() + " is listed twice");
        }
      } catch (const InputError& e) {
        r.fail_at(sd, "seeds", e.what());
      }
    }
  }
  RegressionCheck out;
  YAML::Node limits = r.child("limits");
  if (!limits || !limits.IsMap()) r.fail("limits", "expected limits: {scene: {planner: {...}}}");
  r.finish();
  MapReader lr(limits, path, "limits");  // rejects a scene given twice
  for (const auto& sc : limits) {
    const std::string scene = sc.first.Scalar();
    MapReader sr = lr.child_map(scene);  // rejects a planner given twice
    for (const auto& pl : sc.second) {
      const std::string planner = pl.first.Scalar();
      MapReader pr = sr.child_map(planner);
      double floor = pr.require_number("completion_floor", Range::closed(0, 1));
      double ceiling = pr.require_number("distance_ceiling_m", Range::positive());
      pr.finish();
      std::vector<double> d;
      for (const RunRecord& run : runs) {
        if (run.scene != scene || run.planner != planner) continue;
        if (!seeds.empty() && !seeds.count(run.seed)) continue;
        d.push_back(run.distance_m);
        ++out.checked;
        if (run.completion < floor) {
          out.problems.push_back(scene + "/" + planner + " seed " + std::to_string(run.seed) + ": completion " +
                                 fmt("%.4f", run.completion) + " below its floor " + fmt("%.4f", floor));
        }
        if (run.status != "complete") {
          out.problems.push_back(scene + "/" + planner + " seed " + std::to_string(run.seed) + ": status " +
                                 run.status);
        }
      }
      if (d.empty()) {
        out.problems.push_back(scene + "/" + planner + ": no runs to check");
        continue;
      }
      if (!seeds.empty() && d.size() != seeds.size()) {
        out.problems.push_back(scene + "/" + planner + ": " + std::to_string(d.size()) + " of the " +
                               std::to_string(seeds.size()) + " seeds the limits were made from");
      }
      double mean = stats(d).mean;
      if (mean > ceiling) {
        out.problems.push_back(scene + "/" + planner + ": mean distance " + fmt("%.1f", mean) +
                               " m above its ceiling " + fmt("%.1f", ceiling) + " m (seeds: " +
                               std::to_string(d.size()) + ")");
      }
    }
    sr.finish();
  }
  lr.finish();
  return out;
}

std::string aggregate(const std::string& dir) {
  std::vector<RunRecord> runs = collect_runs(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    fs::path p = fs::path(dir) / name;
    write_file_atomic(p.string(), text);
    return p.string();
  };
  write("summary.csv", summary_csv(runs));
  return write("table.md", table_markdown(runs));
}

}  // namespace hphs
