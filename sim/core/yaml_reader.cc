#include "sim/core/yaml_reader.h"

#include <cmath>
#include <charconv>
#include <filesystem>
#include <map>
#include <sstream>

namespace hphs {

std::string where(const std::string& file, const YAML::Node& node) {
  if (node && node.Mark().line >= 0) {
    return file + ":" + std::to_string(node.Mark().line + 1);
  }
  return file;
}

YAML::Node load_yaml_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a YAML file");
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
}

std::string describe(const Range& r) {
  auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  if (std::isinf(r.max)) return (r.min_exclusive ? "> " : ">= ") + num(r.min);
  if (std::isinf(r.min)) return "<= " + num(r.max);
  return std::string("in ") + (r.min_exclusive ? "(" : "[") + num(r.min) + ", " + num(r.max) + "]";
}

double parse_number(const std::string& text, const std::string& what, Range range) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InputError(what + ": expected a number, got '" + text + "'");
  if (!std::isfinite(v)) throw InputError(what + ": must be a finite number, got '" + text + "'");
  bool below = range.min_exclusive ? v <= range.min : v < range.min;
  if (below || v > range.max) throw InputError(what + ": " + text + " is out of range: must be " + describe(range));
  return v;
}

uint64_t parse_seed(const std::string& text, const std::string& what) {
  const bool digits = !text.empty() && text.size() <= 10 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoull(text) > kMaxSeed) {
    throw InputError(what + ": a seed is a whole number in [0, " + std::to_string(kMaxSeed) + "], got '" + text + "'");
  }
  return std::stoull(text);
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_ || node_.IsNull()) {
    throw InputError(file_ + ": " + (path_.empty() ? std::string("document") : "key '" + path_ + "'") +
                     " is empty; expected a mapping");
  }
  if (!node_.IsMap()) {
    throw InputError(where(file_, node_) + ": " +
                     (path_.empty() ? std::string("document") : "key '" + path_ + "'") +
                     " must be a mapping of key: value");
  }
  // yaml-cpp keeps duplicate keys and answers lookups with the first: a
  // second value would be silently ignored.
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw InputError(where(file_, kv.first) + ": " + (path_.empty() ? std::string("document") : "key '" + path_ + "'") +
                       ": keys must be plain names");
    }
    const std::string key = kv.first.Scalar();
    auto it = seen.find(key);
    if (it != seen.end()) {
      throw InputError(where(file_, kv.first) + ": key '" + key_path(key) + "' is given twice (first at line " +
                       std::to_string(it->second.Mark().line + 1) + ")");
    }
    seen.emplace(key, kv.first);
  }
}

MapReader MapReader::recorder(YAML::Node record, std::string path) {
  MapReader r(YAML::Node(YAML::NodeType::Map), "(defaults)", std::move(path));
  r.recording_ = true;
  r.record_ = record;
  return r;
}

namespace {

// The shortest decimal text that reads back to `v` (0.1, not 0.10000000000000001).
std::string number_text(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string emit_yaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

std::string MapReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  YAML::Node value = node_[key];
  throw InputError(where(file_, value ? value : node_) + ": key '" + key_path(key) + "': " + message);
}

void MapReader::fail_at(const YAML::Node& node, const std::string& key,
                        const std::string& message) const {
  throw InputError(where(file_, node) + ": key '" + key_path(key) + "': " + message);
}

bool MapReader::has(const std::string& key) const { return recording_ || static_cast<bool>(node_[key]); }

double MapReader::number_at(const YAML::Node& value, const std::string& key, Range range) const {
  if (!value.IsScalar()) fail_at(value, key, "expected a number");
  double v = 0.0;
  const std::string& text = value.Scalar();
  // yaml-cpp accepts ".nan" and ".inf"; neither is a valid parameter here.
  try {
    v = value.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(value, key, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(v)) fail_at(value, key, "must be a finite number, got '" + text + "'");
  bool below = range.min_exclusive ? v <= range.min : v < range.min;
  if (below || v > range.max) fail_at(value, key, "value " + text + " out of range: must be " + describe(range));
  return v;
}

void MapReader::get(const std::string& key, double* out, Range range) {
  used_.insert(key);
  if (recording_) record_[key] = number_text(*out);
  YAML::Node value = node_[key];
  if (!value) return;
  *out = number_at(value, key, range);
}

void MapReader::get(const std::string& key, int* out, Range range) {
  used_.insert(key);
  if (recording_) record_[key] = std::to_string(*out);
  YAML::Node value = node_[key];
  if (!value) return;
  double v = number_at(value, key, range);
  if (v != std::floor(v) || std::fabs(v) > 2e9) fail_at(value, key, "expected a whole number");
  *out = static_cast<int>(v);
}

void MapReader::get(const std::string& key, bool* out) {
  used_.insert(key);
  if (recording_) record_[key] = *out ? "true" : "false";
  YAML::Node value = node_[key];
  if (!value) return;
  if (!value.IsScalar()) fail_at(value, key, "expected true or false");
  const std::string& s = value.Scalar();
  if (s == "true") {
    *out = true;
  } else if (s == "false") {
    *out = false;
  } else {
    fail_at(value, key, "expected true or false, got '" + s + "'");
  }
}

void MapReader::get(const std::string& key, std::string* out) {
  used_.insert(key);
  if (recording_) record_[key] = *out;
  YAML::Node value = node_[key];
  if (!value) return;
  if (!value.IsScalar()) fail_at(value, key, "expected a string");
  *out = value.Scalar();
}

void MapReader::get(const std::string& key, std::vector<double>* out, size_t length) {
  used_.insert(key);
  if (recording_) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.SetStyle(YAML::EmitterStyle::Flow);
    for (double v : *out) list.push_back(number_text(v));
    record_[key] = list;
  }
  YAML::Node value = node_[key];
  if (!value) return;
  if (!value.IsSequence() || value.size() != length) {
    fail_at(value, key, "expected a list of " + std::to_string(length) + " numbers");
  }
  out->clear();
  for (const auto& item : value) out->push_back(number_at(item, key, {}));
}

double MapReader::require_number(const std::string& key, Range range) {
  if (!has(key)) fail(key, "missing required key");
  double v = 0.0;
  get(key, &v, range);
  return v;
}

std::string MapReader::require_string(const std::string& key) {
  if (!has(key)) fail(key, "missing required key");
  std::string s;
  get(key, &s);
  return s;
}

std::vector<double> MapReader::require_numbers(const std::string& key, size_t length) {
  if (!has(key)) fail(key, "missing required key");
  std::vector<double> v;
  get(key, &v, length);
  return v;
}

YAML::Node MapReader::child(const std::string& key) {
  used_.insert(key);
  return node_[key];
}

MapReader MapReader::child_map(const std::string& key) {
  used_.insert(key);
  if (recording_) {
    YAML::Node section(YAML::NodeType::Map);
    record_[key] = section;
    return recorder(section, key_path(key));
  }
  YAML::Node value = node_[key];
  if (!value) fail(key, "missing required section");
  if (!value.IsMap()) fail_at(value, key, "must be a mapping of key: value");
  return MapReader(value, file_, key_path(key));
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) {
      throw InputError(where(file_, kv.first) + ": unknown key '" + key_path(key) + "'");
    }
  }
}

}  // namespace hphs
