// The planner registry: every planner hphs-sim can run, built in or loaded
// from a plugin (planner/common/plugin.h), with its name, its options (defaults in
// code, a strict YAML reader, validation) and its factory.
//
// A built-in planner registers itself beside its definition with
// HPHS_REGISTER_PLANNER (planner/frontier/registration.cc is the smallest);
// a plugin does the same from its entry point. `--planner` help, config
// parsing (a top-level key per planner name), batch files, the tables'
// order and the test that shipped configs hold the defaults all read this
// registry; no other list of planner names exists.
#pragma once

#include <any>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

#include "planner/common/frontier_rules.h"
#include "planner/navigation/navigation.h"
#include "planner/common/planner.h"
#include "sim/core/robot_options.h"
#include "sim/core/scan.h"
#include "sim/mapping/mapper.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

class GroundTruth;

// What a factory may read besides its own options: the run's robot, sensor,
// mapper and navigation (for parameters derived from them), and the shared
// phantom-frontier rule, which every planner applies. Pointers are never
// null and outlive the planner's construction only (copy what you keep).
struct PlannerContext {
  const RobotOptions* robot = nullptr;
  const LidarOptions* lidar = nullptr;
  const MapperOptions* mapper = nullptr;
  const NavigationOptions* navigation = nullptr;
  PhantomOptions phantom;
  // The simulated truth. Only the oracle reads it: a planner that does is
  // not exploring. Outlives the planner.
  const GroundTruth* truth = nullptr;
};

// A labelled configuration of a planner that the tables list right after it
// (hphs_tour is HPHS with configs/hphs_tour.yaml); batch files give the
// label and the configs.
struct PlannerVariant {
  std::string label;
  std::string summary;
};

// Ranges the options readers share: durations up to one simulated day,
// sensor ranges up to 300 m (the longest-range LiDARs).
inline const Range kDurationRange{0.0, 86400.0, true};
inline const Range kSensorRange{0.0, 300.0, true};

// Built-in planners order the tables by rank (hphs 10 ... oracle 90);
// plugins come after them, by name.
constexpr int kPluginRank = 1000;

// One planner, type-erased. Built with planner_entry() from a typed
// PlannerDef; the registry fills `origin`.
struct PlannerEntry {
  std::string name;
  std::string summary;  // one line for --help and `hphs-sim planners`
  int rank = kPluginRank;
  std::vector<PlannerVariant> variants;
  // A shipped config file (repository-relative) whose section for this
  // planner holds the defaults in code; the tests check it. "" for none.
  std::string defaults_file;
  std::any defaults;
  // Reads the planner's section over *options (an any holding the type of
  // `defaults`); throws InputError naming file, line and key.
  std::function<void(MapReader&, std::any*)> read;
  std::function<std::unique_ptr<Planner>(const std::any& options, const PlannerContext&)> make;
  std::string origin;  // "built-in" or the plugin's file
};

// A planner's definition with its options type, Box2D-"Def" style: fill
// the fields and give it to planner_entry().
template <class Options>
struct PlannerDef {
  std::string name;
  std::string summary;
  int rank = kPluginRank;
  std::vector<PlannerVariant> variants;
  std::string defaults_file;
  Options defaults{};
  // Reads every key of the planner's section with its range, calls
  // r.finish(), then checks cross-key rules with r.fail(key, why). Keys
  // left out keep their value. The same function, run through
  // MapReader::recorder(), lists the options (so read every key you have,
  // unconditionally, or guard a section with r.has()).
  std::function<void(MapReader& r, Options* o)> read;
  std::function<std::unique_ptr<Planner>(const Options& o, const PlannerContext& context)> make;
};

template <class Options>
PlannerEntry planner_entry(PlannerDef<Options> def) {
  PlannerEntry e;
  e.name = std::move(def.name);
  e.summary = std::move(def.summary);
  e.rank = def.rank;
  e.variants = std::move(def.variants);
  e.defaults_file = std::move(def.defaults_file);
  e.defaults = std::move(def.defaults);
  e.read = [read = std::move(def.read)](MapReader& r, std::any* o) { read(r, std::any_cast<Options>(o)); };
  e.make = [make = std::move(def.make)](const std::any& o, const PlannerContext& c) {
    return make(std::any_cast<const Options&>(o), c);
  };
  return e;
}

class PlannerRegistry {
 public:
  // Adds a planner. Throws InputError for a name that is not a folder name
  // (runs are filed by it), that a registered planner or label holds, or
  // an entry without reader, factory or defaults.
  void add(PlannerEntry entry);
  // The checks of add(), without adding.
  void check(const PlannerEntry& entry) const;

  // nullptr when unknown.
  const PlannerEntry* find(const std::string& name) const;
  // Throws InputError "`what`: unknown planner 'x' (known: a, b, c)".
  const PlannerEntry& require(const std::string& name, const std::string& what) const;

  // Every planner, by rank then name.
  std::vector<const PlannerEntry*> entries() const;
  std::vector<std::string> names() const;
  // The tables' order: each planner's name followed by its variants' labels.
  std::vector<std::string> table_order() const;
  // "hphs, frontier, tdle, tare, oracle"
  std::string names_text() const;

  // A planner's options with their current values, as YAML under its name
  // (MapReader::recorder). Throws InputError for an unknown name.
  std::string options_yaml(const std::string& name, const std::any& options) const;

 private:
  std::vector<std::unique_ptr<PlannerEntry>> entries_;  // stable addresses
};

// The process's registry: the built-in planners, and the plugins loaded so far.
PlannerRegistry& planner_registry();

// The options of every registered planner for one run: the defaults until a
// config file's section (or code) changes them. Copyable.
class PlannerOptionsSet {
 public:
  // The planner's options, created from its defaults on first use. Throws
  // InputError for an unknown name; asserts the type.
  std::any& get(const std::string& name);
  const std::any& get(const std::string& name) const;

  template <class Options>
  Options& as(const std::string& name) {
    return *checked<Options>(&get(name), name);
  }
  template <class Options>
  const Options& as(const std::string& name) const {
    return *checked<Options>(const_cast<std::any*>(&get(name)), name);
  }

 private:
  template <class Options>
  static Options* checked(std::any* a, const std::string& name) {
    Options* o = std::any_cast<Options>(a);
    if (o == nullptr) throw_type_mismatch(name, typeid(Options).name(), a->type().name());
    return o;
  }
  [[noreturn]] static void throw_type_mismatch(const std::string& name, const char* wanted, const char* held);
  std::map<std::string, std::any> values_;  // node-based: references stay valid
};

namespace registry_detail {
struct Registration {
  explicit Registration(PlannerEntry entry);
};
// While a plugin loads, HPHS_REGISTER_PLANNER in its code lands here (and
// is checked with its entry point's planners) instead of in the registry.
void capture_registrations(std::vector<PlannerEntry>* into);
}  // namespace registry_detail

}  // namespace hphs

#define HPHS_REGISTRY_CAT2(a, b) a##b
#define HPHS_REGISTRY_CAT(a, b) HPHS_REGISTRY_CAT2(a, b)
// Registers a built-in planner when the library loads; `entry` is an
// expression giving a PlannerEntry (planner_entry(PlannerDef<...>{...})).
#define HPHS_REGISTER_PLANNER(entry)                                                                    \
  namespace {                                                                                           \
  const ::hphs::registry_detail::Registration HPHS_REGISTRY_CAT(hphs_registration_, __LINE__){(entry)}; \
  }
