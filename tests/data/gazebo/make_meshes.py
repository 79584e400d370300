#!/usr/bin/env python3
"""Writes the two meshes of the Gazebo test tree (run from this folder).

office_room/meshes/walls.dae: COLLADA, Z_UP, metres. A room 8 m x 6 m inside
(x -4..4, y -3..3), walls 0.2 m thick and 2.5 m high, and a partition at
x 1.0..1.2 with a door from y 0.5 to 1.5 under a lintel from z 2.0 to 2.5.
Seven boxes, 84 triangles.

furniture/meshes/table.stl: ASCII STL at half size (the SDF scales it by 2):
a top 0.6 x 0.3 x 0.02 at z 0.355..0.375 on four legs 0.025 square, 60
triangles. Scaled: a 1.2 x 0.6 top at z 0.71..0.75, legs 0.05 square whose
centres are at (+-0.535, +-0.235), from the floor to 0.71.
"""

def box(x0, x1, y0, y1, z0, z1):
    """Twelve outward-facing (counter-clockwise seen from outside) triangles."""
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    # corners: index = 4*iz + 2*iy + ix
    quads = [(0, 2, 3, 1), (4, 5, 7, 6),  # bottom (-z), top (+z)
             (0, 1, 5, 4), (2, 6, 7, 3),  # -y, +y
             (0, 4, 6, 2), (1, 3, 7, 5)]  # -x, +x
    tris = []
    for a, b, c, d in quads:
        tris.append((v[a], v[b], v[c]))
        tris.append((v[a], v[c], v[d]))
    return tris

def fmt(x):
    return ("%.4f" % x).rstrip("0").rstrip(".")

walls = []
for b in [(-4.2, 4.2, -3.2, -3.0, 0, 2.5), (-4.2, 4.2, 3.0, 3.2, 0, 2.5),
          (-4.2, -4.0, -3.0, 3.0, 0, 2.5), (4.0, 4.2, -3.0, 3.0, 0, 2.5),
          (1.0, 1.2, -3.0, 0.5, 0, 2.5), (1.0, 1.2, 1.5, 3.0, 0, 2.5),
          (1.0, 1.2, 0.5, 1.5, 2.0, 2.5)]:
    walls += box(*b)
positions = " ".join(fmt(c) for t in walls for p in t for c in p)
indices = " ".join(str(i) for i in range(3 * len(walls)))
with open("models/office_room/meshes/walls.dae", "w") as f:
    f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<!-- Written by tests/data/gazebo/make_meshes.py: the office room's walls. -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="walls" name="walls">
      <mesh>
        <source id="walls-pos">
          <float_array id="walls-pos-array" count="{9 * len(walls)}">{positions}</float_array>
          <technique_common>
            <accessor source="#walls-pos-array" count="{3 * len(walls)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="walls-vtx"><input semantic="POSITION" source="#walls-pos"/></vertices>
        <triangles count="{len(walls)}">
          <input semantic="VERTEX" source="#walls-vtx" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="walls-node" name="walls"><instance_geometry url="#walls"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")

table = box(-0.3, 0.3, -0.15, 0.15, 0.355, 0.375)
for sx in (-1, 1):
    for sy in (-1, 1):
        cx, cy = sx * 0.2675, sy * 0.1175
        table += box(cx - 0.0125, cx + 0.0125, cy - 0.0125, cy + 0.0125, 0, 0.355)
with open("models/furniture/meshes/table.stl", "w") as f:
    f.write("solid table\n")
    for t in table:
        f.write("  facet normal 0 0 0\n    outer loop\n")
        for p in t:
            f.write("      vertex " + " ".join(fmt(c) for c in p) + "\n")
        f.write("    endloop\n  endfacet\n")
    f.write("endsolid table\n")
