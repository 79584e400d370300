// Parameters that follow the robot and its sensor.
//
// Many navigation, planner and oracle values are lengths, speeds or
// patience windows that only make sense for one body and one sensor: a
// 0.35 m lethal radius around a 0.1 m robot, a 10 m HPHS range cap on a
// 3.5 m LiDAR, 30 s of patience for a robot that drives 6 m in them. Each
// rule here computes one such value from the robot (robot.*), the sensor
// (lidar.*) and the mapping range, unless the user's files set the key
// explicitly. The rules are chosen so that for the paper's robot (the
// compiled-in defaults: 0.3 m, 2 m/s, 16-channel 30 m LiDAR, 10 m mapping
// range) every derived value equals its default exactly, and the paper's
// figures do not move. configs/*.yaml name each derived key's rule.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "app/config.h"

namespace hphs {

struct DerivedRule {
  std::string key;   // dotted key path as in the YAML files, e.g. "hphs.lidar.max_range_m"
  std::string rule;  // the rule in words, e.g. "= E (the effective mapping range)"
};

// Every rule, in the order it is applied (later rules read earlier results).
const std::vector<DerivedRule>& derived_rules();

// The dotted paths of every leaf key a YAML config file sets ("a.b.c" for
// a: {b: {c: 1}}); a list counts as a leaf. Throws InputError for a file
// that is not YAML or not a mapping.
std::set<std::string> yaml_key_paths(const std::string& file);

// Applies every rule whose key is not in `explicit_keys` to *config and
// returns those keys, in rule order. Idempotent: a second call with the
// same explicit keys changes nothing. `scene_area_m2` is the area of the
// scene's bounding box (World::bounds().area()), which the run's time
// limits grow with; 0 when the scene is not known yet (the floors apply).
std::vector<std::string> derive_parameters(RunConfig* config, const std::set<std::string>& explicit_keys,
                                           double scene_area_m2 = 0.0);

// The range the map is built to: the mapper's range, capped by the sensor's.
double effective_range_m(const RunConfig& config);

}  // namespace hphs
