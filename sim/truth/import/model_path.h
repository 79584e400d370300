// Where Gazebo finds a model: `model://NAME/rest` URIs, the folders searched
// for NAME, and the SDF file a model folder's `model.config` chooses.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hphs {

// The SDF versions this importer reads; model.config entries above it are
// passed over, as Gazebo passes over versions newer than its own.
// Versions compare as major.minor integers (1.11 is newer than 1.7).
constexpr int kMaxSdfMajor = 1;
constexpr int kMaxSdfMinor = 11;

// The folders searched for `model://NAME`, in Gazebo's order: the
// --model-path folders as given, then GZ_SIM_RESOURCE_PATH,
// IGN_GAZEBO_RESOURCE_PATH and GAZEBO_MODEL_PATH (each colon-separated).
// Empty entries are dropped; folders that do not exist are kept (they are
// named when a search fails).
std::vector<std::string> model_search_path(const std::vector<std::string>& model_paths);

// "dir1, dir2" or "no folders (give --model-path DIR or set GZ_SIM_RESOURCE_PATH)".
std::string describe_search_path(const std::vector<std::string>& dirs);

// A URI split into the model it names and the path inside that model:
// `model://table/meshes/t.dae` is {"table", "meshes/t.dae"}. `package://`
// is read as `model://` (ROS packages laid out as model folders).
struct ModelUri {
  std::string model;
  std::string rest;
};
std::optional<ModelUri> parse_model_uri(const std::string& uri);

// The folder `dirs[i]/NAME` of the first folder holding one, or nothing.
std::optional<std::string> find_model_dir(const std::string& name, const std::vector<std::string>& dirs);

// The folder of a model-server URI
// (https://fuel.gazebosim.org/1.0/OWNER/models/NAME[/VERSION]) in Gazebo's
// download cache, if it was downloaded: GZ_FUEL_CACHE_PATH, else
// ~/.gz/fuel, then ~/.ignition/fuel; inside, HOST/OWNER/models/NAME/VERSION
// (names compared without case; the highest version without one). `searched`
// gets the cache folders looked in.
std::optional<std::string> find_fuel_model(const std::string& uri, std::vector<std::string>* searched);

// The SDF file of a model folder: the entry of `model.config` with the
// highest version not above 1.11, or `model.sdf` when the folder
// has no model.config. Throws InputError naming model.config and its line
// (malformed XML, no usable <sdf> entry, a chosen file that is absent).
std::string model_sdf_file(const std::string& model_dir);

}  // namespace hphs
