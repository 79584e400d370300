// The plugin API: a planner compiled outside hphs-sim, as a shared library,
// loaded with `hphs-sim run --plugin FILE.so --planner NAME` (or a batch
// file's `plugins:` list). README "Writing a planner" walks through one;
// examples/cpp_planner/ is a complete one.
//
// A plugin defines its planner (planner/common/planner.h), its options and their
// reader, and registers them from one entry point:
//
//   void register_planners(hphs::PluginRegistrar& r) {
//     r.add(hphs::PlannerDef<MyOptions>{"mine", "what it does", hphs::kPluginRank, {}, "", {}, read_mine, make_mine});
//   }
//   HPHS_PLUGIN(register_planners)
//
// HPHS_PLUGIN exports the two C symbols hphs-sim looks for: the API version
// the plugin was compiled against and the registration entry point. A
// library with another version, without the entry point, with a planner
// whose name is taken (a built-in planner's, or another plugin's) is
// refused, naming the file, before anything runs.
#pragma once

#include <utility>
#include <vector>

#include "planner/common/registry.h"

// The version of everything a plugin shares with hphs-sim: the Planner
// interface and its input (planner/common/planner.h), the registry's entry and
// context (planner/common/registry.h), and the types and helpers they reach (map,
// scan, costmap, options structs). Raised whenever one of them changes.
#define HPHS_PLUGIN_API_VERSION 3  // 2: PlannerDecision::Kind::kFail; 3: PlannerDecision::tolerance_m

namespace hphs {

// What a plugin's entry point registers into. hphs-sim checks and adds the
// planners once the entry point has returned, all or none.
class PluginRegistrar {
 public:
  void add(PlannerEntry entry) { entries_.push_back(std::move(entry)); }
  template <class Options>
  void add(PlannerDef<Options> def) {
    add(planner_entry(std::move(def)));
  }
  std::vector<PlannerEntry>& entries() { return entries_; }

 private:
  std::vector<PlannerEntry> entries_;
};

}  // namespace hphs

// The names hphs-sim looks up in a plugin (dlsym).
#define HPHS_PLUGIN_VERSION_SYMBOL "hphs_plugin_api_version"
#define HPHS_PLUGIN_ENTRY_SYMBOL "hphs_plugin_register"

// Defines the plugin's exported symbols; `register_function` is a
// void(hphs::PluginRegistrar&).
#define HPHS_PLUGIN(register_function)                                                         \
  extern "C" __attribute__((visibility("default"))) int hphs_plugin_api_version() {            \
    return HPHS_PLUGIN_API_VERSION;                                                            \
  }                                                                                            \
  extern "C" __attribute__((visibility("default"))) void hphs_plugin_register(::hphs::PluginRegistrar* r) { \
    register_function(*r);                                                                     \
  }
