#include "sim/truth/import/scene.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "sim/truth/import/map_server.h"
#include "sim/truth/import/sdf.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

SceneFormat scene_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".world" || ext == ".sdf") return SceneFormat::kSdf;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    const std::filesystem::path dir(path);
    if (std::filesystem::exists(dir / "model.config", ec) || std::filesystem::exists(dir / "model.sdf", ec)) {
      return SceneFormat::kSdf;
    }
    throw InputError(path + ": a folder, but not a Gazebo model folder (no model.config nor model.sdf)");
  }
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  return is_map_server_yaml(path) ? SceneFormat::kMapServer : SceneFormat::kWorldYaml;
}

World load_scene(const std::string& path, const std::optional<Pose2>& start) {
  SceneOptions o;
  o.start = start;
  return load_scene(path, o);
}

World load_scene(const std::string& path, const SceneOptions& options, std::vector<std::string>* notes) {
  const std::optional<Pose2>& start = options.start;
  World w;
  switch (scene_format(path)) {
    case SceneFormat::kSdf: {
      SdfOptions sdf;
      sdf.model_paths = options.model_paths;
      w = load_sdf(path, sdf, notes);
      break;
    }
    case SceneFormat::kMapServer:
      w = world_from_map(read_map_server(path));
      break;
    case SceneFormat::kWorldYaml:
      if (!start) return load_world(path);  // validated by the loader
      w = load_world(path);
      break;
  }
  if (start) w.start = *start;
  validate_world(w, start ? path + " with --start" : path);
  return w;
}

Pose2 parse_start(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    char* end = nullptr;
    double d = std::strtod(tok.c_str(), &end);
    if (tok.empty() || *end != '\0' || !std::isfinite(d)) {
      throw InputError(what + ": '" + text + "' is not x,y or x,y,yaw (finite numbers: m, m, rad)");
    }
    v.push_back(d);
  }
  if (v.size() != 2 && v.size() != 3) throw InputError(what + ": '" + text + "' is not x,y or x,y,yaw");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

}  // namespace hphs
