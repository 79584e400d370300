// Gazebo SDF worlds as scenes.
//
// Every collision of every model becomes a primitive of the 2.5-D world:
// boxes stay boxes, cylinders stay cylinders, spheres become cylinders of
// their radius over their height, meshes take their stand-in from a
// footprint table. Poses and scales come from the world's <state> section
// when it has one (Gazebo applies it at load time), from the models'
// <pose> otherwise. 2.5-D means roll and pitch are not applied to shapes:
// a primitive keeps its upright footprint and the height range of its
// upright extent. Left out: plane geometry, models that are only a camera,
// and whatever lies wholly below the floor. See worlds/README.md.
#pragma once

#include <string>

#include "sim/world.h"

namespace hphs {

// Loads an SDF world; the footprint table is `mesh_footprints.csv` beside
// it (columns uri,kind,size_x,size_y,radius,zmin,zmax[,note]), needed only
// when the world has meshes. The start is (0, 0, 0) unless overridden.
// Throws InputError naming file, line and element.
World load_sdf(const std::string& path);

}  // namespace hphs
