#include "sim/yaml_reader.h"

#include <cmath>
#include <sstream>

namespace hphs {

std::string where(const std::string& file, const YAML::Node& node) {
  if (node && node.Mark().line >= 0) {
    return file + ":" + std::to_string(node.Mark().line + 1);
  }
  return file;
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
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

bool MapReader::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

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
  if (below || v > range.max) {
    std::ostringstream msg;
    msg << "value " << text << " out of range: must be ";
    if (std::isinf(range.max)) {
      msg << (range.min_exclusive ? "> " : ">= ") << range.min;
    } else {
      msg << "in [" << range.min << ", " << range.max << "]";
    }
    fail_at(value, key, msg.str());
  }
  return v;
}

void MapReader::get(const std::string& key, double* out, Range range) {
  used_.insert(key);
  YAML::Node value = node_[key];
  if (!value) return;
  *out = number_at(value, key, range);
}

void MapReader::get(const std::string& key, int* out, Range range) {
  used_.insert(key);
  YAML::Node value = node_[key];
  if (!value) return;
  double v = number_at(value, key, range);
  if (v != std::floor(v) || std::fabs(v) > 2e9) fail_at(value, key, "expected a whole number");
  *out = static_cast<int>(v);
}

void MapReader::get(const std::string& key, bool* out) {
  used_.insert(key);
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
  YAML::Node value = node_[key];
  if (!value) return;
  if (!value.IsScalar()) fail_at(value, key, "expected a string");
  *out = value.Scalar();
}

void MapReader::get(const std::string& key, std::vector<double>* out, size_t length) {
  used_.insert(key);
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
