// Loading planner plugins (planner/common/plugin.h) into the registry.
#pragma once

#include <string>
#include <vector>

namespace hphs {

// Loads the shared library `file` and adds its planners to
// planner_registry(). Every failure is an InputError "`what`: FILE: why"
// (no such file, not a shared library, no API version or another one, no
// entry point, a planner whose name is taken), and then nothing of the
// plugin is registered. Loading the same file again does nothing. Plugins
// stay loaded until the process ends (their code backs the registry's
// entries).
void load_plugin(const std::string& file, const std::string& what);

// The files loaded so far, absolute, in order.
const std::vector<std::string>& loaded_plugins();

}  // namespace hphs
