// Every class of bad input, for every loader: the error is one line that
// names the file, the line and the key (or element), and nothing loads.
// The command line turns these InputErrors into exit code 2 (run_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "app/aggregate.h"
#include "app/batch.h"
#include "app/config.h"
#include "sim/truth/import/scene.h"
#include "sim/core/yaml_reader.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

struct Case {
  const char* what;     // the class of bad input
  std::string file;     // name of the file under test, in a scratch folder
  std::string text;     // its content
  std::string expect;   // must appear in the message, after the file's path
};

fs::path scratch() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / "hphs_bad_input_test";
    fs::remove_all(p);
    fs::create_directories(p);
    // Good neighbours that the files under test refer to.
    std::ofstream(p / "room.yaml") << "name: room\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                                      "  - {type: box, center_m: [3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n"
                                      "  - {type: box, center_m: [-3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n";
    std::ofstream(p / "room2.yaml") << "name: room\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                                       "  - {type: box, center_m: [3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n"
                                       "  - {type: box, center_m: [-3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n";
    std::string pgm = "P5\n8 6\n255\n";
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 8; ++c) pgm += static_cast<char>(r == 0 || r == 5 || c == 0 || c == 7 ? 0 : 254);
    }
    std::ofstream(p / "room.pgm", std::ios::binary) << pgm;
    std::ofstream(p / "walls.pgm", std::ios::binary) << "P5\n2 2\n255\n" << std::string(4, '\0');
    std::ofstream(p / "broken.pgm", std::ios::binary) << "P5\n800 600\n255\nshort";
    return p;
  }();
  return d;
}

void expect_refused(const Case& c, const std::function<void(const std::string&)>& load) {
  fs::path f = scratch() / c.file;
  std::ofstream(f, std::ios::binary) << c.text;
  std::string message;
  try {
    load(f.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  SCOPED_TRACE(std::string(c.what) + " (" + c.file + ")");
  ASSERT_FALSE(message.empty()) << "loaded:\n" << c.text;
  EXPECT_EQ(message.rfind(f.string(), 0), 0u) << message;  // starts with the file
  EXPECT_NE(message.find(c.expect), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

const std::string kStart = "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives:\n";
const std::string kWall = "  - {type: box, center_m: [3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n";

TEST(BadInput, WorldYaml) {
  const std::vector<Case> cases = {
      {"malformed YAML", "w.yaml", "name: t\nstart: {x_m: 0\n", ":3: malformed YAML"},
      {"unknown key", "w.yaml", kStart + kWall + "colour: red\n", ":5: unknown key 'colour'"},
      {"wrong type", "w.yaml", "name: t\nstart: {x_m: zero, y_m: 0}\nprimitives: []\n", ":2: key 'start.x_m'"},
      {"NaN", "w.yaml", kStart + "  - {type: box, center_m: [.nan, 0], size_m: [1, 1], z_min_m: 0, z_max_m: 2}\n",
       ":4: key 'primitives[0].center_m'"},
      {"inf", "w.yaml", kStart + "  - {type: cylinder, center_m: [3, 0], radius_m: .inf, z_min_m: 0, z_max_m: 2}\n",
       ":4: key 'primitives[0].radius_m'"},
      {"negative", "w.yaml", kStart + "  - {type: cylinder, center_m: [3, 0], radius_m: -1, z_min_m: 0, z_max_m: 2}\n",
       ":4: key 'primitives[0].radius_m'"},
      {"empty world", "w.yaml", kStart.substr(0, kStart.size() - 1) + " []\n", "no primitives"},
      {"zero-size box", "w.yaml", kStart + "  - {type: box, center_m: [3, 0], size_m: [0, 1], z_min_m: 0, z_max_m: 2}\n",
       ":4: key 'primitives[0].size_m'"},
      {"degenerate polygon", "w.yaml",
       kStart + "  - {type: polygon, vertices_m: [[1, 1], [2, 2], [3, 3]], z_min_m: 0, z_max_m: 2}\n",
       ":4: key 'primitives[0].vertices_m': polygon has zero area"},
      {"crossing polygon", "w.yaml",
       kStart + "  - {type: polygon, vertices_m: [[0, 0], [2, 2], [2, 0], [0, 3]], z_min_m: 0, z_max_m: 2}\n",
       "must be simple"},
      {"degenerate chain", "w.yaml", kStart + "  - {type: chain, vertices_m: [[1, 1], [2, 2]], z_min_m: 0, z_max_m: 2}\n",
       ":4: key 'primitives[0].vertices_m'"},
      {"height range upside down", "w.yaml",
       kStart + "  - {type: box, center_m: [3, 0], size_m: [1, 1], z_min_m: 2, z_max_m: 1}\n",
       ":4: key 'primitives[0].z_max_m'"},
      {"start inside an obstacle", "w.yaml",
       kStart + kWall + "  - {type: box, center_m: [0, 0], size_m: [1, 1], z_min_m: 0, z_max_m: 2}\n",
       "key 'start': start lies inside primitive 'primitives[1]'"},
      {"start outside the scene", "w.yaml", "name: t\nstart: {x_m: 50, y_m: 0}\nprimitives:\n" + kWall,
       "key 'start': start (50.000000, 0.000000) lies outside the scene"},
      {"scene too large", "w.yaml",
       kStart + kWall + "  - {type: box, center_m: [5000, 0], size_m: [1, 1], z_min_m: 0, z_max_m: 2}\n",
       "more than 1000"},
      {"missing key", "w.yaml", "name: t\nprimitives: []\n", "key 'start'"},
  };
  for (const Case& c : cases) expect_refused(c, [](const std::string& p) { load_scene(p); });
}

TEST(BadInput, ConfigYaml) {
  auto load = [](const std::string& p) {
    RunConfig c;
    apply_config_file(p, &c);
    validate_config(c, p);
  };
  const std::vector<Case> cases = {
      {"malformed YAML", "c.yaml", "lidar: {channels: 16\n", ":"},
      {"unknown key", "c.yaml", "lidar:\n  colums: 360\n", ":2: unknown key 'lidar.colums'"},
      {"wrong type", "c.yaml", "lidar:\n  channels: many\n", ":2: key 'lidar.channels'"},
      {"not a whole number", "c.yaml", "lidar:\n  columns: 3.5\n", ":2: key 'lidar.columns'"},
      {"NaN", "c.yaml", "hphs:\n  selection:\n    tau1: .nan\n", ":3: key 'hphs.selection.tau1'"},
      {"inf", "c.yaml", "mapper:\n  hit_prob: .inf\n", ":2: key 'mapper.hit_prob'"},
      {"negative", "c.yaml", "robot:\n  radius_m: -0.3\n", ":2: key 'robot.radius_m'"},
      {"a section that is not a mapping", "c.yaml", "sim: 5\n", ":1: key 'sim': must be a mapping"},
      {"contradictory: scan rate", "c.yaml", "lidar:\n  rate_hz: 7\n", "must divide sim.step_hz"},
      {"contradictory: robot above the band", "c.yaml", "robot:\n  height_m: 1.5\n", "mapping band"},
  };
  for (const Case& c : cases) expect_refused(c, load);
}

TEST(BadInput, BatchYaml) {
  const std::string ok = "name: b\nscenes: [room.yaml]\nplanners: [{name: hphs}]\n";
  const std::vector<Case> cases = {
      {"malformed YAML", "b.yaml", "name: b\nscenes: [room.yaml\n", ":"},
      {"unknown key", "b.yaml", ok + "seeds: [1]\ncolour: red\n", ":5: unknown key 'colour'"},
      {"wrong type", "b.yaml", ok + "seeds: [one]\n", ":4: key 'seeds': seeds are whole numbers"},
      {"negative", "b.yaml", ok + "seeds: [-1]\n", ":4: key 'seeds': seeds are whole numbers in [0, 4294967295], got '-1'"},
      {"NaN", "b.yaml", ok + "seeds: [1]\nmax_time_s: .nan\n", ":5: key 'max_time_s'"},
      {"inf", "b.yaml", ok + "seeds: [1]\nmax_time_s: .inf\n", ":5: key 'max_time_s'"},
      {"empty", "b.yaml", "name: b\nscenes: []\nplanners: [{name: hphs}]\nseeds: [1]\n", "key 'scenes'"},
      {"missing world", "b.yaml", "name: b\nscenes: [nowhere.yaml]\nplanners: [{name: hphs}]\nseeds: [1]\n",
       ":2: key 'scenes': no such world file"},
      {"unknown planner", "b.yaml", "name: b\nscenes: [room.yaml]\nplanners: [{name: magic}]\nseeds: [1]\n",
       ":3: key 'planners[0].name': unknown planner 'magic'"},
      {"contradictory: a planner twice", "b.yaml",
       "name: b\nscenes: [room.yaml]\nplanners: [{name: hphs}, {name: hphs}]\nseeds: [1]\n", "listed twice"},
      {"contradictory: a seed twice", "b.yaml", ok + "seeds: [1, 2, 1]\n", ":4: key 'seeds': seed 1 is listed twice"},
      {"contradictory: two scenes of one name", "b.yaml",
       "name: b\nscenes: [room.yaml, room2.yaml]\nplanners: [{name: hphs}]\nseeds: [1]\n",
       ":2: key 'scenes': a second scene named 'room'"},
  };
  for (const Case& c : cases) expect_refused(c, [](const std::string& p) { load_batch(p); });
}

TEST(BadInput, RegressionYaml) {
  auto load = [](const std::string& p) { check_regression({}, p); };
  const std::vector<Case> cases = {
      {"malformed YAML", "r.yaml", "limits: {maze: \n", ":"},
      {"unknown key", "r.yaml", "limits:\n  maze:\n    hphs: {completion_floor: 0.9, distance_ceiling_m: 100, colour: red}\n",
       ":3: unknown key 'limits.maze.hphs.colour'"},
      {"wrong type", "r.yaml", "limits:\n  maze:\n    hphs: {completion_floor: high, distance_ceiling_m: 100}\n",
       ":3: key 'limits.maze.hphs.completion_floor'"},
      {"out of range", "r.yaml", "limits:\n  maze:\n    hphs: {completion_floor: 2, distance_ceiling_m: 100}\n",
       ":3: key 'limits.maze.hphs.completion_floor'"},
      {"negative", "r.yaml", "limits:\n  maze:\n    hphs: {completion_floor: 0.9, distance_ceiling_m: -5}\n",
       ":3: key 'limits.maze.hphs.distance_ceiling_m'"},
  };
  for (const Case& c : cases) expect_refused(c, load);
}

TEST(BadInput, MapServerYamlAndImage) {
  const std::string tail = "resolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const std::vector<Case> cases = {
      {"malformed YAML", "m.yaml", "image: room.pgm\nresolution: [0.5\n", ":"},
      {"unknown key", "m.yaml", "image: room.pgm\n" + tail + "colour: red\n", ":6: unknown key 'colour'"},
      {"wrong type", "m.yaml", "image: room.pgm\nresolution: fine\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                               "free_thresh: 0.196\n", ":2: key 'resolution'"},
      {"NaN", "m.yaml", "image: room.pgm\nresolution: .nan\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                        "free_thresh: 0.196\n", ":2: key 'resolution'"},
      {"inf", "m.yaml", "image: room.pgm\nresolution: 0.5\norigin: [.inf, 0, 0]\noccupied_thresh: 0.65\n"
                        "free_thresh: 0.196\n", ":3: key 'origin'"},
      {"negative", "m.yaml", "image: room.pgm\nresolution: -0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                             "free_thresh: 0.196\n", ":2: key 'resolution'"},
      {"missing image", "m.yaml", "image: none.pgm\n" + tail, ":1: key 'image': no image file"},
      {"corrupt image", "m.yaml", "image: broken.pgm\n" + tail, ":1: key 'image': cannot decode"},
      {"empty scene", "m.yaml", "image: walls.pgm\n" + tail, ":1: key 'image':"},
      {"contradictory thresholds", "m.yaml",
       "image: room.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.3\nfree_thresh: 0.6\n",
       ":5: key 'free_thresh': must be below occupied_thresh"},
      {"unknown mode", "m.yaml", "image: room.pgm\n" + tail + "mode: fancy\n", ":6: key 'mode'"},
  };
  for (const Case& c : cases) expect_refused(c, [](const std::string& p) { load_scene(p); });
  // A start given on the command line is checked like a file's.
  std::ofstream(scratch() / "ok.yaml") << "image: room.pgm\n" << tail;
  std::string e;
  try {
    load_scene((scratch() / "ok.yaml").string(), Pose2{100, 100, 0});
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("with --start: key 'start'"), std::string::npos) << e;
}

TEST(BadInput, SdfWorld) {
  auto world = [](const std::string& geometry, const std::string& pose = "0 0 0.5 0 0 0") {
    return "<sdf version='1.7'>\n<world name='w'>\n<model name='m'>\n<pose>" + pose +
           "</pose>\n<link name='l'>\n<collision name='c'>\n<geometry>" + geometry +
           "</geometry>\n</collision>\n</link>\n</model>\n</world>\n</sdf>\n";
  };
  const std::vector<Case> cases = {
      {"malformed XML", "w.world", "<sdf>\n<world>\n</sdf>\n", ":2: malformed XML"},
      {"wrong root", "w.world", "<robot/>\n", ":1: <robot>: the root element must be <sdf>"},
      {"wrong type", "w.world", world("<box><size>1 one 1</size></box>"), ":7: <size>: 'one' is not a finite number"},
      {"NaN", "w.world", world("<box><size>1 1 1</size></box>", "nan 0 0 0 0 0"), ":4: <pose>: 'nan'"},
      {"inf", "w.world", world("<sphere><radius>inf</radius></sphere>"), ":7: <radius>: 'inf'"},
      {"negative", "w.world", world("<cylinder><radius>-1</radius><length>1</length></cylinder>"),
       ":7: <radius>: must be > 0"},
      {"zero-size box", "w.world", world("<box><size>1 0 1</size></box>"), ":7: <box>: box sides must be > 0"},
      {"too few numbers", "w.world", world("<box><size>1 1</size></box>"), ":7: <size>: expected 3 numbers"},
      {"empty world", "w.world", "<sdf version='1.7'><world name='w'></world></sdf>",
       "the world has no collision geometry above the floor"},
      {"unsupported geometry", "w.world", world("<heightmap/>"), ":7: <heightmap>: geometry <heightmap> is not"},
      {"mesh not found", "w.world", world("<mesh><uri>model://a/b.dae</uri></mesh>"),
       ":7: <mesh>: mesh 'model://a/b.dae': no folder 'a' found; searched:"},
      {"start inside an obstacle", "w.world", world("<box><size>1 1 1</size></box>"),
       "key 'start': start lies inside primitive 'm/l'"},
  };
  for (const Case& c : cases) expect_refused(c, [](const std::string& p) { load_scene(p); });
}

}  // namespace
}  // namespace hphs
