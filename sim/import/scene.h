// One entry point for every scene format --world accepts:
//   *.world, *.sdf         Gazebo SDF (sim/import/sdf.h)
//   *.yaml with `image:`   ROS map_server map (sim/import/map_server.h)
//   other *.yaml           the project's world format (sim/world.h)
#pragma once

#include <optional>
#include <string>

#include "sim/world.h"

namespace hphs {

enum class SceneFormat { kWorldYaml, kMapServer, kSdf };

SceneFormat scene_format(const std::string& path);

// Loads and validates a scene; `start` replaces the file's (or the
// automatic) start. Throws InputError naming file, line and key.
World load_scene(const std::string& path, const std::optional<Pose2>& start = std::nullopt);

// Parses "x,y" or "x,y,yaw" (m, m, rad); throws InputError naming `what`.
Pose2 parse_start(const std::string& text, const std::string& what);

}  // namespace hphs
