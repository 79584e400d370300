#include "sim/truth/import/model_path.h"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <utility>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/core/yaml_reader.h"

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

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The entry of `dir` named `name` up to case, or nothing.
std::optional<fs::path> child_nocase(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  std::optional<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::string n = e.path().filename().string();
    if (n == name) return e.path();
    if (!found && lower(n) == lower(name)) found = e.path();
  }
  return found;
}

}  // namespace

std::optional<std::string> find_fuel_model(const std::string& uri, std::vector<std::string>* searched) {
  // https://HOST/1.0/OWNER/models/NAME[/VERSION][/...]
  size_t scheme = uri.find("://");
  if (scheme == std::string::npos) return std::nullopt;
  std::vector<std::string> parts;
  std::stringstream ss(uri.substr(scheme + 3));
  std::string part;
  while (std::getline(ss, part, '/')) {
    if (!part.empty()) parts.push_back(part);
  }
  if (parts.size() < 5 || lower(parts[3]) != "models") return std::nullopt;
  const std::string host = parts[0], owner = parts[2], name = parts[4];
  const std::string version = parts.size() > 5 ? parts[5] : "";
  std::vector<fs::path> caches;
  if (const char* c = std::getenv("GZ_FUEL_CACHE_PATH")) {
    caches.push_back(c);
  } else if (const char* home = std::getenv("HOME")) {
    caches.push_back(fs::path(home) / ".gz/fuel");
    caches.push_back(fs::path(home) / ".ignition/fuel");
  }
  for (const fs::path& cache : caches) {
    if (searched != nullptr) searched->push_back(cache.string());
    std::optional<fs::path> p = child_nocase(cache, host);
    if (p) p = child_nocase(*p, owner);
    if (p) p = child_nocase(*p, "models");
    if (p) p = child_nocase(*p, name);
    if (!p) continue;
    if (!version.empty() && version != "tip") {
      if (std::optional<fs::path> v = child_nocase(*p, version)) return v->string();
      continue;
    }
    long best = -1;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(*p, ec)) {
      std::string n = e.path().filename().string();
      char* end = nullptr;
      long v = std::strtol(n.c_str(), &end, 10);
      if (!n.empty() && *end == '\0' && v > best && e.is_directory(ec)) best = v;
    }
    if (best >= 0) return (*p / std::to_string(best)).string();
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
