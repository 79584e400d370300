// Robot presets and the one way a run's configuration is put together.
//
// A preset is a config file under configs/robots/ (robot: and lidar:
// sections, each value with its source); its name is the file's stem.
// --robot NAME picks configs/robots/NAME.yaml, --robot PATH any file.
// A run's configuration is: the compiled-in defaults (the paper's robot),
// then the preset, then each --config file in order, and after each file
// the robot-dependent values the user did not set explicitly are derived
// again (app/derived_params.h) before the cross-option checks.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "app/config.h"

namespace hphs {

// The folder of the shipped presets: configs/robots/ beside the program's
// build folder, else the source tree's.
std::string robots_dir();
// The shipped presets' names, sorted.
std::vector<std::string> robot_names();
// The preset file for a name (configs/robots/NAME.yaml) or a path (anything
// with a '/' or ending in .yaml). Throws InputError naming `what` (the
// flag or key); an unknown name lists the available ones.
std::string resolve_robot(const std::string& name_or_path, const std::string& what);

// Where a run's values came from.
struct ConfigSources {
  std::string robot = "paper";  // the preset's name; "paper" without one, "custom" if files change robot/lidar
  std::string robot_file;       // the preset file, or empty
  std::vector<std::string> files;         // the --config files, in order
  std::set<std::string> explicit_keys;    // every dotted key the preset and the files set
  std::vector<std::string> derived;       // the keys derive_parameters() set, in rule order
  // A flag that set a key (--max-time: sim.max_time_s): explicit from now on.
  void set_by_flag(const std::string& key);
};

// The configuration of a run (see above). `robot` is a name, a path or
// empty; `scene_area_m2` the scene's bounding-box area (World::bounds().area()), which
// the time limits follow, or 0 before a scene is known. Throws InputError
// naming the file, line and key.
RunConfig load_run_config(const std::string& robot, const std::vector<std::string>& configs,
                          ConfigSources* sources, double scene_area_m2 = 0.0);

// The values a run used, as a config file that loads back to the same
// values (config_used.yaml): every option, one per line, derived values
// marked with their rule; a header names the robot and the files. The
// same configuration gives the same bytes.
std::string config_used_yaml(const RunConfig& config, const ConfigSources& sources);

}  // namespace hphs
