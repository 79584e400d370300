// Mesh collisions as 2.5-D primitives.
//
// read_mesh() reads a mesh file (COLLADA, STL, OBJ and the other formats
// Assimp knows) into triangles; mesh_footprint() turns triangles, already
// in the world frame, into `polygon` primitives with height ranges: the
// mesh is cut into height bands where its cross-section changes, and each
// band's cross-section is rasterised, traced and simplified. The method
// and its limits are in worlds/README.md (SDF section).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/truth/world.h"

namespace hphs {

using Point3 = std::array<double, 3>;      // x, y, z (m)
using Triangle3 = std::array<Point3, 3>;  // counter-clockwise seen from outside

// Triangles in the mesh's own frame, z up, in metres: node transforms
// applied; for COLLADA also <unit>, while <up_axis> is ignored as Gazebo
// ignores it. Throws InputError starting with `path`
// for a file that is absent, unreadable, corrupt or has no triangles.
std::vector<Triangle3> read_mesh(const std::string& path);

struct MeshFootprintOptions {
  double cell_m = 0.02;              // raster cell of the cross-sections
  double level_tolerance_m = 0.005;  // vertex heights closer than this are one level
  int max_levels = 128;              // more distinct heights are resampled evenly
};

// Polygon primitives (simple, counter-clockwise) named `name` covering
// the triangles' footprint band by band, only above z = 0. Open surfaces
// (a single sheet) become walls one raster cell thick.
std::vector<Primitive> mesh_footprint(const std::vector<Triangle3>& triangles, const std::string& name,
                                      const MeshFootprintOptions& options = {});

}  // namespace hphs
