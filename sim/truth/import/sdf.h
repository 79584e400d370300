// Gazebo SDF worlds and models as scenes.
//
// Every collision of every model becomes primitives of the 2.5-D world:
// boxes stay boxes, cylinders stay cylinders, spheres become cylinders of
// their radius over their height, meshes become polygons band by band
// (sim/truth/import/mesh.h) unless the footprint table beside the world names a
// stand-in for them. Models nest, and `<include>` brings in a model folder
// found through `model://` as Gazebo finds it (sim/truth/import/model_path.h).
// Poses compose in 3-D through parents and the `relative_to` frames of
// SDF 1.7+; the world's <state> section, when there is one, places the
// world's models (Gazebo applies it at load time). 2.5-D means roll and
// pitch are not applied to box and cylinder shapes: a primitive keeps its
// upright footprint and the height range of its upright extent (meshes
// take their full 3-D pose, vertex by vertex). Left out: plane geometry,
// models that are only a camera, includes without collision geometry (one
// note each), and whatever lies wholly below the floor. See
// worlds/README.md.
#pragma once

#include <string>
#include <vector>

#include "sim/truth/import/mesh.h"
#include "sim/truth/world.h"

namespace hphs {

struct SdfOptions {
  // Searched for `model://NAME` before GZ_SIM_RESOURCE_PATH,
  // IGN_GAZEBO_RESOURCE_PATH and GAZEBO_MODEL_PATH (--model-path).
  std::vector<std::string> model_paths;
  MeshFootprintOptions mesh;
};

// Loads an SDF world, a model's SDF file (a <model> instead of a <world>)
// or a model folder (with model.config or model.sdf). The footprint table
// is `mesh_footprints.csv` beside the file (columns
// uri,kind,size_x,size_y,radius,zmin,zmax[,note]); it is optional and
// takes precedence over a mesh's own triangles. The start is (0, 0, 0)
// unless overridden. What was skipped is appended to `notes` as one line
// each ("FILE:LINE: include 'model://sun' holds no collision geometry;
// skipped"), or printed to stderr as "hphs-sim: note: ..." when `notes` is
// null. Throws InputError naming file, line and element, or the URI and the
// folders searched.
World load_sdf(const std::string& path, const SdfOptions& options = {}, std::vector<std::string>* notes = nullptr);

}  // namespace hphs
