#include "app/robot_profile.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "app/derived_params.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

std::string robots_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path() / "configs" / "robots";
    if (fs::is_directory(beside, ec)) return beside.string();
  }
  return HPHS_ROBOTS_DIR;
}

std::vector<std::string> robot_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(robots_dir(), ec)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_robot(const std::string& name_or_path, const std::string& what) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
  std::error_code ec;
  if (is_path) {
    if (!fs::is_regular_file(name_or_path, ec)) throw InputError(what + ": no such robot preset file: " + name_or_path);
    return name_or_path;
  }
  const fs::path file = fs::path(robots_dir()) / (name_or_path + ".yaml");
  if (name_or_path.empty() || !fs::is_regular_file(file, ec)) {
    std::string known;
    for (const std::string& n : robot_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(what + ": unknown robot '" + name_or_path + "' (available: " + known +
                     "; or the path of a preset file)");
  }
  return file.string();
}

void ConfigSources::set_by_flag(const std::string& key) {
  explicit_keys.insert(key);
  derived.erase(std::remove(derived.begin(), derived.end(), key), derived.end());
}

RunConfig load_run_config(const std::string& robot, const std::vector<std::string>& configs, ConfigSources* s,
                          double scene_area_m2) {
  RunConfig c;
  std::vector<std::string> files;
  if (!robot.empty()) {
    s->robot_file = resolve_robot(robot, "--robot");
    s->robot = fs::path(s->robot_file).stem().string();
    files.push_back(s->robot_file);
  }
  s->files = configs;
  files.insert(files.end(), configs.begin(), configs.end());
  for (const std::string& f : files) {
    apply_config_file(f, &c, false);
    const std::set<std::string> keys = yaml_key_paths(f);
    s->explicit_keys.insert(keys.begin(), keys.end());
    s->derived = derive_parameters(&c, s->explicit_keys, scene_area_m2);
    validate_config(c, f);
  }
  if (files.empty()) {
    s->derived = derive_parameters(&c, s->explicit_keys, scene_area_m2);
  }
  if (robot.empty()) {
    for (const std::string& k : s->explicit_keys) {
      if (k.rfind("robot.", 0) == 0 || k.rfind("lidar.", 0) == 0) s->robot = "custom";
    }
  }
  return c;
}

namespace {

// The recorded config as a config file, one key a line, each derived value
// with its rule in a comment.
void emit_section(const YAML::Node& node, const std::string& prefix, int depth,
                  const std::map<std::string, std::string>& derived, std::string* out) {
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string dotted = prefix + key;
    std::string body = std::string(2 * depth, ' ') + key + ":";
    if (kv.second.IsMap()) {
      *out += body + "\n";
      emit_section(kv.second, dotted + ".", depth + 1, derived, out);
      continue;
    }
    if (kv.second.IsSequence()) {
      std::string list;
      for (const auto& item : kv.second) list += (list.empty() ? "" : ", ") + item.Scalar();
      body += " [" + list + "]";
    } else {
      body += " " + kv.second.Scalar();
    }
    auto it = derived.find(dotted);
    if (it != derived.end()) body += std::string(body.size() < 44 ? 44 - body.size() : 1, ' ') + "# derived " + it->second;
    *out += body + "\n";
  }
}

}  // namespace

std::string config_used_yaml(const RunConfig& c, const ConfigSources& s) {
  std::map<std::string, std::string> derived;
  for (const DerivedRule& r : derived_rules()) {
    if (std::find(s.derived.begin(), s.derived.end(), r.key) != s.derived.end()) derived[r.key] = r.rule;
  }
  std::string out = "# The values this run used (hphs-sim run): every option, those derived from the robot\n"
                    "# and the sensor marked with their rule (app/derived_params.h). Loads as a --config file.\n"
                    "# robot: " + s.robot + (s.robot_file.empty() ? "" : " (" + s.robot_file + ")") + "\n";
  for (const std::string& f : s.files) out += "# config: " + f + "\n";
  emit_section(record_config(c), "", 0, derived, &out);
  return out;
}

}  // namespace hphs
