#include "sim/import/model_path.h"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <utility>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

std::vector<std::string> model_search_path(const std::vector<std::string>& model_paths) {
  std::vector<std::string> dirs;
  for (const std::string& d : model_paths) {
    if (!d.empty()) dirs.push_back(d);
  }
  // gz-sim reads GZ_SIM_RESOURCE_PATH, then the older IGN_ name; Gazebo
  // classic reads GAZEBO_MODEL_PATH.
  for (const char* var : {"GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH"}) {
    const char* value = std::getenv(var);
    if (value == nullptr) continue;
    std::stringstream ss(value);
    std::string d;
    while (std::getline(ss, d, ':')) {
      if (!d.empty()) dirs.push_back(d);
    }
  }
  return dirs;
}

std::string describe_search_path(const std::vector<std::string>& dirs) {
  if (dirs.empty()) return "no folders (give --model-path DIR or set GZ_SIM_RESOURCE_PATH)";
  std::string out;
  for (const std::string& d : dirs) out += (out.empty() ? "" : ", ") + d;
  return out;
}

std::optional<ModelUri> parse_model_uri(const std::string& uri) {
  for (const char* scheme : {"model://", "package://"}) {
    const std::string s = scheme;
    if (uri.compare(0, s.size(), s) != 0) continue;
    std::string tail = uri.substr(s.size());
    size_t slash = tail.find('/');
    ModelUri m{tail.substr(0, slash), slash == std::string::npos ? "" : tail.substr(slash + 1)};
    while (!m.rest.empty() && m.rest.back() == '/') m.rest.pop_back();
    if (m.model.empty() || m.model == "." || m.model == "..") return std::nullopt;
    return m;
  }
  return std::nullopt;
}

std::optional<std::string> find_model_dir(const std::string& name, const std::vector<std::string>& dirs) {
  for (const std::string& d : dirs) {
    fs::path p = fs::path(d) / name;
    std::error_code ec;
    if (fs::is_directory(p, ec)) return p.string();
  }
  return std::nullopt;
}

std::string model_sdf_file(const std::string& model_dir) {
  const fs::path dir(model_dir);
  const fs::path config = dir / "model.config";
  std::error_code ec;
  if (!fs::exists(config, ec)) {
    fs::path sdf = dir / "model.sdf";
    if (!fs::is_regular_file(sdf, ec)) throw InputError(model_dir + ": neither model.config nor model.sdf");
    return sdf.string();
  }
  const std::string file = config.string();
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLError err = doc.LoadFile(file.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    throw InputError(file + ": cannot open");
  }
  if (err != tinyxml2::XML_SUCCESS) {
    throw InputError(file + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* model = doc.FirstChildElement("model");
  if (model == nullptr) {
    const tinyxml2::XMLElement* root = doc.RootElement();
    throw InputError(file + ":" + std::to_string(root != nullptr ? root->GetLineNum() : 1) +
                     ": the root element must be <model>");
  }
  const tinyxml2::XMLElement* best = nullptr;
  std::pair<long, long> best_version{-1, -1};
  for (const tinyxml2::XMLElement* s = model->FirstChildElement("sdf"); s; s = s->NextSiblingElement("sdf")) {
    const std::string where = file + ":" + std::to_string(s->GetLineNum()) + ": <sdf>: ";
    const char* v = s->Attribute("version");
    // Gazebo takes an entry without a version as the oldest.
    std::pair<long, long> version{0, 0};
    if (v != nullptr) {
      char* end = nullptr;
      version.first = std::strtol(v, &end, 10);
      bool ok = end != v && *end == '.' && version.first >= 0;
      if (ok) {
        const char* minor = end + 1;
        version.second = std::strtol(minor, &end, 10);
        ok = end != minor && *end == '\0' && version.second >= 0 && std::isdigit(static_cast<unsigned char>(*minor));
      }
      if (!ok || !std::isdigit(static_cast<unsigned char>(*v))) {
        throw InputError(where + "version '" + v + "' is not MAJOR.MINOR, such as 1.7");
      }
    }
    const char* text = s->GetText();
    std::string name = text != nullptr ? text : "";
    name.erase(0, name.find_first_not_of(" \t\r\n"));
    name.erase(name.find_last_not_of(" \t\r\n") + 1);
    if (name.empty()) throw InputError(where + "names no file");
    if (version <= std::make_pair(long{kMaxSdfMajor}, long{kMaxSdfMinor}) && version > best_version) {
      best_version = version;
      best = s;
    }
  }
  if (best == nullptr) {
    throw InputError(file + ":" + std::to_string(model->GetLineNum()) +
                     ": <model>: no <sdf> entry of version 1.11 or older");
  }
  std::string name = best->GetText();
  name.erase(0, name.find_first_not_of(" \t\r\n"));
  name.erase(name.find_last_not_of(" \t\r\n") + 1);
  fs::path chosen = dir / name;
  if (!fs::is_regular_file(chosen, ec)) {
    throw InputError(file + ":" + std::to_string(best->GetLineNum()) + ": <sdf>: '" + name + "' is not a file in " +
                     model_dir);
  }
  return chosen.string();
}

}  // namespace hphs
