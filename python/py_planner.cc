#include "python/py_planner.h"

#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "planner/common/registry.h"
#include "sim/core/yaml_reader.h"

namespace py = pybind11;

namespace hphs {

bool PyPlanner::print_tracebacks = false;

namespace {

int8_t mirror_value(CellState s) { return s == CellState::kFree ? 0 : (s == CellState::kOccupied ? 100 : -1); }

}  // namespace

void MapMirror::rebuild(const OccupancyGrid& map) {
  if (map.generation() != generation_ || !buffer_ || width_ != map.width() || height_ != map.height()) {
    // A new buffer: views of the old one stay valid, frozen at this moment.
    width_ = map.width();
    height_ = map.height();
    buffer_ = py::array_t<int8_t>({height_, width_});
    generation_ = map.generation();
  }
  int8_t* d = buffer_.mutable_data();
  const int n = width_ * height_;
  for (int i = 0; i < n; ++i) d[i] = mirror_value(map.state_at(i));
}

void MapMirror::update(const OccupancyGrid& map, const std::vector<CellChange>* changes, size_t scans) {
  if (buffer_ && map.generation() == generation_ && scans == scans_) return;
  if (!buffer_ || map.generation() != generation_ || changes == nullptr || scans != scans_ + 1) {
    rebuild(map);
  } else {
    int8_t* d = buffer_.mutable_data();
    for (const CellChange& c : *changes) {
      if (map.contains(c.cell)) d[map.index(c.cell)] = mirror_value(c.after);
    }
  }
  scans_ = scans;
}

py::array MapMirror::view() const {
  py::array v(py::dtype::of<int8_t>(), {height_, width_}, {}, buffer_.data(), buffer_);
  py::detail::array_proxy(v.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return v;
}

py::array_t<float> costmap_copy(const Costmap& costmap, const OccupancyGrid& map) {
  py::array_t<float> out({map.height(), map.width()});
  float* d = out.mutable_data();
  const int n = map.width() * map.height();
  for (int i = 0; i < n; ++i) {
    d[i] = costmap.lethal_at(i) ? std::numeric_limits<float>::infinity() : costmap.extra_cost_at(i);
  }
  return out;
}

PyPlanner::PyPlanner(py::object instance, std::string name) : instance_(std::move(instance)), name_(std::move(name)) {}

PyPlanner::~PyPlanner() {
  if (!Py_IsInitialized()) {
    instance_.release();  // the interpreter is gone with its objects
    return;
  }
  py::gil_scoped_acquire gil;
  instance_ = py::object();
  error_.reset();
}

namespace {

py::array_t<float> float_copy(const std::vector<float>& v, std::vector<ssize_t> shape) {
  py::array_t<float> a(shape);
  std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(float));
  return a;
}

// Turns plan()'s answer into a decision; throws py::type_error naming what
// it got.
PlannerDecision decision_of(const py::handle& r, const std::string& name) {
  if (r.is_none()) return PlannerDecision::keep();
  if (py::isinstance<py::str>(r)) {
    const std::string s = r.cast<std::string>();
    if (s == "done") return PlannerDecision::done();
    throw py::type_error("planner '" + name + "': plan() returned the string '" + s + "'; the only string is 'done'");
  }
  bool look = false;
  double tolerance = 0.0;
  py::object goal = py::reinterpret_borrow<py::object>(r);
  if (py::isinstance<py::dict>(r)) {
    py::dict d = py::reinterpret_borrow<py::dict>(r);
    if (!d.contains("goal")) throw py::type_error("planner '" + name + "': plan() returned a dict without 'goal'");
    goal = d["goal"];
    if (d.contains("look")) look = py::cast<bool>(d["look"]);
    if (d.contains("tolerance")) {
      tolerance = py::cast<double>(d["tolerance"]);
      if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
        throw py::value_error("planner '" + name + "': plan()'s 'tolerance' must be a positive number of metres");
      }
    }
  }
  if (!py::isinstance<py::sequence>(goal) || py::len(goal) != 2) {
    throw py::type_error("planner '" + name + "': plan() must return (x, y), {'goal': (x, y)}, None or 'done', not " +
                         std::string(py::str(py::type::of(goal))));
  }
  py::sequence g = py::reinterpret_borrow<py::sequence>(goal);
  const Vec2 p{py::cast<double>(g[0]), py::cast<double>(g[1])};
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    throw py::value_error("planner '" + name + "': plan() returned a goal that is not finite");
  }
  PlannerDecision decision = look ? PlannerDecision::look_at(p) : PlannerDecision::go(p);
  decision.tolerance_m = tolerance;
  return decision;
}

}  // namespace

PlannerDecision PyPlanner::plan(const PlannerInput& in) {
  if (error_ || failed_) return PlannerDecision::fail();
  py::gil_scoped_acquire gil;
  ++cycles_;
  const OccupancyGrid& map = *in.map;
  mirror_.update(map, mirror_.generation() == map.generation() ? in.changes : nullptr, cycles_);
  Observation obs;
  obs.map = mirror_.view();
  obs.origin = py::make_tuple(map.origin_x() * map.resolution(), map.origin_y() * map.resolution());
  obs.resolution = py::float_(map.resolution());
  py::array_t<double> pose(3);
  pose.mutable_data()[0] = in.pose.x;
  pose.mutable_data()[1] = in.pose.y;
  pose.mutable_data()[2] = in.pose.yaw;
  obs.pose = pose;
  obs.scan = float_copy(in.scan->range_m, {in.scan->channels(), in.scan->columns()});
  obs.scan_2d = float_copy(in.scan->band_range_m, {in.scan->columns()});
  py::list events;
  for (const NavEvent& e : in.events) {
    events.append(py::make_tuple(e.kind == NavEvent::Kind::kReached ? "reached" : "unreachable",
                                 py::make_tuple(e.goal.x, e.goal.y)));
  }
  obs.events = events;
  obs.time_s = in.time_s;
  obs.navigating = in.navigating;
  obs.costmap = in.costmap;
  obs.grid = in.map;
  py::object handle = py::cast(std::move(obs));
  Observation* held = handle.cast<Observation*>();
  PlannerDecision d;
  try {
    d = decision_of(instance_.attr("plan")(handle), name_);
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
  } catch (const py::builtin_exception& e) {
    // decision_of's own TypeError or ValueError, its message already
    // naming the planner.
    e.set_error();
    error_.emplace();
  } catch (const std::exception& e) {
    // A cast of the answer failed: a TypeError of its own.
    PyErr_SetString(PyExc_TypeError, ("planner '" + name_ + "': " + e.what()).c_str());
    error_.emplace();
  }
  // The planner may keep obs: the costmap it points to is not its to follow later.
  held->costmap = nullptr;
  held->grid = nullptr;
  if (!error_) return d;
  failed_ = true;
  if (print_tracebacks) {
    std::fflush(stdout);
    std::fprintf(stderr, "hphs-sim: planner '%s' raised in plan() at t=%.1f s:\n", name_.c_str(), in.time_s);
    error_->restore();
    error_.reset();
    PyErr_Print();
  }
  return PlannerDecision::fail();
}

PlannerDebug PyPlanner::debug() const {
  PlannerDebug out;
  if (!Py_IsInitialized()) return out;
  py::gil_scoped_acquire gil;
  if (!py::hasattr(instance_, "debug")) return out;
  try {
    py::object r = instance_.attr("debug")();
    if (!py::isinstance<py::dict>(r)) return out;
    py::dict d = r;
    if (d.contains("frontiers")) {
      for (py::handle f : d["frontiers"]) {
        py::sequence s = py::reinterpret_borrow<py::sequence>(f);
        out.frontiers.push_back({py::cast<double>(s[0]), py::cast<double>(s[1])});
      }
    }
    if (d.contains("target") && !d["target"].is_none()) {
      py::sequence s = d["target"];
      out.has_target = true;
      out.target = {py::cast<double>(s[0]), py::cast<double>(s[1])};
    }
  } catch (const std::exception& e) {
    // Drawing aids only: a broken debug() costs the overlay, not the run.
    std::fprintf(stderr, "hphs-sim: planner '%s': debug() failed: %s\n", name_.c_str(), e.what());
    PyErr_Clear();
  }
  return out;
}

void PyPlanner::rethrow() {
  if (!error_) return;
  py::error_already_set e = std::move(*error_);
  error_.reset();
  throw e;
}

namespace {

struct PyOption {
  enum class Kind { kBool, kInt, kFloat, kString };
  std::string key;
  Kind kind = Kind::kFloat;
  bool b = false;
  int i = 0;
  double d = 0;
  std::string s;
};

// A Python planner's options: the class (a reference held for the
// process's life: the registry outlives the interpreter, so it is never
// released) and its `options` defaults, typed by their Python values.
struct PyPlannerOptions {
  PyObject* cls = nullptr;
  std::vector<PyOption> values;
};

py::object option_value(const PyOption& o) {
  switch (o.kind) {
    case PyOption::Kind::kBool: return py::bool_(o.b);
    case PyOption::Kind::kInt: return py::int_(o.i);
    case PyOption::Kind::kFloat: return py::float_(o.d);
    case PyOption::Kind::kString: return py::str(o.s);
  }
  return py::none();
}

}  // namespace

void register_python_planner(const std::string& name, py::object cls, const std::string& summary,
                             const std::string& origin) {
  const std::string who = origin + ": planner '" + name + "'";
  if (const PlannerEntry* e = planner_registry().find(name)) {
    const auto* o = std::any_cast<PyPlannerOptions>(&e->defaults);
    if (o != nullptr && o->cls == cls.ptr()) return;
  }
  if (!py::hasattr(cls, "plan")) throw InputError(who + ": the class has no plan(obs) method");
  PyPlannerOptions defaults;
  defaults.cls = cls.inc_ref().ptr();
  if (py::hasattr(cls, "options")) {
    py::object opts = cls.attr("options");
    if (!py::isinstance<py::dict>(opts)) throw InputError(who + ": `options` must be a dict of defaults");
    for (auto item : py::reinterpret_borrow<py::dict>(opts)) {
      PyOption o;
      o.key = py::cast<std::string>(item.first);
      py::handle v = item.second;
      if (py::isinstance<py::bool_>(v)) {
        o.kind = PyOption::Kind::kBool;
        o.b = v.cast<bool>();
      } else if (py::isinstance<py::int_>(v)) {
        o.kind = PyOption::Kind::kInt;
        o.i = v.cast<int>();
      } else if (py::isinstance<py::float_>(v)) {
        o.kind = PyOption::Kind::kFloat;
        o.d = v.cast<double>();
      } else if (py::isinstance<py::str>(v)) {
        o.kind = PyOption::Kind::kString;
        o.s = v.cast<std::string>();
      } else {
        throw InputError(who + ": option '" + o.key + "': a default is a bool, int, float or str");
      }
      defaults.values.push_back(o);
    }
  }
  PlannerDef<PyPlannerOptions> def;
  def.name = name;
  def.summary = summary.empty() ? "a Python planner (" + origin + ")" : summary;
  def.defaults = defaults;
  def.read = [](MapReader& r, PyPlannerOptions* o) {
    for (PyOption& v : o->values) {
      switch (v.kind) {
        case PyOption::Kind::kBool: r.get(v.key, &v.b); break;
        case PyOption::Kind::kInt: r.get(v.key, &v.i); break;
        case PyOption::Kind::kFloat: r.get(v.key, &v.d); break;
        case PyOption::Kind::kString: r.get(v.key, &v.s); break;
      }
    }
    r.finish();
  };
  def.make = [name](const PyPlannerOptions& o, const PlannerContext& c) -> std::unique_ptr<Planner> {
    py::gil_scoped_acquire gil;
    py::dict options;
    for (const PyOption& v : o.values) options[py::str(v.key)] = option_value(v);
    py::dict context;
    context["robot_radius_m"] = c.robot->radius_m;
    context["max_speed_mps"] = c.robot->max_speed_mps;
    context["lidar_max_range_m"] = c.lidar->max_range_m;
    context["mapping_range_m"] = c.mapper->mapping_range_m;
    context["resolution_m"] = c.mapper->resolution_m;
    context["lethal_radius_m"] = c.navigation->costmap.lethal_radius_m;
    py::object cls = py::reinterpret_borrow<py::object>(o.cls);
    try {
      return std::make_unique<PyPlanner>(cls(options, context), name);
    } catch (py::error_already_set& e) {
      if (!PyPlanner::print_tracebacks) throw;
      e.restore();
      PyErr_Print();
      throw InputError("planner '" + name + "': its constructor raised (the traceback is above)");
    }
  };
  PlannerEntry entry = planner_entry(std::move(def));
  entry.origin = origin;
  planner_registry().add(std::move(entry));
}

}  // namespace hphs
