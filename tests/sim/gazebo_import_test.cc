// Gazebo worlds as users have them: model:// includes, model folders,
// nested models and frames, and mesh collisions (tests/data/gazebo).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/config.h"
#include "app/runner.h"
#include "sim/truth/generate.h"
#include "sim/truth/import/mesh.h"
#include "sim/truth/import/model_path.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/import/sdf.h"
#include "sim/core/yaml_reader.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

const char* kTree = "tests/data/gazebo/models";
const char* kWorld = "tests/data/gazebo/office.world";

// How far a traced footprint may reach beyond the true one: the raster
// cell (0.02 m) drawn, grown by one cell, traced through cell centres.
constexpr double kGrowth = 0.0301;

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("hphs_gazebo_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

SdfOptions tree_options() {
  SdfOptions o;
  o.model_paths = {kTree};
  return o;
}

std::vector<const Primitive*> named(const World& w, const std::string& name) {
  std::vector<const Primitive*> out;
  for (const Primitive& p : w.primitives) {
    if (p.name == name) out.push_back(&p);
  }
  return out;
}

Box2 bounds_of(const Primitive& p) { return p.bounds(); }

bool covered(const std::vector<const Primitive*>& parts, double z_min, Vec2 q) {
  for (const Primitive* p : parts) {
    if (std::fabs(p->z_min - z_min) < 1e-6 && point_in_polygon(p->vertices, q)) return true;
  }
  return false;
}

// Every traced polygon is simple and counter-clockwise, as the world
// loader demands of a polygon primitive.
void expect_valid_polygons(const World& w) {
  for (const Primitive& p : w.primitives) {
    if (p.type != PrimitiveType::kPolygon) continue;
    EXPECT_GT(polygon_area(p.vertices), 0.0) << p.name;
  }
}

TEST(GazeboImport, ModelTreeMatchesHandComputedFootprints) {
  std::vector<std::string> notes;
  World w = load_sdf(kWorld, tree_options(), &notes);
  EXPECT_EQ(w.name, "office");
  // The sun and the ground plane (local) and the sun (model server): one note each.
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[0], "tests/data/gazebo/office.world:8: include 'model://sun' holds no collision geometry; skipped");
  EXPECT_NE(notes[1].find(":9: include 'model://ground_plane' holds no collision geometry; skipped"), std::string::npos);
  EXPECT_NE(notes[2].find("fuel.gazebosim.org"), std::string::npos);
  expect_valid_polygons(w);

  // model.config chose model-1_7.sdf: the 1.6 file's crate is absent.
  EXPECT_TRUE(named(w, "furniture/old_crate").empty());

  // The cabinet: a box of the furniture model, moved by the include's pose (-0.5, 0.5).
  auto cabinet = named(w, "furniture/cabinet");
  ASSERT_EQ(cabinet.size(), 1u);
  EXPECT_EQ(cabinet[0]->type, PrimitiveType::kBox);
  EXPECT_NEAR(cabinet[0]->center.x, -3.0, 1e-9);
  EXPECT_NEAR(cabinet[0]->center.y, -1.0, 1e-9);
  EXPECT_NEAR(cabinet[0]->size.x, 0.5, 1e-9);
  EXPECT_NEAR(cabinet[0]->z_min, 0.0, 1e-9);
  EXPECT_NEAR(cabinet[0]->z_max, 1.0, 1e-9);

  // The bin: placed relative_to the desk inside the nested, turned desk set:
  // corner (-2.5, 1.5), desk 0.5 m along the set's x (turned to +y) at
  // (-2.5, 2.0), bin 1 m along the desk's y (turned to -x) at (-3.5, 2.0).
  auto bin = named(w, "furniture/desk_set/bin");
  ASSERT_EQ(bin.size(), 1u);
  EXPECT_EQ(bin[0]->type, PrimitiveType::kCylinder);
  EXPECT_NEAR(bin[0]->center.x, -3.5, 1e-9);
  EXPECT_NEAR(bin[0]->center.y, 2.0, 1e-9);
  EXPECT_NEAR(bin[0]->radius, 0.15, 1e-9);
  EXPECT_NEAR(bin[0]->z_max, 0.6, 1e-9);

  // The table (STL, scale 2, turned by 90 degrees at (-2.5, 2.0)): four
  // legs 0.05 m square from the floor to 0.71 m, and a 0.6 x 1.2 top
  // from 0.71 to 0.75 m.
  auto desk = named(w, "furniture/desk_set/desk");
  ASSERT_EQ(desk.size(), 5u);
  std::vector<Vec2> legs = {{-2.735, 1.465}, {-2.265, 1.465}, {-2.735, 2.535}, {-2.265, 2.535}};
  int leg_parts = 0;
  for (const Primitive* p : desk) {
    ASSERT_EQ(p->type, PrimitiveType::kPolygon);
    Box2 b = bounds_of(*p);
    if (p->z_max < 0.72) {
      ++leg_parts;
      EXPECT_NEAR(p->z_min, 0.0, 1e-6);
      EXPECT_NEAR(p->z_max, 0.71, 1e-6);
      Vec2 c{0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)};
      double best = 1e9;
      for (Vec2 l : legs) best = std::min(best, std::hypot(c.x - l.x, c.y - l.y));
      EXPECT_LT(best, 0.015);
      EXPECT_GE(b.max_x - b.min_x, 0.05 - 1e-6);
      EXPECT_LE(b.max_x - b.min_x, 0.05 + 2 * kGrowth);
    } else {
      EXPECT_NEAR(p->z_min, 0.71, 1e-6);
      EXPECT_NEAR(p->z_max, 0.75, 1e-6);
      EXPECT_NEAR(b.min_x, -2.8, kGrowth);
      EXPECT_NEAR(b.max_x, -2.2, kGrowth);
      EXPECT_NEAR(b.min_y, 1.4, kGrowth);
      EXPECT_NEAR(b.max_y, 2.6, kGrowth);
      EXPECT_LE(b.min_x, -2.8 + 1e-6);
      EXPECT_GE(b.max_y, 2.6 - 1e-6);
    }
  }
  EXPECT_EQ(leg_parts, 4);

  // The walls (COLLADA): two bands, the door open below the lintel.
  auto walls = named(w, "office/room/walls");
  ASSERT_GE(walls.size(), 2u);
  double area_low = 0, area_high = 0;
  for (const Primitive* p : walls) {
    bool low = std::fabs(p->z_min) < 1e-6 && std::fabs(p->z_max - 2.0) < 1e-6;
    bool high = std::fabs(p->z_min - 2.0) < 1e-6 && std::fabs(p->z_max - 2.5) < 1e-6;
    EXPECT_TRUE(low || high) << p->z_min << ".." << p->z_max;
    (low ? area_low : area_high) += polygon_area(p->vertices);
  }
  // Ring 8.4 x 6.4 around 8 x 6, and the partition (5 m below the lintel, 6 m above).
  EXPECT_GT(area_low, 5.76 + 1.0);
  EXPECT_LT(area_low, 5.76 + 1.0 + 70 * kGrowth);
  EXPECT_GT(area_high, 5.76 + 1.2);
  EXPECT_LT(area_high, 5.76 + 1.2 + 70 * kGrowth);
  for (double z : {0.0, 2.0}) {
    SCOPED_TRACE(z);
    for (Vec2 q : std::vector<Vec2>{{0, -3.1}, {0, 3.1}, {-4.1, 0}, {4.1, 0}, {-4.1, -3.1}, {4.1, 3.1},
                                    {1.1, -1.0}, {1.1, 2.0}, {-1.5, -3.1}, {2.6, 3.1}}) {
      EXPECT_TRUE(covered(walls, z, q)) << q.x << ", " << q.y;
    }
    const double m = kGrowth + 0.01;
    for (Vec2 q : std::vector<Vec2>{{0, 0}, {0, -3.0 + m}, {0, 3.2 + m}, {-4.0 + m, 0}, {4.2 + m, 1.0},
                                    {1.0 - m, -1.0}, {1.2 + m, 2.0}, {-4.2 - m, -3.2 - m}}) {
      EXPECT_FALSE(covered(walls, z, q)) << q.x << ", " << q.y;
    }
  }
  EXPECT_FALSE(covered(walls, 0.0, {1.1, 1.0}));  // the door
  EXPECT_TRUE(covered(walls, 2.0, {1.1, 1.0}));   // the lintel over it
}

TEST(GazeboImport, ModelPathsFollowGazebosOrder) {
  setenv("GZ_SIM_RESOURCE_PATH", "/gz/a::/gz/b", 1);
  setenv("IGN_GAZEBO_RESOURCE_PATH", "/ign", 1);
  setenv("GAZEBO_MODEL_PATH", "/classic", 1);
  EXPECT_EQ(model_search_path({"cli"}), (std::vector<std::string>{"cli", "/gz/a", "/gz/b", "/ign", "/classic"}));
  // The environment alone finds the models (no --model-path).
  setenv("GAZEBO_MODEL_PATH", kTree, 1);
  std::vector<std::string> notes;
  World w = load_sdf(kWorld, {}, &notes);
  EXPECT_EQ(w.primitives.size(), load_sdf(kWorld, tree_options(), &notes).primitives.size());
  unsetenv("GZ_SIM_RESOURCE_PATH");
  unsetenv("IGN_GAZEBO_RESOURCE_PATH");
  unsetenv("GAZEBO_MODEL_PATH");
  EXPECT_TRUE(model_search_path({}).empty());

  auto uri = parse_model_uri("model://table/meshes/t.dae");
  ASSERT_TRUE(uri);
  EXPECT_EQ(uri->model, "table");
  EXPECT_EQ(uri->rest, "meshes/t.dae");
  EXPECT_FALSE(parse_model_uri("meshes/t.dae"));
  EXPECT_FALSE(parse_model_uri("model://"));
}

TEST(GazeboImport, ModelConfigPicksTheNewestSdfItReads) {
  EXPECT_EQ(fs::path(model_sdf_file(std::string(kTree) + "/furniture")).filename(), "model-1_7.sdf");
  fs::path d = temp_dir("config");
  write(d / "plain/model.sdf", "<sdf/>");
  EXPECT_EQ(fs::path(model_sdf_file((d / "plain").string())).filename(), "model.sdf");
  write(d / "minor/a.sdf", "");
  write(d / "minor/b.sdf", "");
  write(d / "minor/model.config", "<model>\n<sdf version='1.11'>b.sdf</sdf>\n<sdf version='1.9'>a.sdf</sdf>\n</model>");
  EXPECT_EQ(fs::path(model_sdf_file((d / "minor").string())).filename(), "b.sdf");  // 1.11 > 1.9
  struct Case {
    std::string config, expect;
  };
  for (const Case& c : std::vector<Case>{
           {"<model>\n<sdf version='one'>a.sdf</sdf>\n</model>", "model.config:2: <sdf>: version 'one' is not MAJOR.MINOR"},
           {"<model>\n<sdf version='2.0'>a.sdf</sdf>\n</model>", "model.config:1: <model>: no <sdf> entry of version 1.11"},
           {"<model>\n<sdf version='1.7'>absent.sdf</sdf>\n</model>", "model.config:2: <sdf>: 'absent.sdf' is not a file"},
           {"<model>\n<sdf version='1.7'></sdf>\n</model>", "model.config:2: <sdf>: names no file"},
           {"<model>\n<sdf", "model.config:2: malformed XML"},
           {"<robot/>", "model.config:1: the root element must be <model>"},
       }) {
    write(d / "bad/model.config", c.config);
    std::string err = error_of([&] { model_sdf_file((d / "bad").string()); });
    EXPECT_NE(err.find(c.expect), std::string::npos) << "got: " << err;
  }
  EXPECT_NE(error_of([&] { model_sdf_file((d / "nothing").string()); }).find("neither model.config nor model.sdf"),
            std::string::npos);
}

TEST(GazeboImport, ModelFolderAndModelFileAreScenes) {
  SceneOptions o;
  o.model_paths = {kTree};
  o.start = Pose2{-2.5, 0.0, 0.0};
  World folder = load_scene(std::string(kTree) + "/furniture", o);
  EXPECT_EQ(folder.name, "furniture");
  EXPECT_EQ(folder.primitives.size(), 7u);  // four legs, a top, a bin, a cabinet
  auto cabinet = named(folder, "furniture/cabinet");
  ASSERT_EQ(cabinet.size(), 1u);
  EXPECT_NEAR(cabinet[0]->center.x, -2.5, 1e-9);  // no include pose here
  World file = load_scene(std::string(kTree) + "/furniture/model-1_7.sdf", o);
  EXPECT_EQ(file.primitives.size(), 7u);
  EXPECT_NE(error_of([] { load_scene("tests/data"); }).find("not a Gazebo model folder"), std::string::npos);
}

TEST(GazeboImport, FootprintTableTakesPrecedenceOverTheMesh) {
  fs::path d = temp_dir("csv");
  write(d / "mesh_footprints.csv",
        "uri,kind,size_x,size_y,radius,zmin,zmax\nmodel://furniture/meshes/table.stl,box,1.2,0.6,,0,0.75\n");
  write(d / "w.world",
        "<sdf version='1.7'><world name='w'><model name='m'><link name='l'>"
        "<collision name='t'><geometry><mesh><uri>model://furniture/meshes/table.stl</uri></mesh></geometry></collision>"
        "<collision name='w'><pose>3 0 0 0 0 0</pose><geometry><mesh><uri>model://office_room/meshes/walls.dae</uri>"
        "</mesh></geometry></collision></link></model></world></sdf>");
  World w = load_sdf((d / "w.world").string(), tree_options());
  ASSERT_GE(w.primitives.size(), 3u);
  EXPECT_EQ(w.primitives[0].type, PrimitiveType::kBox);  // the table: its stand-in
  EXPECT_NEAR(w.primitives[0].size.x, 1.2, 1e-12);
  for (size_t i = 1; i < w.primitives.size(); ++i) EXPECT_EQ(w.primitives[i].type, PrimitiveType::kPolygon);
}

// A mesh written for a test, as COLLADA (with an up axis) or ASCII STL.
std::string collada(const std::vector<Triangle3>& tris, const std::string& up) {
  std::string pos, idx;
  for (const Triangle3& t : tris) {
    for (const Point3& v : t) pos += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " ";
  }
  for (size_t i = 0; i < 3 * tris.size(); ++i) idx += std::to_string(i) + " ";
  return "<?xml version='1.0'?><COLLADA xmlns='http://www.collada.org/2005/11/COLLADASchema' version='1.4.1'>"
         "<asset><unit meter='1'/><up_axis>" + up + "</up_axis></asset><library_geometries><geometry id='g'><mesh>"
         "<source id='p'><float_array id='pa' count='" + std::to_string(9 * tris.size()) + "'>" + pos +
         "</float_array><technique_common><accessor source='#pa' count='" + std::to_string(3 * tris.size()) +
         "' stride='3'><param name='X' type='float'/><param name='Y' type='float'/><param name='Z' type='float'/>"
         "</accessor></technique_common></source><vertices id='v'><input semantic='POSITION' source='#p'/></vertices>"
         "<triangles count='" + std::to_string(tris.size()) + "'><input semantic='VERTEX' source='#v' offset='0'/><p>" +
         idx + "</p></triangles></mesh></geometry></library_geometries><library_visual_scenes><visual_scene id='s'>"
         "<node id='n'><instance_geometry url='#g'/></node></visual_scene></library_visual_scenes>"
         "<scene><instance_visual_scene url='#s'/></scene></COLLADA>";
}

// A box as 12 outward-facing triangles.
std::vector<Triangle3> box_triangles(double x0, double x1, double y0, double y1, double z0, double z1) {
  std::vector<Point3> v;
  for (double z : {z0, z1}) {
    for (double y : {y0, y1}) {
      for (double x : {x0, x1}) v.push_back({x, y, z});
    }
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Triangle3> t;
  for (const auto& q : quads) {
    t.push_back({v[q[0]], v[q[1]], v[q[2]]});
    t.push_back({v[q[0]], v[q[2]], v[q[3]]});
  }
  return t;
}

TEST(GazeboMesh, ColladaUnitAppliesAndUpAxisIsIgnoredAsGazeboDoes) {
  fs::path d = temp_dir("up");
  std::string y_up = collada(box_triangles(0, 1, 0, 1.5, 0, 0.5), "Y_UP");
  write(d / "y.dae", y_up);
  std::vector<Primitive> y = mesh_footprint(read_mesh((d / "y.dae").string()), "y");
  ASSERT_EQ(y.size(), 1u);
  EXPECT_NEAR(y[0].z_min, 0.0, 1e-6);
  EXPECT_NEAR(y[0].z_max, 0.5, 1e-6);
  Box2 b = y[0].bounds();
  EXPECT_NEAR(b.max_y, 1.5, kGrowth);
  // In inches (0.0254 m), as SketchUp writes them.
  std::string inches = y_up;
  inches.replace(inches.find("<unit meter='1'/>"), 17, "<unit meter='0.0254'/>");
  write(d / "in.dae", inches);
  std::vector<Primitive> in = mesh_footprint(read_mesh((d / "in.dae").string()), "in");
  ASSERT_FALSE(in.empty());
  EXPECT_NEAR(in[0].z_max, 0.5 * 0.0254, 1e-6);
}

TEST(GazeboMesh, SheetsKeepAThicknessAndFlatOrSunkenMeshesVanish) {
  // One vertical quad, 2 m long, no thickness: a thin wall.
  std::vector<Triangle3> sheet = {Triangle3{Point3{0, 0, 0}, Point3{2, 0, 0}, Point3{2, 0, 1}},
                                  Triangle3{Point3{0, 0, 0}, Point3{2, 0, 1}, Point3{0, 0, 1}}};
  std::vector<Primitive> wall = mesh_footprint(sheet, "sheet");
  ASSERT_EQ(wall.size(), 1u);
  Box2 b = wall[0].bounds();
  EXPECT_NEAR(b.min_x, 0.0, kGrowth);
  EXPECT_NEAR(b.max_x, 2.0, kGrowth);
  EXPECT_GE(b.max_y - b.min_y, 0.02);
  EXPECT_LE(b.max_y - b.min_y, 2 * kGrowth);
  std::vector<Triangle3> flat = {Triangle3{Point3{0, 0, 0.1}, Point3{1, 0, 0.1}, Point3{1, 1, 0.1}}};
  EXPECT_TRUE(mesh_footprint(flat, "flat").empty());
  EXPECT_TRUE(mesh_footprint(box_triangles(0, 1, 0, 1, -1, -0.2), "sunken").empty());
  // Partly below the floor: only the part above it.
  std::vector<Primitive> part = mesh_footprint(box_triangles(0, 1, 0, 1, -1, 0.4), "part");
  ASSERT_EQ(part.size(), 1u);
  EXPECT_NEAR(part[0].z_min, 0.0, 1e-9);
  EXPECT_NEAR(part[0].z_max, 0.4, 1e-9);
  // Two overlapping boxes (nonzero winding) make one solid, not a hole.
  std::vector<Triangle3> two = box_triangles(0, 2, 0, 1, 0, 1);
  for (const Triangle3& t : box_triangles(1, 3, 0, 1, 0, 1)) two.push_back(t);
  std::vector<Primitive> joined = mesh_footprint(two, "two");
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_TRUE(point_in_polygon(joined[0].vertices, {1.5, 0.5}));
  EXPECT_NEAR(polygon_area(joined[0].vertices), 3.0, 9 * kGrowth);
}

TEST(GazeboImport, ErrorsNameTheFileAndLineOrTheUriAndTheFolders) {
  fs::path d = temp_dir("errors");
  fs::path models = d / "models";
  auto model = [&](const std::string& name, const std::string& body) {
    write(models / name / "model.sdf", "<sdf version='1.7'>\n<model name='" + name + "'>\n" + body + "\n</model>\n</sdf>\n");
  };
  auto link = [](const std::string& geometry) {
    return "<link name='l'>\n<collision name='c'>\n<geometry>" + geometry + "</geometry>\n</collision>\n</link>";
  };
  model("nomesh", link("<mesh><uri>model://nomesh/meshes/absent.stl</uri></mesh>"));
  model("corrupt", link("<mesh><uri>model://corrupt/meshes/bad.stl</uri></mesh>"));
  write(models / "corrupt/meshes/bad.stl", "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 1 2\n");
  model("hill", link("<heightmap><uri>h.png</uri></heightmap>"));
  model("loop_a", "<include><uri>model://loop_b</uri></include>");
  model("loop_b", "<include>\n<uri>model://loop_a</uri>\n</include>");
  model("self", "<include>\n<uri>model://self</uri>\n</include>");
  model("badframe", "<link name='l'>\n<pose relative_to='nowhere'>0 0 0 0 0 0</pose>\n</link>");
  model("cycle", "<frame name='a'><pose relative_to='b'>0 0 0 0 0 0</pose></frame>\n"
                 "<frame name='b'><pose relative_to='a'>0 0 0 0 0 0</pose></frame>\n"
                 "<link name='l'>\n<pose relative_to='a'>0 0 0 0 0 0</pose>\n</link>");
  model("placed", "<include>\n<uri>model://hill</uri>\n<placement_frame>l</placement_frame>\n</include>");
  model("quat", "<link name='l'>\n<pose rotation_format='quat'>0 0 0 0 0 0 1</pose>\n</link>");
  const std::string searched = "searched: " + models.string();
  struct Case {
    std::string include, expect;
  };
  const std::vector<Case> cases = {
      {"model://nowhere", "w.world:3: <include>: include 'model://nowhere': no folder 'nowhere' found; " + searched},
      {"model://nomesh", "nomesh/model.sdf:5: <mesh>: mesh 'model://nomesh/meshes/absent.stl': " +
                             (models / "nomesh/meshes/absent.stl").string() + ": no such mesh file"},
      {"model://corrupt", "corrupt/model.sdf:5: <mesh>: mesh 'model://corrupt/meshes/bad.stl': " +
                              (models / "corrupt/meshes/bad.stl").string() + ": cannot read mesh"},
      {"model://hill", "hill/model.sdf:5: <heightmap>: geometry <heightmap> is not supported"},
      {"model://loop_a", "loop_b/model.sdf:3: <include>: include 'model://loop_a' is circular"},
      {"model://self", "self/model.sdf:3: <include>: include 'model://self' is circular"},
      {"model://badframe", "badframe/model.sdf:4: <pose>: relative_to='nowhere': no link, model, frame or joint"},
      {"model://cycle", "relative_to='a': the frames refer to each other in a cycle"},
      {"model://placed", "placed/model.sdf:5: <placement_frame>: placement_frame is not supported"},
      {"model://quat", "quat/model.sdf:4: <pose>: rotation_format='quat' (euler_rpy or quat_xyzw)"},
      {"https://fuel.gazebosim.org/1.0/OpenRobotics/models/Cafe table",
       "w.world:3: <include>: include 'https://fuel.gazebosim.org/1.0/OpenRobotics/models/Cafe table': models are "
       "not fetched from a model server; download it (gz fuel download) or put it in a folder named 'Cafe table' on "
       "the model path (searched: " + (d / "fuel").string() + ", " + models.string()},
      {"", "w.world:3: <include>: <include> without a <uri>"},
      {"model://hill/nowhere", "w.world:3: <include>: include 'model://hill/nowhere': no model folder " +
                                   (models / "hill/nowhere").string()},
  };
  SdfOptions o;
  o.model_paths = {models.string()};
  setenv("GZ_FUEL_CACHE_PATH", (d / "fuel").string().c_str(), 1);
  for (const Case& c : cases) {
    write(d / "w.world", "<sdf version='1.7'>\n<world name='w'>\n<include><uri>" + c.include +
                             "</uri></include>\n</world>\n</sdf>\n");
    std::string err = error_of([&] { load_sdf((d / "w.world").string(), o); });
    EXPECT_NE(err.find(c.expect), std::string::npos) << "got: " << err << "\nwanted: " << c.expect;
    EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
  }
  // model://NAME/SUB: a model folder kept inside another's.
  write(models / "hill/post/model.sdf", "<sdf version='1.7'><model name='post'><pose>1 0 0 0 0 0</pose><link name='l'>"
                                        "<collision name='c'><geometry><box><size>0.2 0.2 1</size></box></geometry>"
                                        "</collision></link></model></sdf>");
  write(d / "w.world", "<sdf version='1.7'>\n<world name='w'>\n<include><uri>model://hill/post</uri></include>\n"
                       "</world>\n</sdf>\n");
  World post = load_sdf((d / "w.world").string(), o);
  ASSERT_EQ(post.primitives.size(), 1u);
  EXPECT_EQ(post.primitives[0].name, "post/l");
  EXPECT_NEAR(post.primitives[0].center.x, 1.0, 1e-12);  // the model's own pose, the include having none
  // Poses in degrees and as quaternions (SDF 1.9), and an empty pose.
  write(models / "turned/model.sdf",
        "<sdf version='1.9'><model name='turned'><pose degrees='true'>1 0 0 0 0 90</pose>"
        "<link name='a'><pose rotation_format='quat_xyzw'>1 0 0 0 0 0.7071067811865476 0.7071067811865476</pose>"
        "<collision name='c'><pose/><geometry><box><size>2 1 1</size></box></geometry></collision></link>"
        "</model></sdf>");
  write(d / "w.world", "<sdf version='1.7'>\n<world name='w'>\n<include><uri>model://turned</uri></include>\n"
                       "</world>\n</sdf>\n");
  World turned = load_sdf((d / "w.world").string(), o);
  ASSERT_EQ(turned.primitives.size(), 1u);
  EXPECT_NEAR(turned.primitives[0].center.x, 1.0, 1e-9);  // (1, 0) + Rz(90)(1, 0)
  EXPECT_NEAR(turned.primitives[0].center.y, 1.0, 1e-9);
  EXPECT_NEAR(std::fabs(std::remainder(turned.primitives[0].yaw, M_PI)), 0.0, 1e-9);  // 90 + 90 degrees
  // A model-server model found in Gazebo's download cache (names up to
  // case, the newest version).
  for (const char* v : {"1", "2"}) {
    write(d / "fuel/fuel.gazebosim.org/openrobotics/models/cafe table" / v / "model.sdf",
          std::string("<sdf version='1.7'><model name='cafe'><link name='l'><collision name='c'><geometry><box><size>") +
              v + " 1 1</size></box></geometry></collision></link></model></sdf>");
  }
  write(d / "w.world", "<sdf version='1.7'>\n<world name='w'>\n<include><uri>"
                       "https://fuel.gazebosim.org/1.0/OpenRobotics/models/Cafe table</uri><pose>3 0 0.5 0 0 0</pose>"
                       "</include>\n</world>\n</sdf>\n");
  World cafe = load_sdf((d / "w.world").string(), o);
  ASSERT_EQ(cafe.primitives.size(), 1u);
  EXPECT_NEAR(cafe.primitives[0].size.x, 2.0, 1e-12);
  unsetenv("GZ_FUEL_CACHE_PATH");
  // The sun and ground plane of a Gazebo install, when not on the path.
  write(d / "w.world", "<sdf version='1.7'>\n<world name='w'>\n<include><uri>model://sun</uri></include>\n"
                       "</world>\n</sdf>\n");
  EXPECT_NE(error_of([&] { load_sdf((d / "w.world").string(), o); }).find("no collision geometry above the floor"),
            std::string::npos);
}

TEST(GazeboImport, WorldIsExploredToCompletionByHphsAndFrontier) {
  SceneOptions o;
  o.model_paths = {kTree};
  std::vector<std::string> notes;
  World world = load_scene(kWorld, o, &notes);
  RunConfig config;
  apply_config_file("configs/hphs.yaml", &config);
  for (const char* planner : {"hphs", "frontier"}) {
    RunResult r = run_exploration(world, config, planner, 1);
    EXPECT_EQ(r.summary.status, RunStatus::kComplete) << planner;
    EXPECT_GE(r.summary.completion, 0.97) << planner;
  }
}

TEST(GazeboImport, ConvertWritesAWorldThatLoadsWithoutTheSdfAndSaysWhatItSkipped) {
  fs::path out = temp_dir("convert") / "office.yaml";
  fs::path err = out.parent_path() / "stderr.txt";
  std::string cmd = std::string(HPHS_SIM_BINARY) + " convert " + kWorld + " " + out.string() + " --model-path " +
                    kTree + " >/dev/null 2>" + err.string();
  int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << slurp(err);
  std::string text = slurp(out);
  EXPECT_NE(text.find("# skipped: tests/data/gazebo/office.world:8: include 'model://sun'"), std::string::npos);
  EXPECT_NE(slurp(err).find("hphs-sim: note: tests/data/gazebo/office.world:9: include 'model://ground_plane'"),
            std::string::npos);
  World converted = load_world(out.string());
  World direct = load_sdf(kWorld, tree_options(), nullptr);
  ASSERT_EQ(converted.primitives.size(), direct.primitives.size());
  for (size_t i = 0; i < direct.primitives.size(); ++i) {
    EXPECT_EQ(converted.primitives[i].type, direct.primitives[i].type);
    EXPECT_EQ(converted.primitives[i].vertices.size(), direct.primitives[i].vertices.size());
  }
  // Without the model path the include is an error naming the URI.
  cmd = std::string(HPHS_SIM_BINARY) + " convert " + kWorld + " " + out.string() + " --overwrite >/dev/null 2>" + err.string();
  rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2);
  EXPECT_NE(slurp(err).find("include 'model://office_room': no folder 'office_room' found"), std::string::npos);
}

}  // namespace
}  // namespace hphs
