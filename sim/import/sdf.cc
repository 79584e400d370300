#include "sim/import/sdf.h"

#include <tinyxml2.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

// A pose in 3-D. Positions compose fully (a link rolled by 90 degrees
// carries its collisions' offsets with it); shapes then keep only the
// heading of the composed rotation.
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

class SdfReader {
 public:
  explicit SdfReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    std::string where = file_;
    if (e != nullptr) where += ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
    throw InputError(where + ": " + what);
  }

  std::vector<double> numbers(const XMLElement* e, size_t n) const {
    const char* text = e->GetText();
    std::istringstream in(text != nullptr ? text : "");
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

  // The <pose> child of e, or zero. Frames other than the parent's are
  // not supported (SDF 1.7 relative_to).
  Pose3 pose_of(const XMLElement* e) const {
    const XMLElement* p = e->FirstChildElement("pose");
    if (p == nullptr) return {};
    const char* rel = p->Attribute("relative_to");
    // A model frame ("__model__", also as "name::__model__") is where a
    // pose is taken by default anyway; other frames are not supported.
    std::string frame = rel != nullptr ? rel : "";
    bool model_frame = frame.empty() || frame == "__model__" ||
                       (frame.size() > 11 && frame.compare(frame.size() - 11, 11, "::__model__") == 0);
    if (!model_frame) fail(p, "relative_to='" + frame + "': frames other than the model's are not supported");
    return pose_from(numbers(p, 6));
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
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
  return links == 1 && camera;
}

}  // namespace

World load_sdf(const std::string& path) {
  SdfReader r(path);
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLError err = doc.LoadFile(path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    throw InputError(path + ": cannot open");
  }
  if (err != tinyxml2::XML_SUCCESS) {
    throw InputError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + doc.ErrorStr());
  }
  const XMLElement* sdf = doc.FirstChildElement("sdf");
  if (sdf == nullptr) r.fail(doc.RootElement(), "the root element must be <sdf>");
  const XMLElement* world_el = sdf->FirstChildElement("world");
  if (world_el == nullptr) r.fail(sdf, "no <world>");
  if (const XMLElement* inc = world_el->FirstChildElement("include")) {
    r.fail(inc, "<include> is not supported: the included model's files are not available; "
                "inline the model, or stand it in by a box");
  }

  std::map<std::string, ModelState> state;
  if (const XMLElement* st = world_el->FirstChildElement("state")) {
    for (const XMLElement* m = st->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
      const char* name = m->Attribute("name");
      if (name == nullptr) r.fail(m, "model without a name");
      ModelState& ms = state[name];
      ms.pose = r.pose_of(m);
      if (const XMLElement* sc = m->FirstChildElement("scale")) {
        std::vector<double> v = r.numbers(sc, 3);
        for (int k = 0; k < 3; ++k) {
          if (v[k] <= 0) r.fail(sc, "scale factors must be > 0");
          ms.scale[k] = v[k];
        }
      }
      for (const XMLElement* l = m->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
        const char* lname = l->Attribute("name");
        if (lname != nullptr && l->FirstChildElement("pose") != nullptr) ms.links[lname] = r.pose_of(l);
      }
    }
  }

  fs::path footprint_path = fs::path(path).parent_path() / "mesh_footprints.csv";
  std::map<std::string, Footprint> footprints;
  bool footprints_read = false;

  World w;
  w.name = fs::path(path).stem().string();
  for (const XMLElement* m = world_el->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
    const char* mname_c = m->Attribute("name");
    if (mname_c == nullptr) r.fail(m, "model without a name");
    std::string mname = mname_c;
    if (is_camera_only(m)) continue;
    if (m->FirstChildElement("model") != nullptr) r.fail(m->FirstChildElement("model"), "nested models are not supported");
    auto sit = state.find(mname);
    const ModelState* ms = sit != state.end() ? &sit->second : nullptr;
    Pose3 model_pose = ms != nullptr ? ms->pose : r.pose_of(m);
    const double* scale = ms != nullptr ? ms->scale : nullptr;
    for (const XMLElement* l = m->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
      std::string lname = l->Attribute("name") != nullptr ? l->Attribute("name") : "";
      Pose3 link_pose = compose(model_pose, r.pose_of(l));
      if (ms != nullptr) {
        auto lit = ms->links.find(lname);
        if (lit != ms->links.end()) link_pose = lit->second;
      }
      for (const XMLElement* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
        const XMLElement* g = c->FirstChildElement("geometry");
        if (g == nullptr) r.fail(c, "collision without <geometry>");
        const XMLElement* shape = g->FirstChildElement();
        if (shape == nullptr) r.fail(g, "empty <geometry>");
        Pose3 at = compose(link_pose, r.pose_of(c));
        std::string kind = shape->Name();
        Primitive p;
        p.name = mname + "/" + lname;
        p.center = {at.t.x(), at.t.y()};
        const double z = at.t.z();
        if (kind == "plane") {
          continue;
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
          const XMLElement* uri = shape->FirstChildElement("uri");
          std::string u = uri != nullptr && uri->GetText() != nullptr ? uri->GetText() : "";
          if (!footprints_read) {
            footprints = read_footprints(footprint_path);
            footprints_read = true;
          }
          auto f = footprints.find(u);
          if (f == footprints.end()) {
            r.fail(shape, "mesh '" + u + "' has no stand-in; add a row for it to " + footprint_path.string() +
                              " (uri,kind,size_x,size_y,radius,zmin,zmax)");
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
        if (p.z_max <= 0.0) continue;  // wholly below the floor: never seen, never hit
        w.primitives.push_back(std::move(p));
      }
    }
  }
  if (w.primitives.empty()) throw InputError(path + ": the world has no collision geometry above the floor");
  return w;
}

}  // namespace hphs
