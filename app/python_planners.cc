#include "app/python_planners.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

using LoadFn = void (*)(const std::string*, const std::string*, std::string*, std::string*);

struct Bridge {
  LoadFn load = nullptr;
  std::string package_dir;
};

// The bridge and the package beside this hphs-sim: installed (bin/ ->
// lib/hphs_sim/, lib/python3/dist-packages/), else the build tree's.
const Bridge& bridge(const std::string& what) {
  static Bridge b;
  if (b.load != nullptr) return b;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<std::pair<std::string, std::string>> tried;  // (bridge, package folder)
  if (const char* env = std::getenv("HPHS_PYTHON_BRIDGE")) {
    const char* pkg = std::getenv("HPHS_PYTHON_PACKAGE_DIR");
    tried.push_back({env, pkg ? pkg : ""});
  }
#ifdef HPHS_INSTALLED_PYTHON_BRIDGE
  if (!ec) {
    tried.push_back({(exe.parent_path() / HPHS_INSTALLED_PYTHON_BRIDGE).lexically_normal().string(),
                     (exe.parent_path() / HPHS_INSTALLED_PYTHON_PACKAGE_DIR).lexically_normal().string()});
  }
#endif
#ifdef HPHS_PYTHON_BRIDGE_PATH
  tried.push_back({HPHS_PYTHON_BRIDGE_PATH, HPHS_PYTHON_PACKAGE_PATH});  // the build tree's
#endif
  std::string where;
  for (const auto& [lib_path, pkg] : tried) {
    where += (where.empty() ? "" : ", ") + lib_path;
    if (!fs::exists(lib_path, ec)) continue;
    // RTLD_GLOBAL: libpython's symbols must be visible to the extension
    // modules the interpreter loads (numpy, hphs_sim._core).
    void* lib = dlopen(lib_path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (lib == nullptr) throw InputError(what + ": cannot load " + lib_path + " (" + dlerror() + ")");
    auto version = reinterpret_cast<int (*)()>(dlsym(lib, "hphs_python_bridge_version"));
    auto load = reinterpret_cast<LoadFn>(dlsym(lib, "hphs_python_load"));
    if (version == nullptr || load == nullptr || version() != 1) {
      throw InputError(what + ": " + lib_path + " is not this hphs-sim's Python bridge");
    }
    b.load = load;
    b.package_dir = pkg;
    return b;
  }
  if (where.empty()) {
    throw InputError(what + ": this hphs-sim was built without Python planners (they need python3-dev and "
                     "pybind11-dev, and are left out under HPHS_SANITIZE or with -DHPHS_PYTHON=OFF)");
  }
  throw InputError(what + ": Python planners need libhphs_python.so, which is not there (looked in " + where + ")");
}

}  // namespace

std::string load_python_planner(const std::string& spec, const std::string& what) {
  static std::map<std::string, std::string> loaded;
  const std::string bare = is_python_planner(spec) ? spec.substr(3) : spec;
  auto it = loaded.find(bare);
  if (it != loaded.end()) return it->second;
  const Bridge& b = bridge(what);
  std::string name, error;
  b.load(&bare, &b.package_dir, &name, &error);
  if (!error.empty()) throw InputError(what + ": " + kPythonPlannerPrefix + bare + ": " + error);
  loaded[bare] = name;
  return name;
}

bool python_planners_built() {
#if defined(HPHS_PYTHON_BRIDGE_PATH) || defined(HPHS_INSTALLED_PYTHON_BRIDGE)
  return true;
#else
  return false;
#endif
}

}  // namespace hphs
