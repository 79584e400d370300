// Scene import: ROS map_server maps and Gazebo SDF worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "sim/truth/ground_truth.h"
#include "sim/truth/import/map_server.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/import/sdf.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test under the system's temporary directory.
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("hphs_import_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A binary PGM from rows of characters: '#' 0 (occupied), '.' 254 (free),
// '?' 205 (unknown), as map_saver writes them.
void write_pgm(const fs::path& p, const std::vector<std::string>& rows) {
  std::string data;
  for (const std::string& r : rows) {
    for (char c : r) data += static_cast<char>(c == '#' ? 0 : (c == '.' ? 254 : 205));
  }
  write(p, "P5\n" + std::to_string(rows[0].size()) + " " + std::to_string(rows.size()) + "\n255\n" + data);
}

std::string map_yaml(const std::string& extra = "", const std::string& image = "m.pgm") {
  return "image: " + image + "\nresolution: 0.5\norigin: [10.0, -2.0, 0.0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// --- map_server ------------------------------------------------------------

TEST(MapServer, ClassifiesPixelsAsMapServerDoes) {
  fs::path d = temp_dir("classify");
  write_pgm(d / "m.pgm", {"#.?", "..."});
  write(d / "m.yaml", map_yaml());
  MapServerImage m = read_map_server((d / "m.yaml").string());
  ASSERT_EQ(m.width, 3);
  ASSERT_EQ(m.height, 2);
  EXPECT_EQ(m.at(0, 0), MapPixel::kOccupied);
  EXPECT_EQ(m.at(1, 0), MapPixel::kFree);
  EXPECT_EQ(m.at(2, 0), MapPixel::kUnknown);
  // negate: occupancy is v / 255, so black is free and white occupied.
  write(d / "n.yaml", "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 1\n"
                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  MapServerImage n = read_map_server((d / "n.yaml").string());
  EXPECT_EQ(n.at(0, 0), MapPixel::kFree);
  EXPECT_EQ(n.at(1, 0), MapPixel::kOccupied);
  EXPECT_EQ(n.at(2, 0), MapPixel::kOccupied);  // 205 / 255 = 0.80 > 0.65
}

TEST(MapServer, ThresholdsAreStrictAndScaleModeGradesTheMiddle) {
  fs::path d = temp_dir("scale");
  // Grey levels: occupancy (255 - v) / 255 = 0.1, 0.3, 0.6, 0.9.
  cv::Mat img(1, 4, CV_8UC1);
  img.at<uint8_t>(0, 0) = 229;  // 0.102
  img.at<uint8_t>(0, 1) = 178;  // 0.302
  img.at<uint8_t>(0, 2) = 102;  // 0.6
  img.at<uint8_t>(0, 3) = 25;   // 0.902
  cv::imwrite((d / "g.png").string(), img);
  write(d / "t.yaml", map_yaml("", "g.png"));
  MapServerImage t = read_map_server((d / "t.yaml").string());
  EXPECT_EQ(t.at(0, 0), MapPixel::kFree);
  EXPECT_EQ(t.at(1, 0), MapPixel::kUnknown);
  EXPECT_EQ(t.at(2, 0), MapPixel::kUnknown);
  EXPECT_EQ(t.at(3, 0), MapPixel::kOccupied);
  write(d / "s.yaml", map_yaml("mode: scale\n", "g.png"));
  MapServerImage s = read_map_server((d / "s.yaml").string());
  EXPECT_EQ(s.at(1, 0), MapPixel::kFree);      // lower half of (free, occupied)
  EXPECT_EQ(s.at(2, 0), MapPixel::kOccupied);  // upper half
}

TEST(MapServer, TransparentPixelsAreUnknownInScaleMode) {
  fs::path d = temp_dir("alpha");
  cv::Mat img(1, 3, CV_8UC4, cv::Scalar(102, 102, 102, 255));
  img.at<cv::Vec4b>(0, 1) = cv::Vec4b(102, 102, 102, 0);
  img.at<cv::Vec4b>(0, 2) = cv::Vec4b(255, 255, 255, 255);
  cv::imwrite((d / "a.png").string(), img);
  write(d / "s.yaml", map_yaml("mode: scale\n", "a.png"));
  MapServerImage s = read_map_server((d / "s.yaml").string());
  EXPECT_EQ(s.at(0, 0), MapPixel::kOccupied);
  EXPECT_EQ(s.at(1, 0), MapPixel::kUnknown);
}

TEST(MapServer, OriginIsTheLowerLeftCornerAndYawTurnsTheImage) {
  fs::path d = temp_dir("origin");
  write_pgm(d / "m.pgm", {"..", ".."});
  write(d / "m.yaml", map_yaml());
  MapServerImage m = read_map_server((d / "m.yaml").string());
  // Bottom-left pixel is the last row; resolution 0.5, origin (10, -2).
  Vec2 bl = m.pixel_center(0, 1);
  EXPECT_NEAR(bl.x, 10.25, 1e-12);
  EXPECT_NEAR(bl.y, -1.75, 1e-12);
  Vec2 tr = m.pixel_center(1, 0);
  EXPECT_NEAR(tr.x, 10.75, 1e-12);
  EXPECT_NEAR(tr.y, -1.25, 1e-12);
  m.origin.yaw = M_PI / 2;  // the image turned a quarter left about the origin
  Vec2 r = m.pixel_center(1, 1);
  EXPECT_NEAR(r.x, 10.0 - 0.25, 1e-12);
  EXPECT_NEAR(r.y, -2.0 + 0.75, 1e-12);
}

TEST(MapServer, WallsBecomeLoopsAroundTheFreeSpace) {
  fs::path d = temp_dir("loops");
  // 0.5 m pixels: a 4 m x 3 m room inside unknown space, with a pillar.
  write_pgm(d / "m.pgm", {"????????????",
                          "?##########?",
                          "?#........#?",
                          "?#........#?",
                          "?#...#....#?",
                          "?#........#?",
                          "?#........#?",
                          "?##########?",
                          "????????????"});
  write(d / "m.yaml", map_yaml());
  World w = world_from_map(read_map_server((d / "m.yaml").string()));
  EXPECT_EQ(w.name, "m");
  int chains = 0;
  for (const Primitive& p : w.primitives) chains += p.type == PrimitiveType::kChain;
  EXPECT_EQ(chains, 1);  // the room's boundary; the one-pixel pillar is a box
  EXPECT_EQ(w.primitives.size(), 2u);
  // The start has the most clearance: two pixels from the nearest wall
  // pixel's centre (the loops run through those centres), or 0.75 m from
  // the pillar, which keeps its full pixel.
  for (const Primitive& p : w.primitives) EXPECT_GE(p.distance_to(w.start.position()), 0.74) << p.name;
  // The free region is the room's 8 x 5 pixels of 0.25 m^2, grown by the
  // half pixel up to the loop on every side: at most 9 x 6 pixels.
  validate_world(w, "test");
  GroundTruth gt(w, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.leaks());
  EXPECT_GT(gt.region_area_m2(), 40 * 0.25);
  EXPECT_LT(gt.region_area_m2(), 1.05 * 54 * 0.25);
}

TEST(MapServer, BadInputNamesFileLineAndKey) {
  fs::path d = temp_dir("errors");
  write_pgm(d / "m.pgm", {"...", "..."});
  write(d / "garbage.pgm", "P5\nthis is not an image");
  write_pgm(d / "walls.pgm", {"###", "###"});
  struct Case {
    std::string yaml, expect;
  };
  const std::vector<Case> cases = {
      {map_yaml("", "missing.pgm"), "m.yaml:1: key 'image': no image file"},
      {map_yaml("", "garbage.pgm"), "m.yaml:1: key 'image': cannot decode"},
      {map_yaml("", "walls.pgm"), "key 'image': "},
      {map_yaml("colour: red\n"), "key 'colour'"},
      {map_yaml("mode: fancy\n"), "m.yaml:7: key 'mode': unknown mode 'fancy'"},
      {"image: m.pgm\nresolution: -0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "m.yaml:2: key 'resolution'"},
      {"image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "m.yaml:2: key 'resolution'"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "m.yaml:3: key 'origin'"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.2\nfree_thresh: 0.6\n",
       "m.yaml:5: key 'free_thresh': must be below occupied_thresh"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.1\n",
       "m.yaml:4: key 'negate'"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 1.5\nfree_thresh: 0.1\n",
       "m.yaml:4: key 'occupied_thresh'"},
      {"image: m.pgm\nresolution: [0.05\n", "m.yaml:"},
  };
  for (const Case& c : cases) {
    write(d / "m.yaml", c.yaml);
    std::string err = error_of([&] { load_scene((d / "m.yaml").string()); });
    EXPECT_NE(err.find(c.expect), std::string::npos) << "got: " << err << "\nfor:\n" << c.yaml;
  }
}

TEST(MapServer, NoRoomForTheRobotIsAnError) {
  fs::path d = temp_dir("cramped");
  write_pgm(d / "m.pgm", {"#####", "#...#", "#####"});
  write(d / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(error_of([&] { load_scene((d / "m.yaml").string()); }).find("no room for the robot"), std::string::npos);
}

TEST(Scene, StartOverrideIsValidated) {
  World w = load_scene("tests/data/two_rooms.yaml", Pose2{3.0, -2.0, 1.0});
  EXPECT_DOUBLE_EQ(w.start.x, 3.0);
  EXPECT_DOUBLE_EQ(w.start.yaw, 1.0);
  EXPECT_NE(error_of([] { load_scene("worlds/maze.yaml", Pose2{500.0, 0.0, 0.0}); }).find("outside the scene"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_start("1,x", "--start"); }).find("--start"), std::string::npos);
  EXPECT_NE(error_of([] { parse_start("1,2,3,4", "--start"); }).find("--start"), std::string::npos);
  EXPECT_NE(error_of([] { load_scene("no/such/file.yaml"); }).find("no such file"), std::string::npos);
}

// --- SDF -------------------------------------------------------------------

struct CsvRow {
  std::string name, kind, uri;
  double cx = 0, cy = 0, yaw = 0, sx = 0, sy = 0, zmin = 0, zmax = 0, radius = 0;
};

std::vector<CsvRow> read_rows(const std::string& path) {
  std::vector<CsvRow> rows;
  auto num = [](const std::string& s) { return s.empty() ? 0.0 : std::stod(s); };
  for (const std::vector<std::string>& f : test::read_csv_rows(path, 12)) {
    CsvRow r{f[0] + "/" + f[1], f[2], f[11], num(f[3]), num(f[4]), num(f[5]), num(f[6]), num(f[7]),
             num(f[8]), num(f[9]), num(f[10])};
    if (r.kind != "mesh" && r.zmax <= 0.0) continue;  // below the floor: not imported
    rows.push_back(r);
  }
  return rows;
}

// Headings of boxes agree up to a half turn (a box is symmetric).
double box_yaw_error(double a, double b) { return std::fabs(std::remainder(a - b, M_PI)); }

class PaperSdf : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperSdf, ImportMatchesTheExtractedCsv) {
  const std::string name = GetParam();
  World w = load_sdf("worlds/source/" + name + ".world");
  std::vector<CsvRow> rows = read_rows("worlds/source/" + name + ".csv");
  EXPECT_EQ(w.name, name);
  size_t j = 0;
  int extra = 0;
  for (const Primitive& p : w.primitives) {
    if (j == rows.size() || p.name != rows[j].name) {
      // Only primitives no sensor and no body can meet may be missing from
      // the CSV (indoor 1's piston_rod_part: two 7.5 mm plates).
      EXPECT_LT(p.z_max, 0.1) << name << ": " << p.name << " is not in the CSV";
      ++extra;
      continue;
    }
    const CsvRow& r = rows[j++];
    SCOPED_TRACE(name + ": " + r.name);
    EXPECT_NEAR(p.center.x, r.cx, 1e-3);
    EXPECT_NEAR(p.center.y, r.cy, 1e-3);
    if (r.kind == "mesh") continue;  // stand-ins: compared by the YAML world test
    EXPECT_NEAR(p.z_min, r.zmin, 1.5e-3);
    EXPECT_NEAR(p.z_max, r.zmax, 1.5e-3);
    if (r.kind == "box") {
      ASSERT_EQ(p.type, PrimitiveType::kBox);
      EXPECT_NEAR(p.size.x, r.sx, 1e-3);
      EXPECT_NEAR(p.size.y, r.sy, 1e-3);
      EXPECT_LT(box_yaw_error(p.yaw, r.yaw), 1e-3);
    } else {
      ASSERT_EQ(p.type, PrimitiveType::kCylinder);
      EXPECT_NEAR(p.radius, r.radius, 1e-3);
    }
  }
  EXPECT_EQ(j, rows.size()) << "CSV rows left unmatched";
  EXPECT_LE(extra, 2);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PaperSdf, ::testing::Values("maze", "office", "indoor_1", "indoor_2"));

TEST(Sdf, HandWrittenHallKeepsShapesPosesAndTheState) {
  World w = load_sdf("tests/data/hall.world");
  ASSERT_EQ(w.primitives.size(), 9u);  // ground plane, camera and the sunken box left out
  const Primitive& partition = w.primitives[5];
  EXPECT_EQ(partition.name, "walls/partition");
  EXPECT_NEAR(partition.center.y, 3.25, 1e-9);  // collision pose composed on its link's
  const Primitive& ball = w.primitives[7];
  EXPECT_EQ(ball.type, PrimitiveType::kCylinder);  // a sphere's widest section
  EXPECT_NEAR(ball.z_min, 0.0, 1e-9);
  EXPECT_NEAR(ball.z_max, 0.8, 1e-9);
  const Primitive& crate = w.primitives[8];  // moved, turned and scaled by <state>
  EXPECT_NEAR(crate.center.x, -3.0, 1e-9);
  EXPECT_NEAR(crate.yaw, M_PI / 6, 1e-6);
  EXPECT_NEAR(crate.size.x, 1.5, 1e-9);
}

TEST(Sdf, BadInputNamesFileAndLine) {
  fs::path d = temp_dir("sdf");
  auto world = [](const std::string& body) {
    return "<sdf version='1.7'>\n<world name='w'>\n<model name='m'>\n<link name='l'>\n" + body +
           "\n</link>\n</model>\n</world>\n</sdf>\n";
  };
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {"<sdf><world>\n<model name='m'>\n</world></sdf>", "w.world:2: malformed XML"},
      {"<robot/>", "w.world:1: <robot>: the root element must be <sdf>"},
      {world("<collision name='c'><geometry><heightmap/></geometry></collision>"),
       "w.world:5: <heightmap>: geometry <heightmap> is not supported"},
      {world("<collision name='c'><pose>0 0 x 0 0 0</pose><geometry><box><size>1 1 1</size></box></geometry></collision>"),
       "w.world:5: <pose>: 'x' is not a finite number"},
      {world("<collision name='c'><geometry><box><size>1 0 1</size></box></geometry></collision>"),
       "w.world:5: <box>: box sides must be > 0"},
      {world("<collision name='c'><geometry><cylinder><radius>1</radius></cylinder></geometry></collision>"),
       "w.world:5: <cylinder>: missing <length>"},
      {world("<collision name='c'><geometry><mesh><uri>model://x/y.dae</uri></mesh></geometry></collision>"),
       "w.world:5: <mesh>: mesh 'model://x/y.dae': no folder 'x' found; searched:"},
      {"<sdf version='1.7'><world name='w'><include><uri>model://table</uri></include></world></sdf>",
       "w.world:1: <include>: include 'model://table': no folder 'table' found; searched:"},
      {world(""), "w.world: the world has no collision geometry above the floor"},
  };
  for (const Case& c : cases) {
    write(d / "w.world", c.text);
    std::string err = error_of([&] { load_scene((d / "w.world").string()); });
    EXPECT_NE(err.find(c.expect), std::string::npos) << "got: " << err << "\nfor:\n" << c.text;
  }
  EXPECT_NE(error_of([&] { load_scene((d / "absent.world").string()); }).find("cannot open"), std::string::npos);
}

TEST(Sdf, MeshesTakeTheirStandInFromTheFootprintTable) {
  fs::path d = temp_dir("mesh");
  write(d / "mesh_footprints.csv",
        "uri,kind,size_x,size_y,radius,zmin,zmax,note\nmodel://crate/c.dae,box,2.0,1.0,,0.0,1.2,a crate\n");
  write(d / "w.world",
        "<sdf version='1.7'><world name='w'><model name='m'><pose>1 2 0 0 0 0.5</pose><link name='l'>"
        "<collision name='c'><geometry><mesh><uri>model://crate/c.dae</uri></mesh></geometry></collision>"
        "</link></model></world></sdf>");
  World w = load_sdf((d / "w.world").string());
  ASSERT_EQ(w.primitives.size(), 1u);
  EXPECT_EQ(w.primitives[0].type, PrimitiveType::kBox);
  EXPECT_NEAR(w.primitives[0].size.x, 2.0, 1e-12);
  EXPECT_NEAR(w.primitives[0].yaw, 0.5, 1e-12);
  EXPECT_NEAR(w.primitives[0].z_max, 1.2, 1e-12);
}

}  // namespace
}  // namespace hphs
