#include "app/plugins.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>

#include "planner/common/plugin.h"
#include "planner/common/registry.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

std::vector<std::string>& loaded() {
  static std::vector<std::string> files;
  return files;
}

std::string last_dl_error() {
  const char* e = dlerror();
  return e ? e : "unknown error";
}

}  // namespace

const std::vector<std::string>& loaded_plugins() { return loaded(); }

void load_plugin(const std::string& file, const std::string& what) {
  const std::string at = what + ": " + file + ": ";
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(at + "no such file");
  if (fs::is_directory(file, ec)) throw InputError(at + "is a folder, not a shared library");
  const std::string path = fs::canonical(file, ec).string();
  if (ec) throw InputError(at + "cannot resolve the path (" + ec.message() + ")");
  if (std::find(loaded().begin(), loaded().end(), path) != loaded().end()) return;

  // RTLD_NOW: a symbol the library needs and hphs-sim lacks is an error
  // now, naming it, not a crash in the middle of a run.
  std::vector<PlannerEntry> entries;
  registry_detail::capture_registrations(&entries);
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  registry_detail::capture_registrations(nullptr);
  if (lib == nullptr) throw InputError(at + "not a loadable shared library (" + last_dl_error() + ")");
  // A refused library registers nothing (its static registrations were
  // captured, never registered). It stays mapped: the entries it made hold
  // its code until they are destroyed, and the process ends soon after.
  auto refuse = [&](const std::string& why) { throw InputError(at + why); };
  dlerror();
  auto version = reinterpret_cast<int (*)()>(dlsym(lib, HPHS_PLUGIN_VERSION_SYMBOL));
  if (version == nullptr) {
    refuse("not an hphs-sim plugin: it exports no " HPHS_PLUGIN_VERSION_SYMBOL
           "() (declare its entry point with HPHS_PLUGIN from planner/common/plugin.h)");
  }
  const int v = version();
  if (v != HPHS_PLUGIN_API_VERSION) {
    refuse("built against plugin API version " + std::to_string(v) + ", but this hphs-sim loads version " +
           std::to_string(HPHS_PLUGIN_API_VERSION) + "; rebuild the plugin against this hphs-sim's headers");
  }
  auto entry = reinterpret_cast<void (*)(PluginRegistrar*)>(dlsym(lib, HPHS_PLUGIN_ENTRY_SYMBOL));
  if (entry == nullptr) {
    refuse("not an hphs-sim plugin: it exports no registration entry point " HPHS_PLUGIN_ENTRY_SYMBOL
           "() (declare it with HPHS_PLUGIN from planner/common/plugin.h)");
  }
  PluginRegistrar registrar;
  try {
    entry(&registrar);
  } catch (const std::exception& e) {
    refuse(std::string("its registration failed: ") + e.what());
  }
  for (PlannerEntry& e : registrar.entries()) entries.push_back(std::move(e));
  if (entries.empty()) refuse("registers no planner");
  // All or none: every planner is checked, against the registry and each
  // other, before the first is added.
  for (size_t i = 0; i < entries.size(); ++i) {
    entries[i].origin = path;
    try {
      planner_registry().check(entries[i]);
    } catch (const InputError& e) {
      std::string m = e.what();
      refuse(m.substr(std::min(m.size(), path.size() + 2)));  // drop the path check() put first
    }
    for (size_t j = 0; j < i; ++j) {
      if (entries[j].name == entries[i].name) refuse("registers planner '" + entries[i].name + "' twice");
    }
  }
  for (PlannerEntry& e : entries) planner_registry().add(std::move(e));
  loaded().push_back(path);
}

}  // namespace hphs
