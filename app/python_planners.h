// Python planners on the command line: `--planner py:module:Class` (or a
// batch file's `python:` list). The interpreter is loaded only here, from
// the bridge libhphs_python.so (python/cli_bridge.cc), the first time a
// Python planner is named; a run of C++ planners never maps libpython.
#pragma once

#include <string>

namespace hphs {

// The prefix that marks a Python planner's spec in --planner.
constexpr const char* kPythonPlannerPrefix = "py:";
inline bool is_python_planner(const std::string& planner) { return planner.rfind(kPythonPlannerPrefix, 0) == 0; }

// Imports the class of `spec` ("module:Class" or "path/file.py:Class", with
// or without the "py:" prefix) and registers it; returns its registered
// name (the class's `name` attribute, else the class name). Loading the
// same spec again returns the same name. Throws InputError "`what`: ..."
// when the bridge, the hphs_sim package, the module or the class cannot
// be loaded.
std::string load_python_planner(const std::string& spec, const std::string& what);

// Whether this hphs-sim was built with the Python bridge (not under the
// sanitizers or -DHPHS_PYTHON=OFF): without it every py: planner is refused.
bool python_planners_built();

}  // namespace hphs
