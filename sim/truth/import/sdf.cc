#include "sim/truth/import/sdf.h"

#include <tinyxml2.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "sim/truth/import/model_path.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

// A pose in 3-D. Positions compose fully (a link rolled by 90 degrees
// carries its collisions' offsets with it); boxes and cylinders then keep
// only the heading of the composed rotation.
struct Pose3 {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double yaw() const { return std::atan2(R(1, 0), R(0, 0)); }
};

// SDF's x y z roll pitch yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Pose3 pose_from(const std::vector<double>& v) {
  Pose3 p;
  p.t = {v[0], v[1], v[2]};
  p.R = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  return p;
}

// A child pose given in its parent's frame, in the world frame.
Pose3 compose(const Pose3& parent, const Pose3& child) {
  Pose3 out;
  out.t = parent.t + parent.R * child.t;
  out.R = parent.R * child.R;
  return out;
}

struct Footprint {
  std::string kind;  // box or cylinder
  double size_x = 0, size_y = 0, radius = 0, z_min = 0, z_max = 0;
};

std::string text_of(const XMLElement* e) {
  std::string s = e != nullptr && e->GetText() != nullptr ? e->GetText() : "";
  s.erase(0, s.find_first_not_of(" \t\r\n"));
  s.erase(s.find_last_not_of(" \t\r\n") + 1);
  return s;
}

// One SDF file: its name for error messages, and the readers of values.
class SdfReader {
 public:
  explicit SdfReader(std::string file) : file_(std::move(file)) {}

  std::string at(const XMLElement* e) const {
    std::string where = file_;
    if (e != nullptr) where += ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
    return where;
  }

  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const { throw InputError(at(e) + ": " + what); }

  std::vector<double> numbers(const XMLElement* e, size_t n) const {
    std::istringstream in(text_of(e));
    std::vector<double> v;
    std::string tok;
    while (in >> tok) {
      char* end = nullptr;
      double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(d)) fail(e, "'" + tok + "' is not a finite number");
      v.push_back(d);
    }
    if (v.size() != n) fail(e, "expected " + std::to_string(n) + " numbers, found " + std::to_string(v.size()));
    return v;
  }

  double number(const XMLElement* parent, const char* name, bool positive) const {
    const XMLElement* e = parent->FirstChildElement(name);
    if (e == nullptr) fail(parent, std::string("missing <") + name + ">");
    double v = numbers(e, 1)[0];
    if (positive && v <= 0.0) fail(e, "must be > 0");
    return v;
  }

  // A <pose> element's own numbers: x y z roll pitch yaw in radians, in
  // degrees with degrees='true', or x y z qx qy qz qw with
  // rotation_format='quat_xyzw' (SDF 1.9); empty is the identity.
  Pose3 read_pose(const XMLElement* p) const {
    if (text_of(p).empty()) return {};
    const char* format = p->Attribute("rotation_format");
    std::string f = format != nullptr ? format : "euler_rpy";
    if (f == "quat_xyzw") {
      std::vector<double> v = numbers(p, 7);
      Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      if (q.norm() < 1e-9) fail(p, "the quaternion is zero");
      Pose3 out;
      out.t = {v[0], v[1], v[2]};
      out.R = q.normalized().toRotationMatrix();
      return out;
    }
    if (f != "euler_rpy") fail(p, "rotation_format='" + f + "' (euler_rpy or quat_xyzw)");
    std::vector<double> v = numbers(p, 6);
    const char* deg = p->Attribute("degrees");
    if (deg != nullptr && (std::string(deg) == "true" || std::string(deg) == "1")) {
      for (int k = 3; k < 6; ++k) v[k] *= M_PI / 180.0;
    }
    return pose_from(v);
  }

  // The <pose> child of e (zero without one), ignoring its frame.
  Pose3 plain_pose(const XMLElement* e) const {
    const XMLElement* p = e->FirstChildElement("pose");
    return p == nullptr ? Pose3{} : read_pose(p);
  }

  // <static> and the like: true, false, 1 or 0.
  bool flag(const XMLElement* parent, const char* name, bool fallback) const {
    const XMLElement* e = parent->FirstChildElement(name);
    if (e == nullptr) return fallback;
    std::string v = text_of(e);
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    fail(e, "'" + v + "' is not true, false, 1 or 0");
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// The named frames of one <world> or <model>, for the `relative_to`
// attribute of SDF 1.7+: links, nested models, includes (by their
// <name>, else their URI's model name), explicit <frame>s and joints.
// Poses come back in the scope's own frame (the model frame).
class Scope {
 public:
  Scope(const SdfReader& r, const XMLElement* el) : r_(r) {
    if (el->Attribute("name") != nullptr) own_name_ = el->Attribute("name");
    for (const XMLElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string kind = c->Name();
      if (kind != "link" && kind != "model" && kind != "frame" && kind != "joint" && kind != "include") continue;
      std::string name = c->Attribute("name") != nullptr ? c->Attribute("name") : "";
      if (kind == "include") {
        name = text_of(c->FirstChildElement("name"));
        if (name.empty()) {
          std::optional<ModelUri> u = parse_model_uri(text_of(c->FirstChildElement("uri")));
          if (u) name = u->model;
        }
      }
      if (!name.empty()) named_.emplace(name, c);
    }
  }

  // The pose of e (its <pose> taken relative to its relative_to frame, or
  // to `default_frame` when it names none).
  Pose3 pose_in(const XMLElement* e, const std::string& default_frame) {
    const XMLElement* p = e->FirstChildElement("pose");
    std::string frame = default_frame;
    if (p != nullptr && p->Attribute("relative_to") != nullptr) frame = p->Attribute("relative_to");
    Pose3 local = p != nullptr ? r_.read_pose(p) : Pose3{};
    return compose(frame_pose(frame, p != nullptr ? p : e), local);
  }

  // The pose of the frame called `name` in this scope.
  Pose3 frame_pose(const std::string& name, const XMLElement* where) {
    if (name.empty() || name == "__model__" || name == "world") return {};
    // Saved worlds name the model's own frame "its_name::__model__", and
    // models merged from an include keep "included::__model__" after the
    // included model is gone: both are this model's frame.
    const std::string suffix = "::__model__";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      std::string head = name.substr(0, name.size() - suffix.size());
      auto nested = named_.find(head);
      if (nested == named_.end() || std::string(nested->second->Name()) != "model") return {};
    }
    auto done = resolved_.find(name);
    if (done != resolved_.end()) return done->second;
    size_t sep = name.find("::");
    if (sep != std::string::npos) {
      // "child::frame": a frame of a nested <model>, in its own scope.
      std::string head = name.substr(0, sep), tail = name.substr(sep + 2);
      auto it = named_.find(head);
      if (it == named_.end() || std::string(it->second->Name()) != "model") {
        r_.fail(where, "relative_to='" + name + "': '" + head + "' is no nested <model> here");
      }
      Pose3 child = frame_pose(head, where);
      Scope inner(r_, it->second);
      return compose(child, inner.frame_pose(tail, where));
    }
    auto it = named_.find(name);
    if (it == named_.end()) r_.fail(where, "relative_to='" + name + "': no link, model, frame or joint of that name here");
    if (!resolving_.insert(name).second) r_.fail(where, "relative_to='" + name + "': the frames refer to each other in a cycle");
    const XMLElement* e = it->second;
    std::string kind = e->Name();
    std::string fallback = "__model__";
    if (kind == "frame" && e->Attribute("attached_to") != nullptr) fallback = e->Attribute("attached_to");
    if (kind == "joint") fallback = text_of(e->FirstChildElement("child"));
    Pose3 p = pose_in(e, fallback);
    resolving_.erase(name);
    resolved_[name] = p;
    return p;
  }

 private:
  const SdfReader& r_;
  std::string own_name_;
  std::map<std::string, const XMLElement*> named_;
  std::map<std::string, Pose3> resolved_;
  std::set<std::string> resolving_;
};

std::map<std::string, Footprint> read_footprints(const fs::path& path) {
  std::map<std::string, Footprint> table;
  std::ifstream in(path);
  if (!in) return table;
  std::string line;
  int n = 0;
  auto bad = [&](const std::string& what) {
    throw InputError(path.string() + ":" + std::to_string(n) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 || line.empty()) continue;  // header
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (f.size() < 7) bad("expected uri,kind,size_x,size_y,radius,zmin,zmax");
    auto num = [&](const std::string& s, const char* col) {
      char* end = nullptr;
      double d = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || !std::isfinite(d)) bad(std::string("column ") + col + ": not a number");
      return d;
    };
    Footprint fp;
    fp.kind = f[1];
    if (fp.kind == "box") {
      fp.size_x = num(f[2], "size_x");
      fp.size_y = num(f[3], "size_y");
      if (fp.size_x <= 0 || fp.size_y <= 0) bad("box sides must be > 0");
    } else if (fp.kind == "cylinder") {
      fp.radius = num(f[4], "radius");
      if (fp.radius <= 0) bad("radius must be > 0");
    } else {
      bad("kind '" + fp.kind + "' (box or cylinder)");
    }
    fp.z_min = num(f[5], "zmin");
    fp.z_max = num(f[6], "zmax");
    if (fp.z_max <= fp.z_min) bad("zmax must be above zmin");
    table[f[0]] = fp;
  }
  return table;
}

// The state section: model name -> (model pose, scale, link poses).
struct ModelState {
  Pose3 pose;
  double scale[3] = {1, 1, 1};
  std::map<std::string, Pose3> links;
};

bool is_camera_only(const XMLElement* model) {
  int links = 0;
  bool camera = false;
  for (const XMLElement* l = model->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    ++links;
    for (const XMLElement* s = l->FirstChildElement("sensor"); s; s = s->NextSiblingElement("sensor")) {
      const char* type = s->Attribute("type");
      if (type != nullptr && std::string(type) == "camera") camera = true;
    }
  }
  return links == 1 && camera && model->FirstChildElement("model") == nullptr &&
         model->FirstChildElement("include") == nullptr;
}

// Models every Gazebo install ships that hold nothing to collide with
// above the floor; when one is not on the search path (or comes from a
// model server) it is skipped rather than refused.
bool is_known_empty_model(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return c == ' ' ? '_' : std::tolower(c); });
  return name == "sun" || name == "ground_plane";
}

std::unique_ptr<tinyxml2::XMLDocument> open_sdf(const std::string& path) {
  auto doc = std::make_unique<tinyxml2::XMLDocument>();
  tinyxml2::XMLError err = doc->LoadFile(path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    throw InputError(path + ": cannot open");
  }
  if (err != tinyxml2::XML_SUCCESS) {
    throw InputError(path + ":" + std::to_string(doc->ErrorLineNum()) + ": malformed XML: " + doc->ErrorStr());
  }
  return doc;
}

// Builds the world from a tree of models and the files they include.
class SceneLoader {
 public:
  SceneLoader(const std::string& top_file, const SdfOptions& o, std::vector<std::string>* notes, World* w)
      : options_(o),
        dirs_(model_search_path(o.model_paths)),
        footprint_path_(fs::path(top_file).parent_path() / "mesh_footprints.csv"),
        notes_(notes),
        w_(w) {}

  // A <model> whose frame is `frame` in the world; `prefix` names its
  // parents ("house/" for a model inside house).
  void add_model(const SdfReader& r, const XMLElement* m, const Pose3& frame, const std::string& name,
                 const ModelState* ms, const double* scale) {
    if (is_camera_only(m)) return;
    if (m->Attribute("placement_frame") != nullptr) r.fail(m, "placement_frame is not supported");
    r.flag(m, "static", false);  // checked; every model is a fixed obstacle here
    Scope scope(r, m);
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string kind = c->Name();
      if (kind == "link") {
        std::string lname = c->Attribute("name") != nullptr ? c->Attribute("name") : "";
        Pose3 link = compose(frame, scope.pose_in(c, "__model__"));
        if (ms != nullptr) {
          auto lit = ms->links.find(lname);
          if (lit != ms->links.end()) link = lit->second;
        }
        for (const XMLElement* col = c->FirstChildElement("collision"); col; col = col->NextSiblingElement("collision")) {
          // A collision's pose is in its link's frame unless it names another.
          Pose3 at = col->FirstChildElement("pose") != nullptr &&
                             col->FirstChildElement("pose")->Attribute("relative_to") != nullptr
                         ? compose(frame, scope.pose_in(col, lname))
                         : compose(link, r.plain_pose(col));
          add_collision(r, col, at, name + "/" + lname, scale);
        }
      } else if (kind == "model") {
        const char* n = c->Attribute("name");
        if (n == nullptr) r.fail(c, "model without a name");
        add_model(r, c, compose(frame, scope.pose_in(c, "__model__")), name + "/" + n, nullptr, scale);
      } else if (kind == "include") {
        std::optional<Pose3> pose;
        if (c->FirstChildElement("pose") != nullptr) pose = compose(frame, scope.pose_in(c, "__model__"));
        add_include(r, c, frame, pose, name + "/", nullptr, scale);
      }
    }
  }

  // An <include>: the model folder its URI names, placed by its own
  // <pose> (`pose`, in the world) or else by the model's, in `parent`.
  void add_include(const SdfReader& r, const XMLElement* inc, const Pose3& parent, const std::optional<Pose3>& pose,
                   const std::string& prefix, const ModelState* ms, const double* scale) {
    const std::string uri = text_of(inc->FirstChildElement("uri"));
    if (uri.empty()) r.fail(inc, "<include> without a <uri>");
    r.flag(inc, "static", false);
    if (const XMLElement* pf = inc->FirstChildElement("placement_frame")) r.fail(pf, "placement_frame is not supported");
    const std::string where = r.file() + ":" + std::to_string(inc->GetLineNum());
    std::string dir;
    std::optional<ModelUri> mu = parse_model_uri(uri);
    const bool remote = uri.rfind("http://", 0) == 0 || uri.rfind("https://", 0) == 0;
    std::string model_name = mu ? mu->model : fs::path(uri).filename().string();
    if (remote) {
      std::string tail = uri;
      while (!tail.empty() && tail.back() == '/') tail.pop_back();
      model_name = tail.substr(tail.find_last_of('/') + 1);
      // .../models/NAME/VERSION: the name is the part before the version.
      size_t models = tail.find("/models/");
      if (models != std::string::npos) {
        std::string after = tail.substr(models + 8);
        model_name = after.substr(0, after.find('/'));
      }
      std::vector<std::string> caches;
      if (std::optional<std::string> cached = find_fuel_model(uri, &caches)) {
        dir = *cached;
      } else if (std::optional<std::string> local = find_model_dir(model_name, dirs_)) {
        dir = *local;
      } else if (is_known_empty_model(model_name)) {
        note(where + ": include '" + uri + "' holds no collision geometry; skipped");
        return;
      } else {
        std::vector<std::string> all = caches;
        all.insert(all.end(), dirs_.begin(), dirs_.end());
        r.fail(inc, "include '" + uri + "': models are not fetched from a model server; download it (gz fuel "
                    "download) or put it in a folder named '" + model_name + "' on the model path (searched: " +
                        describe_search_path(all) + ")");
      }
    } else if (mu) {
      // model://NAME/SUB names the folder SUB inside NAME (a model kept
      // inside another model's folder).
      std::optional<std::string> found = find_model_dir(mu->model, dirs_);
      if (found && !mu->rest.empty()) {
        std::error_code ec;
        fs::path sub = fs::path(*found) / mu->rest;
        if (!fs::is_directory(sub, ec)) r.fail(inc, "include '" + uri + "': no model folder " + sub.string());
        found = sub.string();
      }
      if (!found) {
        if (is_known_empty_model(mu->model)) {
          note(where + ": include '" + uri + "' holds no collision geometry; skipped");
          return;
        }
        r.fail(inc, "include '" + uri + "': no folder '" + mu->model + "' found; searched: " +
                        describe_search_path(dirs_));
      }
      dir = *found;
    } else {
      std::string p = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
      fs::path fp = fs::path(p).is_absolute() ? fs::path(p) : fs::path(r.file()).parent_path() / p;
      std::error_code ec;
      if (!fs::is_directory(fp, ec)) r.fail(inc, "include '" + uri + "': no model folder " + fp.string());
      dir = fp.string();
    }
    std::string file = model_sdf_file(dir);
    std::error_code ec;
    std::string key = fs::weakly_canonical(file, ec).string();
    if (std::find(chain_.begin(), chain_.end(), key) != chain_.end()) {
      std::string loop;
      for (const std::string& c : chain_) loop += c + " -> ";
      r.fail(inc, "include '" + uri + "' is circular: " + loop + key);
    }
    chain_.push_back(key);
    auto doc = open_sdf(file);
    SdfReader inner(file);
    const XMLElement* sdf = doc->FirstChildElement("sdf");
    if (sdf == nullptr) inner.fail(doc->RootElement(), "the root element must be <sdf>");
    const XMLElement* model = sdf->FirstChildElement("model");
    const size_t before = w_->primitives.size();
    if (model != nullptr) {
      std::string name = text_of(inc->FirstChildElement("name"));
      if (name.empty()) name = model->Attribute("name") != nullptr ? model->Attribute("name") : model_name;
      // The include's <pose> replaces the model's own.
      Pose3 frame = pose ? *pose : compose(parent, inner.plain_pose(model));
      add_model(inner, model, frame, prefix + name, ms, scale);
    } else if (sdf->FirstChildElement("light") == nullptr && sdf->FirstChildElement("actor") == nullptr) {
      inner.fail(sdf, "no <model> (nor a <light> or <actor>)");
    }
    chain_.pop_back();
    if (w_->primitives.size() == before) note(where + ": include '" + uri + "' holds no collision geometry; skipped");
  }

  // The top of a world file: its models and includes, placed by <state>
  // where it has them.
  void add_world(const SdfReader& r, const XMLElement* world_el) {
    std::map<std::string, ModelState> state;
    if (const XMLElement* st = world_el->FirstChildElement("state")) {
      for (const XMLElement* m = st->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
        const char* name = m->Attribute("name");
        if (name == nullptr) r.fail(m, "model without a name");
        ModelState& ms = state[name];
        ms.pose = r.plain_pose(m);
        if (const XMLElement* sc = m->FirstChildElement("scale")) {
          std::vector<double> v = r.numbers(sc, 3);
          for (int k = 0; k < 3; ++k) {
            if (v[k] <= 0) r.fail(sc, "scale factors must be > 0");
            ms.scale[k] = v[k];
          }
        }
        for (const XMLElement* l = m->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
          const char* lname = l->Attribute("name");
          if (lname != nullptr && l->FirstChildElement("pose") != nullptr) ms.links[lname] = r.plain_pose(l);
        }
      }
    }
    Scope scope(r, world_el);
    for (const XMLElement* c = world_el->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string kind = c->Name();
      if (kind != "model" && kind != "include") continue;
      std::string name = kind == "model" ? (c->Attribute("name") != nullptr ? c->Attribute("name") : "")
                                         : text_of(c->FirstChildElement("name"));
      if (kind == "model" && name.empty()) r.fail(c, "model without a name");
      auto sit = state.find(name);
      const ModelState* ms = !name.empty() && sit != state.end() ? &sit->second : nullptr;
      const double* scale = ms != nullptr ? ms->scale : nullptr;
      if (kind == "model") {
        add_model(r, c, ms != nullptr ? ms->pose : scope.pose_in(c, "world"), name, ms, scale);
      } else {
        std::optional<Pose3> pose;
        if (ms != nullptr) {
          pose = ms->pose;
        } else if (c->FirstChildElement("pose") != nullptr) {
          pose = scope.pose_in(c, "world");
        }
        add_include(r, c, Pose3{}, pose, "", ms, scale);
      }
    }
  }

  void start_chain(const std::string& file) {
    std::error_code ec;
    chain_.push_back(fs::weakly_canonical(file, ec).string());
  }

 private:
  void note(const std::string& line) {
    if (notes_ != nullptr) {
      notes_->push_back(line);
    } else {
      std::fprintf(stderr, "hphs-sim: note: %s\n", line.c_str());
    }
  }

  // The file a mesh URI names: model:// through the search path, file://
  // and absolute paths as they are, other paths beside the SDF file.
  std::string mesh_file(const SdfReader& r, const XMLElement* shape, const std::string& uri) {
    if (uri.empty()) r.fail(shape, "mesh without a <uri>");
    if (std::optional<ModelUri> mu = parse_model_uri(uri)) {
      std::optional<std::string> dir = find_model_dir(mu->model, dirs_);
      if (!dir) {
        r.fail(shape, "mesh '" + uri + "': no folder '" + mu->model + "' found; searched: " +
                          describe_search_path(dirs_));
      }
      return (fs::path(*dir) / mu->rest).string();
    }
    if (uri.rfind("http://", 0) == 0 || uri.rfind("https://", 0) == 0) {
      r.fail(shape, "mesh '" + uri + "': meshes are not fetched from a model server");
    }
    std::string p = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
    return fs::path(p).is_absolute() ? p : (fs::path(r.file()).parent_path() / p).string();
  }

  void add_collision(const SdfReader& r, const XMLElement* c, const Pose3& at, const std::string& name,
                     const double* scale) {
    const XMLElement* g = c->FirstChildElement("geometry");
    if (g == nullptr) r.fail(c, "collision without <geometry>");
    const XMLElement* shape = g->FirstChildElement();
    if (shape == nullptr) r.fail(g, "empty <geometry>");
    std::string kind = shape->Name();
    Primitive p;
    p.name = name;
    p.center = {at.t.x(), at.t.y()};
    const double z = at.t.z();
    if (kind == "plane") {
      return;
    } else if (kind == "box") {
      const XMLElement* size = shape->FirstChildElement("size");
      if (size == nullptr) r.fail(shape, "missing <size>");
      std::vector<double> s = r.numbers(size, 3);
      for (int k = 0; k < 3; ++k) {
        if (scale != nullptr) s[k] *= scale[k];
        if (s[k] <= 0) r.fail(shape, "box sides must be > 0");
      }
      p.type = PrimitiveType::kBox;
      p.size = {s[0], s[1]};
      p.yaw = at.yaw();
      p.z_min = z - 0.5 * s[2];
      p.z_max = z + 0.5 * s[2];
    } else if (kind == "cylinder" || kind == "sphere") {
      p.type = PrimitiveType::kCylinder;
      // Gazebo scales a cylinder's radius by the larger of x and y.
      double sxy = scale != nullptr ? std::max(scale[0], scale[1]) : 1.0;
      double sz = scale != nullptr ? scale[2] : 1.0;
      p.radius = sxy * r.number(shape, "radius", true);
      double half = kind == "sphere" ? p.radius : 0.5 * sz * r.number(shape, "length", true);
      p.z_min = z - half;
      p.z_max = z + half;
    } else if (kind == "mesh") {
      const std::string u = text_of(shape->FirstChildElement("uri"));
      if (!footprints_read_) {
        footprints_ = read_footprints(footprint_path_);
        footprints_read_ = true;
      }
      auto f = footprints_.find(u);
      if (f == footprints_.end()) {
        add_mesh(r, shape, u, at, name, scale);
        return;
      }
      const Footprint& fp = f->second;
      p.type = fp.kind == "box" ? PrimitiveType::kBox : PrimitiveType::kCylinder;
      p.size = {fp.size_x, fp.size_y};
      p.radius = fp.radius;
      p.yaw = at.yaw();
      p.z_min = fp.z_min;
      p.z_max = fp.z_max;
    } else {
      r.fail(shape, "geometry <" + kind + "> is not supported (box, cylinder, sphere, mesh, plane)");
    }
    if (p.z_max <= 0.0) return;  // wholly below the floor: never seen, never hit
    w_->primitives.push_back(std::move(p));
  }

  void add_mesh(const SdfReader& r, const XMLElement* shape, const std::string& uri, const Pose3& at,
                const std::string& name, const double* model_scale) {
    if (shape->FirstChildElement("submesh") != nullptr) {
      r.fail(shape->FirstChildElement("submesh"), "<submesh> is not supported; the whole mesh is used only without it");
    }
    Eigen::Vector3d s(1, 1, 1);
    if (const XMLElement* sc = shape->FirstChildElement("scale")) {
      std::vector<double> v = r.numbers(sc, 3);
      for (int k = 0; k < 3; ++k) {
        if (v[k] <= 0) r.fail(sc, "scale factors must be > 0");
        s[k] = v[k];
      }
    }
    if (model_scale != nullptr) s = s.cwiseProduct(Eigen::Vector3d(model_scale[0], model_scale[1], model_scale[2]));
    const std::string file = mesh_file(r, shape, uri);
    auto cached = meshes_.find(file);
    if (cached == meshes_.end()) {
      try {
        cached = meshes_.emplace(file, read_mesh(file)).first;
      } catch (const InputError& e) {
        r.fail(shape, "mesh '" + uri + "': " + e.what());
      }
    }
    std::vector<Triangle3> tris = cached->second;
    for (Triangle3& t : tris) {
      for (Point3& v : t) {
        Eigen::Vector3d q = at.t + at.R * Eigen::Vector3d(v[0], v[1], v[2]).cwiseProduct(s);
        v = {q.x(), q.y(), q.z()};
      }
    }
    std::vector<Primitive> parts = mesh_footprint(tris, name, options_.mesh);
    for (Primitive& p : parts) w_->primitives.push_back(std::move(p));
  }

  const SdfOptions& options_;
  std::vector<std::string> dirs_;
  fs::path footprint_path_;
  std::map<std::string, Footprint> footprints_;
  bool footprints_read_ = false;
  std::map<std::string, std::vector<Triangle3>> meshes_;
  std::vector<std::string> chain_;  // the SDF files being included, outermost first
  std::vector<std::string>* notes_;
  World* w_;
};

}  // namespace

World load_sdf(const std::string& path, const SdfOptions& options, std::vector<std::string>* notes) {
  std::error_code ec;
  std::string file = fs::is_directory(path, ec) ? model_sdf_file(path) : path;
  auto doc = open_sdf(file);
  SdfReader r(file);
  const XMLElement* sdf = doc->FirstChildElement("sdf");
  if (sdf == nullptr) r.fail(doc->RootElement(), "the root element must be <sdf>");
  World w;
  SceneLoader loader(file, options, notes, &w);
  loader.start_chain(file);
  if (const XMLElement* world_el = sdf->FirstChildElement("world")) {
    w.name = fs::path(file).stem().string();
    loader.add_world(r, world_el);
  } else if (const XMLElement* model = sdf->FirstChildElement("model")) {
    // A model's own file: the scene is that model, at its own pose.
    const char* name = model->Attribute("name");
    if (name == nullptr) r.fail(model, "model without a name");
    w.name = name;
    Pose3 frame = r.plain_pose(model);
    loader.add_model(r, model, frame, name, nullptr, nullptr);
  } else {
    r.fail(sdf, "no <world> and no <model>");
  }
  if (w.primitives.empty()) throw InputError(file + ": the world has no collision geometry above the floor");
  return w;
}

}  // namespace hphs
