// libhphs_python.so: the embedded interpreter for `hphs-sim run --planner
// py:module:Class`. hphs-sim loads it (app/python_planners.cc) only when a
// Python planner is asked for, so the C++-only program never maps
// libpython. It starts the interpreter, imports the hphs_sim package from
// `package_dir`, and lets it import the planner's class and register it
// (python/py_planner.h) in the process's one planner registry.
#include <pybind11/embed.h>

#include <cstdio>
#include <string>

namespace py = pybind11;

extern "C" __attribute__((visibility("default"))) int hphs_python_bridge_version() { return 1; }

// Registers the planner of `spec` ("module:Class" or "path/file.py:Class");
// on success *name is its registered name, else *error says why (an
// import's traceback is printed to stderr first).
extern "C" __attribute__((visibility("default"))) void hphs_python_load(const std::string* spec,
                                                                       const std::string* package_dir,
                                                                       std::string* name, std::string* error) {
  if (!Py_IsInitialized()) {
    // Signals stay hphs-sim's (SIGINT ends a run as "interrupted").
    py::initialize_interpreter(false);
  }
  py::object input_error;
  try {
    py::module_ sys = py::module_::import("sys");
    py::list path = sys.attr("path");
    // The planner's module is found like `python3 -m`'s: from the current folder first.
    path.insert(0, *package_dir);
    path.insert(0, "");
    py::module_ hs = py::module_::import("hphs_sim");
    input_error = hs.attr("InputError");
    hs.attr("_core").attr("_set_print_tracebacks")(true);
    *name = hs.attr("_load_spec")(*spec).cast<std::string>();
  } catch (py::error_already_set& e) {
    if (input_error && e.matches(input_error)) {
      // Ours (no such module or class, a name taken): the message says it all.
      *error = py::str(e.value()).cast<std::string>();
      return;
    }
    // Anything else (an error inside the module, hphs_sim not importable)
    // shows its traceback.
    std::fflush(stdout);
    std::fprintf(stderr, "hphs-sim: loading the Python planner %s raised:\n", spec->c_str());
    e.restore();
    PyErr_Print();
    *error = "cannot load the Python planner (the traceback is above)";
  }
}
