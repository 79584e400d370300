// Strict YAML reading for every loader of the project (worlds, configs).
//
// A MapReader walks one YAML mapping: each typed getter marks its key as
// used, and finish() rejects every key that was not asked for. All errors
// are InputError with "file:line: key 'a.b.c': what is wrong", so a user
// can go straight to the offending line. Loaders catch nothing: the error
// travels to the command line, which prints it and exits non-zero.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/core/errors.h"

namespace hphs {

// Loads a YAML file; parse errors become InputError naming file and line.
YAML::Node load_yaml_file(const std::string& path);

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false}; }
};

class MapReader {
 public:
  // `path` is the dotted key path of this mapping ("" at the document root).
  MapReader(const YAML::Node& node, std::string file, std::string path);

  // A reader that reads nothing and records: every getter leaves *out as it
  // is and writes its value into `record` under the key, every has() is
  // true, so a component's reader run through it lists that component's
  // options with their current values (`hphs-sim planners --options`, and
  // the tests that shipped files hold the defaults in code).
  static MapReader recorder(YAML::Node record, std::string path = "");
  bool recording() const { return recording_; }

  bool has(const std::string& key) const;

  // Optional getters: leave *out unchanged when the key is absent.
  void get(const std::string& key, double* out, Range range = {});
  void get(const std::string& key, int* out, Range range = {});
  void get(const std::string& key, bool* out);
  void get(const std::string& key, std::string* out);
  // A fixed-length list of finite numbers, e.g. a point [x, y].
  void get(const std::string& key, std::vector<double>* out, size_t length);

  // Required variants: absent key is an error.
  double require_number(const std::string& key, Range range = {});
  std::string require_string(const std::string& key);
  std::vector<double> require_numbers(const std::string& key, size_t length);

  // A nested mapping or a sequence; marks the key used. Returns a null node
  // if absent.
  YAML::Node child(const std::string& key);
  MapReader child_map(const std::string& key);

  // Rejects keys that no getter asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_at(const YAML::Node& node, const std::string& key,
                            const std::string& message) const;

  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
  bool recording_ = false;
  YAML::Node record_;
  double number_at(const YAML::Node& value, const std::string& key, Range range) const;
};

// Strict text-to-number parsing for flags and list items: the whole text
// is one finite number inside `range` (a seed: a whole number in
// [0, kMaxSeed]). Throws InputError "what: ..." with a readable range.
constexpr uint64_t kMaxSeed = 4294967295ull;
double parse_number(const std::string& text, const std::string& what, Range range);
uint64_t parse_seed(const std::string& text, const std::string& what);
// The range in words: "> 0", "in [1, 100]", "in (0, 86400]".
std::string describe(const Range& range);

// A recorder's YAML as text, one key a line (numbers as the shortest text
// that reads back to the same double).
std::string emit_yaml(const YAML::Node& node);

// "file:line" for a node (line is 1-based), or "file" when unknown.
std::string where(const std::string& file, const YAML::Node& node);

}  // namespace hphs
