// One entry point for every scene format --world accepts:
//   *.world, *.sdf         Gazebo SDF world or model (sim/truth/import/sdf.h)
//   a folder               a Gazebo model folder (model.config or model.sdf)
//   *.yaml with `image:`   ROS map_server map (sim/truth/import/map_server.h)
//   other *.yaml           the project's world format (sim/truth/world.h)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/truth/world.h"

namespace hphs {

enum class SceneFormat { kWorldYaml, kMapServer, kSdf };

SceneFormat scene_format(const std::string& path);

struct SceneOptions {
  std::optional<Pose2> start;            // replaces the file's (or the automatic) start
  std::vector<std::string> model_paths;  // --model-path: searched first for model:// (SDF)
};

// Loads and validates a scene. What an import skipped is appended to
// `notes`, one line each (null: printed to stderr as "hphs-sim: note:").
// Throws InputError naming file, line and key.
World load_scene(const std::string& path, const SceneOptions& options, std::vector<std::string>* notes = nullptr);
World load_scene(const std::string& path, const std::optional<Pose2>& start = std::nullopt);

// Parses "x,y" or "x,y,yaw" (m, m, rad); throws InputError naming `what`.
Pose2 parse_start(const std::string& text, const std::string& what);

}  // namespace hphs
