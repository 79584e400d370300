#include "entries.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/aggregate.h"
#include "app/batch.h"
#include "app/config.h"
#include "app/output_dir.h"
#include "sim/core/file_io.h"
#include "sim/truth/ground_truth.h"
#include "sim/truth/import/map_server.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/import/sdf.h"
#include "sim/truth/physics.h"
#include "sim/core/yaml_reader.h"

namespace hphs::fuzz {

namespace fs = std::filesystem;

namespace {

// A scratch folder of this process (libFuzzer may run several).
const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("hphs_fuzz_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string put(const std::string& name, const uint8_t* data, size_t size) {
  fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

std::string put(const std::string& name, const std::string& text) {
  return put(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

// What a run does with a scene before its first tick.
void build(const World& w) {
  Physics physics(w, RobotOptions{}, 0.02);
  Box2 b = w.bounds();
  if (b.max_x - b.min_x < 200 && b.max_y - b.min_y < 200) GroundTruth gt(w, 0.1, 0.1, 0.8);
}

void world_yaml(const uint8_t* d, size_t n) { build(load_scene(put("w.yaml", d, n))); }

void config_yaml(const uint8_t* d, size_t n) {
  RunConfig c;
  apply_config_file(put("c.yaml", d, n), &c);
  validate_config(c, "fuzz");
}

void batch_yaml(const uint8_t* d, size_t n) {
  // Scenes and configs named by the batch resolve against its folder.
  put("scene.yaml", "name: s\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                    "  - {type: box, center_m: [3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n"
                    "  - {type: box, center_m: [-3, 0], size_m: [0.2, 6], z_min_m: 0, z_max_m: 2}\n");
  put("planner.yaml", "sim: {max_time_s: 10}\n");
  BatchConfig c = load_batch(put("b.yaml", d, n));
  batch_jobs(c, "hphs-sim", (scratch() / "out").string());
}

void regression_yaml(const uint8_t* d, size_t n) {
  std::vector<RunRecord> runs(1);
  runs[0].scene = "maze";
  runs[0].planner = "hphs";
  runs[0].status = "complete";
  runs[0].completion = 0.99;
  runs[0].distance_m = 130;
  check_regression(runs, put("r.yaml", d, n));
}

void map_yaml(const uint8_t* d, size_t n) {
  // A fixed 6 x 5 image: a room of free pixels inside a wall.
  std::string pgm = "P5\n6 5\n255\n";
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 6; ++c) pgm += static_cast<char>(r == 0 || r == 4 || c == 0 || c == 5 ? 0 : 254);
  }
  put("m.pgm", pgm);
  World w = load_scene(put("map.yaml", d, n));
  build(w);
}

void map_image(const uint8_t* d, size_t n) {
  put("map.yaml", "image: i.png\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  put("i.png", d, n);
  MapImportOptions o;
  o.min_start_clearance_m = 0.0;  // let tiny images reach the contour code
  build(world_from_map(read_map_server((scratch() / "map.yaml").string()), o));
}

void sdf(const uint8_t* d, size_t n) {
  put("mesh_footprints.csv", "uri,kind,size_x,size_y,radius,zmin,zmax\nmodel://m/a.dae,box,1,1,,0,1\n");
  World w = load_sdf(put("w.world", d, n));
  validate_world(w, "fuzz");
  build(w);
}

// An output path as a user types it (--out, --debug-dir): the checks must
// answer every string with a path or an InputError. Paths that stay inside
// the scratch folder are also opened, written and committed, twice (the
// second time with --overwrite), so the whole protocol runs.
void out_path(const uint8_t* d, size_t n) {
  const std::string text(reinterpret_cast<const char*>(d), n);
  if (text.find('\0') != std::string::npos) return;  // no such path on the command line
  const fs::path base = scratch() / "out_path";
  fs::create_directories(base);
  const fs::path candidate = (base / text).lexically_normal();
  std::string checked = checked_output_path("--out", text);  // relative to the cwd: checks only
  (void)checked;
  const fs::path rel = candidate.lexically_relative(base);
  if (fs::path(text).is_absolute() || rel.empty() || rel == "." || *rel.begin() == "..") return;
  for (bool overwrite : {false, true}) {
    OutputDir out("--out", candidate.string(), OutputKind::kRun, overwrite);
    write_file_atomic((fs::path(out.partial()) / "summary.json").string(), "{}\n");
    out.commit();
  }
  fs::remove_all(base);
}

// A flag's number or seed as typed.
void cli_number(const uint8_t* d, size_t n) {
  const std::string text(reinterpret_cast<const char*>(d), n);
  parse_number(text, "--max-time", Range{0.0, 86400.0, true});
  parse_seed(text, "--seed");
}

// A run folder's summary.json as aggregate, check and the tables read it.
void summary_json(const uint8_t* d, size_t n) {
  const fs::path run = scratch() / "agg" / "runs" / "maze" / "hphs" / "seed-1";
  fs::create_directories(run);
  put("agg/runs/maze/hphs/seed-1/summary.json", d, n);
  std::vector<RunRecord> runs = collect_runs((scratch() / "agg").string());
  summary_csv(runs);
  table_markdown(runs);
}

// A model folder whose model.config is the input, with two SDF files to
// choose between; the folder is loaded as a scene.
void model_config(const uint8_t* d, size_t n) {
  fs::create_directories(scratch() / "mc");
  auto model = [](const char* second_x) {
    return std::string("<sdf version='1.7'><model name='m'><link name='l'><collision name='a'>"
                       "<geometry><box><size>1 1 1</size></box></geometry></collision><collision name='b'><pose>") +
           second_x + " 0 0 0 0 0</pose><geometry><box><size>1 1 1</size></box></geometry></collision></link></model></sdf>";
  };
  put("mc/model.sdf", model("3"));
  put("mc/model-1_7.sdf", model("4"));
  put("mc/model.config", d, n);
  SceneOptions o;
  o.start = Pose2{1.5, 0.0, 0.0};
  build(load_scene((scratch() / "mc").string(), o));
}

// A mesh file (COLLADA when the input starts with '<', OBJ with 'v ' or
// '#', STL otherwise) as the collision of a world's model.
void mesh(const uint8_t* d, size_t n) {
  std::string ext = ".stl";
  if (n > 0 && d[0] == '<') ext = ".dae";
  if (n > 1 && (d[0] == '#' || (d[0] == 'v' && d[1] == ' '))) ext = ".obj";
  put("m" + ext, d, n);
  std::string world = put("mesh.world",
                          "<sdf version='1.7'><world name='w'><model name='m'><link name='l'><collision name='c'>"
                          "<geometry><mesh><uri>m" + ext + "</uri><scale>1 1 1</scale></mesh></geometry></collision>"
                          "<collision name='post'><pose>5 5 0.5 0 0 0</pose><geometry><box><size>0.1 0.1 1</size>"
                          "</box></geometry></collision></link></model></world></sdf>");
  World w = load_sdf(world);
  validate_world(w, "fuzz");
  Box2 b = w.bounds();
  if (b.max_x - b.min_x < 200 && b.max_y - b.min_y < 200) build(w);
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {
      {"world", world_yaml}, {"config", config_yaml}, {"batch", batch_yaml}, {"regression", regression_yaml},
      {"map_yaml", map_yaml}, {"map_image", map_image}, {"sdf", sdf},
      {"out_path", out_path}, {"cli_number", cli_number}, {"summary_json", summary_json},
      {"model_config", model_config}, {"mesh", mesh}};
  return t;
}

bool run(const Target& t, const std::string& input) {
  try {
    t.entry(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace hphs::fuzz
