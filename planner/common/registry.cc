#include "planner/common/registry.h"

#include <algorithm>
#include <stdexcept>

namespace hphs {

namespace {

// Runs are filed under runs/<scene>/<planner>/: a name is one folder name.
bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.' || s[0] == '-') return false;
  return s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") == std::string::npos;
}

}  // namespace

void PlannerRegistry::check(const PlannerEntry& e) const {
  const std::string who = e.origin.empty() ? "planner '" + e.name + "'" : e.origin + ": planner '" + e.name + "'";
  if (!valid_name(e.name)) {
    throw InputError(who + ": a planner's name is 1 to 100 letters, digits, '_', '-' or '.', not starting with '.' or '-'");
  }
  if (!e.read || !e.make || !e.defaults.has_value()) {
    throw InputError(who + ": a planner needs defaults, a reader and a factory");
  }
  std::vector<std::string> labels{e.name};
  for (const PlannerVariant& v : e.variants) {
    if (!valid_name(v.label)) throw InputError(who + ": variant label '" + v.label + "' is not a folder name");
    labels.push_back(v.label);
  }
  for (const auto& other : entries_) {
    std::vector<std::string> taken{other->name};
    for (const PlannerVariant& v : other->variants) taken.push_back(v.label);
    for (const std::string& l : labels) {
      if (std::find(taken.begin(), taken.end(), l) == taken.end()) continue;
      const std::string kind = other->origin == "built-in" ? "a built-in planner" : "the planner of " + other->origin;
      throw InputError(who + ": the name '" + l + "' is taken by " + kind + " ('" + other->name +
                       "'); give the planner another name");
    }
  }
}

void PlannerRegistry::add(PlannerEntry e) {
  check(e);
  entries_.push_back(std::make_unique<PlannerEntry>(std::move(e)));
}

const PlannerEntry* PlannerRegistry::find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e->name == name) return e.get();
  }
  return nullptr;
}

const PlannerEntry& PlannerRegistry::require(const std::string& name, const std::string& what) const {
  const PlannerEntry* e = find(name);
  if (e == nullptr) {
    std::string hint = "; a plugin's planner needs --plugin FILE.so";
    for (const PlannerEntry* x : entries()) {
      for (const PlannerVariant& v : x->variants) {
        if (v.label == name) hint = "; '" + name + "' is a variant of '" + x->name + "': " + v.summary;
      }
    }
    throw InputError(what + ": unknown planner '" + name + "' (known: " + names_text() + hint + ")");
  }
  return *e;
}

std::vector<const PlannerEntry*> PlannerRegistry::entries() const {
  std::vector<const PlannerEntry*> out;
  for (const auto& e : entries_) out.push_back(e.get());
  std::stable_sort(out.begin(), out.end(), [](const PlannerEntry* a, const PlannerEntry* b) {
    return a->rank != b->rank ? a->rank < b->rank : a->name < b->name;
  });
  return out;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::vector<std::string> out;
  for (const PlannerEntry* e : entries()) out.push_back(e->name);
  return out;
}

std::vector<std::string> PlannerRegistry::table_order() const {
  std::vector<std::string> out;
  for (const PlannerEntry* e : entries()) {
    out.push_back(e->name);
    for (const PlannerVariant& v : e->variants) out.push_back(v.label);
  }
  return out;
}

std::string PlannerRegistry::names_text() const {
  std::string out;
  for (const std::string& n : names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string PlannerRegistry::options_yaml(const std::string& name, const std::any& options) const {
  const PlannerEntry& e = require(name, "planner");
  YAML::Node root(YAML::NodeType::Map);
  MapReader top = MapReader::recorder(root);
  MapReader section = top.child_map(name);
  std::any copy = options;  // the recorder leaves values as they are; read() wants them writable
  e.read(section, &copy);
  return emit_yaml(root);
}

PlannerRegistry& planner_registry() {
  static PlannerRegistry registry;
  return registry;
}

std::any& PlannerOptionsSet::get(const std::string& name) {
  auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  return values_.emplace(name, planner_registry().require(name, "planner options").defaults).first->second;
}

const std::any& PlannerOptionsSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  return planner_registry().require(name, "planner options").defaults;
}

void PlannerOptionsSet::throw_type_mismatch(const std::string& name, const char* wanted, const char* held) {
  // A programming error (the accessor's type is not the planner's), not a user's.
  throw std::logic_error("options of planner '" + name + "' are a " + held + ", not a " + wanted);
}

namespace {
std::vector<PlannerEntry>* g_capture = nullptr;
}  // namespace

void registry_detail::capture_registrations(std::vector<PlannerEntry>* into) { g_capture = into; }

registry_detail::Registration::Registration(PlannerEntry entry) {
  if (g_capture != nullptr) {
    g_capture->push_back(std::move(entry));
    return;
  }
  entry.origin = "built-in";
  planner_registry().add(std::move(entry));
}

}  // namespace hphs
