// hphs_sim._core: the simulator as a Python extension (pybind11).
//
// Scenes, a steppable Simulation over app/session.h, observations as numpy
// arrays, the metrics of summary.json, the outputs of `hphs-sim run`, and
// Python planners in the planner registry (python/py_planner.h). The
// Python-facing layer (hphs_sim/__init__.py, env.py) sits on top.
//
// Errors: InputError becomes hphs_sim.InputError (a ValueError), OutputError
// hphs_sim.OutputError (an OSError), with the message the CLI prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/config.h"
#include "app/output_dir.h"
#include "app/outputs.h"
#include "app/render/map_render.h"
#include "app/robot_profile.h"
#include "app/runner.h"
#include "app/session.h"
#include "planner/navigation/costmap.h"
#include "planner/common/registry.h"
#include "python/py_planner.h"
#include "sim/core/file_io.h"
#include "sim/truth/generate.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/world.h"
#include "sim/core/yaml_reader.h"

namespace py = pybind11;

namespace hphs {
namespace {

py::tuple pose_tuple(Pose2 p) { return py::make_tuple(p.x, p.y, p.yaw); }

// The summary's figures under summary.json's names and in its order
// (app/outputs.h's summary_fields), the values unrounded.
py::dict metrics_dict(const RunSummary& s) {
  py::dict d;
  const nlohmann::ordered_json fields = summary_fields(s, /*rounded=*/false);  // items() must not outlive it
  for (const auto& [key, v] : fields.items()) {
    if (v.is_null()) {
      d[key.c_str()] = py::none();
    } else if (v.is_string()) {
      d[key.c_str()] = v.get<std::string>();
    } else if (v.is_boolean()) {
      d[key.c_str()] = v.get<bool>();
    } else if (v.is_number_float()) {
      d[key.c_str()] = v.get<double>();
    } else {
      d[key.c_str()] = v.get<int64_t>();
    }
  }
  return d;
}

py::array_t<uint8_t> image_array(const Image& img) {
  py::array_t<uint8_t> out({img.height, img.width, 3});
  std::memcpy(out.mutable_data(), img.rgb.data(), img.rgb.size());
  return out;
}

// One Simulation: a world, a config, an optional planner and a seed; reset()
// builds a new Session. Observations that live in the session (the scan)
// are views whose base holds the session, so they stay valid after reset().
class Simulation {
 public:
  Simulation(World world, const std::string& planner, const std::vector<std::string>& configs,
             const std::string& robot, uint64_t seed, std::optional<double> max_time_s, bool allow_open)
      : world_(std::move(world)), planner_(planner), seed_(seed) {
    config_ = load_run_config(robot, configs, &sources_, world_.bounds().area());
    if (max_time_s) {
      config_.sim.max_time_s = *max_time_s;
      sources_.set_by_flag("sim.max_time_s");
    }
    if (allow_open) {
      config_.sim.allow_open = true;
      sources_.set_by_flag("sim.allow_open");
    }
    validate_config(config_, "Simulation");
    validate_scene(world_, config_, world_.name);
    if (!planner_.empty()) check_planner_name(planner_);
    reset(std::nullopt);
  }

  void reset(std::optional<uint64_t> seed) {
    if (seed) seed_ = *seed;
    // Ctrl-C reaches Python once per simulated second: the run ends
    // "interrupted" and the KeyboardInterrupt is raised (raise_planner_error).
    SessionHooks hooks;
    hooks.should_stop = [this] {
      if (PyErr_CheckSignals() == 0) return false;
      interrupted_ = true;
      return true;
    };
    session_ = std::make_shared<Session>(world_, config_, planner_, seed_, std::move(hooks));
    mirror_ = MapMirror();
    session_->sense();
  }

  Session& session() { return *session_; }
  const RunConfig& config() const { return config_; }
  const World& world() const { return world_; }
  uint64_t seed() const { return seed_; }

  // One LiDAR period driving (v, w), or navigation's command without one.
  void step(std::optional<double> v, std::optional<double> w) {
    if (v.has_value() != w.has_value()) throw InputError("step: give both v and w, or neither");
    if (v && (!std::isfinite(*v) || !std::isfinite(*w))) throw InputError("step: v and w must be finite numbers");
    std::optional<DriveCommand> cmd;
    if (v) cmd = DriveCommand{*v, *w};
    const auto t0 = std::chrono::steady_clock::now();
    session_->run_scan_cycle(cmd);
    loop_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    raise_planner_error();
  }
  // Wall time spent inside the C++ loop by step() (for the binding-overhead
  // benchmark: a Python loop's time minus this is the binding's).
  double loop_s() const { return loop_s_; }

  // Hands `goal` to navigation and advances LiDAR periods until it reports
  // the goal reached or unreachable, `budget_s` of simulated time passes,
  // or the run ends. Returns "reached", "unreachable", "budget" or the
  // run's status.
  std::string navigate(Vec2 goal, double budget_s, bool look) {
    if (!std::isfinite(goal.x) || !std::isfinite(goal.y)) throw InputError("navigate: the goal must be finite");
    if (!(budget_s > 0)) throw InputError("navigate: budget_s must be > 0");
    Session& s = *session_;
    if (s.finished()) return status_name(s.status());
    const uint64_t id = s.set_goal(goal, look);
    const int64_t end = s.tick() + static_cast<int64_t>(std::llround(budget_s / s.dt()));
    while (!s.finished()) {
      s.run_scan_cycle();
      raise_planner_error();
      for (const NavEvent& e : s.last_events()) {
        if (e.goal_id == id) {
          return e.kind == NavEvent::Kind::kReached ? "reached" : "unreachable";
        }
      }
      if (s.tick() >= end) return "budget";
    }
    return status_name(s.status());
  }

  py::dict run() {
    Session& s = *session_;
    while (!s.finished()) s.advance_tick();
    raise_planner_error();
    return metrics();
  }

  RunResult result() const {
    RunResult r = session_->result();
    r.summary.robot = sources_.robot;
    return r;
  }

  py::dict metrics() const { return metrics_dict(result().summary); }

  void write(const std::string& dir, bool overwrite, bool render) const {
    OutputDir out("out_dir", dir, OutputKind::kRun, overwrite);
    RunResult r = result();
    write_run_files(r, world_, out.partial(), render);
    write_file_atomic(out.partial() + "/config_used.yaml", config_used_yaml(config_, sources_));
    out.commit();
  }

  py::array map_view() {
    mirror_.update(session_->map(), &session_->last_changes(), session_->trajectory().size());
    return mirror_.view();
  }
  MapMirror& mirror() { return mirror_; }

  // The 16 x 360 ranges of the last scan, read-only, without a copy.
  py::array scan_view() {
    const Scan& sc = session_->scan();
    return float_view(sc.range_m.data(), {sc.channels(), sc.columns()});
  }
  py::array scan_2d_view() {
    const Scan& sc = session_->scan();
    return float_view(sc.band_range_m.data(), {sc.columns()});
  }
  py::array azimuth_view() {
    const Scan& sc = session_->scan();
    return float_view(sc.azimuth_rad.data(), {sc.columns()});
  }
  py::array elevation_view() {
    const Scan& sc = session_->scan();
    return float_view(sc.elevation_rad.data(), {sc.channels()});
  }

  py::array_t<double> pose_array() const {
    const Pose2 p = session_->pose();
    py::array_t<double> a(3);
    double* d = a.mutable_data();
    d[0] = p.x;
    d[1] = p.y;
    d[2] = p.yaw;
    return a;
  }

  py::array_t<float> costmap_array() const { return costmap_copy(session_->costmap(), session_->map()); }

  py::array_t<uint8_t> render(const std::string& title) const {
    CycleView v;
    v.t = session_->sim_time_s();
    v.map = &session_->map();
    v.pose = session_->pose();
    v.scan = &session_->scan();
    PlannerDebug dbg;
    if (session_->planner() != nullptr) dbg = session_->planner()->debug();
    v.debug = &dbg;
    v.trajectory = &session_->trajectory();
    v.distance_m = session_->distance_m();
    FrameContent frame = cycle_frame(world_, v, title);
    RenderOptions ro;
    ro.pixels_per_m = 10.0;
    ro.supersample = 1;
    return image_array(render_frame(frame, ro));
  }

 private:
  py::array float_view(const float* data, std::vector<ssize_t> shape) {
    // The capsule holds the session: the view outlives reset().
    auto* keep = new std::shared_ptr<Session>(session_);
    py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Session>*>(p); });
    py::array a(py::dtype::of<float>(), shape, {}, data, base);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
  }
  void raise_planner_error() {
    if (interrupted_) {
      interrupted_ = false;
      throw py::error_already_set();  // the signal's exception, set by PyErr_CheckSignals
    }
    if (auto* p = dynamic_cast<PyPlanner*>(session_->planner())) p->rethrow();
  }

  World world_;
  std::string planner_;
  uint64_t seed_;
  RunConfig config_;
  ConfigSources sources_;
  std::shared_ptr<Session> session_;
  MapMirror mirror_;
  double loop_s_ = 0;
  bool interrupted_ = false;
};

std::optional<Pose2> start_of(const std::optional<std::vector<double>>& start) {
  if (!start) return std::nullopt;
  if (start->size() != 2 && start->size() != 3) throw InputError("start: expected (x, y) or (x, y, yaw)");
  return Pose2{(*start)[0], (*start)[1], start->size() == 3 ? (*start)[2] : 0.0};
}

}  // namespace
}  // namespace hphs

PYBIND11_MODULE(_core, m) {
  using namespace hphs;
  m.doc() = "hphs-sim's simulator: scenes, a steppable closed loop, observations, metrics, Python planners";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<OutputError> output_error(m, "OutputError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(output_error.ptr(), e.what());
    }
  });

  py::class_<World>(m, "World", "A scene: primitives extruded over height ranges, and a start pose")
      .def_readonly("name", &World::name)
      .def_property_readonly("start", [](const World& w) { return pose_tuple(w.start); })
      .def_property_readonly("primitives", [](const World& w) { return w.primitives.size(); })
      .def_property_readonly("bounds",
                             [](const World& w) {
                               Box2 b = w.bounds();
                               return py::make_tuple(b.min_x, b.min_y, b.max_x, b.max_y);
                             })
      .def("save", [](const World& w, const std::string& path, bool overwrite) {
            check_output_file("path", path, overwrite);
            save_world(w, path, "saved by hphs_sim");
          }, py::arg("path"), py::arg("overwrite") = false, "Writes the world as a world YAML (atomically).")
      .def("__repr__", [](const World& w) {
        return "<hphs_sim.World '" + w.name + "', " + std::to_string(w.primitives.size()) + " primitives>";
      });

  m.def("load_scene",
        [](const std::string& path, std::optional<std::vector<double>> start, std::vector<std::string> model_paths) {
          SceneOptions o;
          o.start = start_of(start);
          o.model_paths = std::move(model_paths);
          std::vector<std::string> notes;
          return load_scene(path, o, &notes);
        },
        py::arg("path"), py::arg("start") = py::none(), py::arg("model_paths") = std::vector<std::string>{},
        "Loads a world YAML, a ROS map_server map.yaml or a Gazebo SDF world (what --world takes).");
  m.def("generate",
        [](const std::string& kind, uint64_t seed, double width_m, double height_m) {
          GenerateOptions o;
          o.kind = kind;
          o.seed = seed;
          if (!(width_m > 0) || !(height_m > 0) || width_m > kMaxSceneExtentM || height_m > kMaxSceneExtentM) {
            throw InputError("generate: width_m and height_m must be in (0, 1000]");
          }
          o.width_m = width_m;
          o.height_m = height_m;
          return generate_world(o);
        },
        py::arg("kind") = "maze", py::arg("seed") = 1, py::arg("width_m") = 30.0, py::arg("height_m") = 20.0,
        "A generated world (hphs-sim generate): kind maze, rooms or hazards.");
  m.def("planners", [] { return planner_registry().names(); }, "The registered planners' names.");
  m.def("_register_planner", &register_python_planner, py::arg("name"), py::arg("cls"), py::arg("summary"),
        py::arg("origin"));
  m.def("_set_print_tracebacks", [](bool on) { PyPlanner::print_tracebacks = on; });

  py::class_<Observation>(m, "Observation", "What a Python planner's plan(obs) sees (python/py_planner.h)")
      .def_readonly("map", &Observation::map, "int8 (height, width): -1 unknown, 0 free, 100 occupied; row 0 at origin")
      .def_readonly("origin", &Observation::origin, "(x, y) in m of the map's cell (0, 0) lower-left corner")
      .def_readonly("resolution", &Observation::resolution, "m per cell")
      .def_readonly("pose", &Observation::pose, "float64 [x, y, yaw] (m, m, rad) at the scan")
      .def_readonly("scan", &Observation::scan, "float32 (channels, columns) ranges in m, -1 no return")
      .def_readonly("scan_2d", &Observation::scan_2d, "float32 (columns,) planar range of the nearest in-band return")
      .def_readonly("events", &Observation::events, "[(\"reached\"|\"unreachable\", (x, y))] since the last cycle")
      .def_readonly("time_s", &Observation::time_s)
      .def_readonly("navigating", &Observation::navigating, "navigation is pursuing the last goal")
      .def_property_readonly("costmap", [](const Observation& o) {
        if (o.costmap == nullptr) throw std::runtime_error("obs.costmap can be read during plan() only");
        return costmap_copy(*o.costmap, *o.grid);
      }, "float32 (height, width): extra step cost, inf where lethal (a copy, computed when read)");

  py::class_<Simulation>(m, "Simulation", "One exploration run that Python can step (app/session.h)")
      .def(py::init([](World world, std::optional<std::string> planner, std::vector<std::string> config,
                       uint64_t seed, std::optional<std::vector<double>> start, std::string robot,
                       std::optional<double> max_time_s, bool allow_open) {
             if (auto s = start_of(start)) world.start = *s;
             return std::make_unique<Simulation>(std::move(world), planner.value_or(""), config, robot, seed,
                                                 max_time_s, allow_open);
           }),
           py::arg("world"), py::arg("planner") = py::none(), py::arg("config") = std::vector<std::string>{},
           py::arg("seed") = 1, py::arg("start") = py::none(), py::arg("robot") = "",
           py::arg("max_time_s") = py::none(), py::arg("allow_open") = false)
      .def("reset", &Simulation::reset, py::arg("seed") = py::none())
      .def("step", &Simulation::step, py::arg("v") = py::none(), py::arg("w") = py::none())
      .def("navigate",
           [](Simulation& s, std::pair<double, double> goal, double budget_s, bool look) {
             return s.navigate({goal.first, goal.second}, budget_s, look);
           },
           py::arg("goal"), py::arg("budget_s") = 120.0, py::arg("look") = false)
      .def("run", &Simulation::run)
      .def("write", &Simulation::write, py::arg("out_dir"), py::arg("overwrite") = false, py::arg("render") = true)
      .def("render", &Simulation::render, py::arg("title") = "")
      .def_property_readonly("map", &Simulation::map_view)
      .def_property_readonly("map_origin",
                             [](Simulation& s) {
                               const OccupancyGrid& g = s.session().map();
                               return py::make_tuple(g.origin_x() * g.resolution(), g.origin_y() * g.resolution());
                             })
      .def_property_readonly("map_resolution", [](Simulation& s) { return s.session().map().resolution(); })
      .def_property_readonly("scan", &Simulation::scan_view)
      .def_property_readonly("scan_2d", &Simulation::scan_2d_view)
      .def_property_readonly("scan_azimuth", &Simulation::azimuth_view)
      .def_property_readonly("scan_elevation", &Simulation::elevation_view)
      .def_property_readonly("pose", &Simulation::pose_array)
      .def_property_readonly("costmap", &Simulation::costmap_array)
      .def_property_readonly("metrics", &Simulation::metrics)
      .def_property_readonly("finished", [](Simulation& s) { return s.session().finished(); })
      .def_property_readonly("status", [](Simulation& s) { return std::string(status_name(s.session().status())); })
      .def_property_readonly("time_s", [](Simulation& s) { return s.session().sim_time_s(); })
      .def_property_readonly("distance_m", [](Simulation& s) { return s.session().distance_m(); })
      .def_property_readonly("completion", [](Simulation& s) { return s.session().completion(); })
      .def_property_readonly("explored_area_m2",
                             [](Simulation& s) { return s.session().known_cells() * s.session().cell_area_m2(); })
      .def_property_readonly("collisions", [](Simulation& s) { return s.session().collisions(); })
      .def_property_readonly("navigating", [](Simulation& s) { return s.session().navigating(); })
      .def_property_readonly("seed", &Simulation::seed)
      .def_property_readonly("world", &Simulation::world)
      .def_property_readonly("period_s",
                             [](Simulation& s) { return s.session().scan_ticks() * s.session().dt(); })
      .def_property_readonly("limits",
                             [](Simulation& s) {
                               const RobotOptions& r = s.config().robot;
                               return py::make_tuple(r.max_speed_mps, r.max_yaw_rate_dps * kPi / 180.0);
                             })
      .def_property_readonly("max_range_m", [](Simulation& s) { return s.config().lidar.max_range_m; })
      .def_property_readonly("_loop_s", &Simulation::loop_s)
      .def_property_readonly("max_time_s", [](Simulation& s) { return s.config().sim.max_time_s; });

}
