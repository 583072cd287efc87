// An experiment file (experiments/*.json, documented in docs/experiment-format.md) as validated
// values: scenes (files or generators with sizes, optional transforms), strategies with
// parameter grids, workloads, repetitions, thread counts, mode, baseline and budget. Every
// error names the file and the JSON path; bad strategy names and parameters fail here, before
// any work.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cb {

// A change applied to a scene after loading (e.g. the ground polygon grown k times).
struct SceneTransform {
  std::string type;  // "scale_largest_polygon"
  double factor = 1;
};

// One scene entry: a file, or a generator at one or more sizes.
struct SceneSpec {
  std::string label;     // cell-name stem: file stem, or the generator name
  std::string family;    // plots group by it: generator name, or file stem without "-sN"
  std::filesystem::path file;  // resolved; empty for a generator
  std::string generator;       // empty for a file
  std::vector<double> sizes;   // generator sizes; a file has one entry (its "-sN" or 0)
  uint64_t seed = 1;
  std::string primitive;
  std::vector<SceneTransform> transforms;
  std::string skip_reason;  // non-empty: the scene cannot be loaded here (e.g. $SPD absent)
};

// One strategy entry expanded: each variant is the parameter object of one grid point (only
// the keys the experiment names; the registry fills in the defaults).
struct StrategySpec {
  std::string name;
  std::vector<nlohmann::json> variants;
};

// cone_render: a render by the cone integrator (render/cone_integrator.hpp), as whitted is by
// the Whitted tracer.
enum class WorkloadType { eye, shadow, diffuse, reflection, whitted, spd, formfactor, cone, cone_render };

struct WorkloadSpec {
  WorkloadType type = WorkloadType::eye;
  int width = 64, height = 64;
  int samples = 1;  // diffuse: rays per eye hit; formfactor: rays per patch pair
  uint64_t seed = 1;
  int max_depth = 5;    // whitted, cone_render: deepest ray or cone (the eye's is depth 1)
  double cutoff = 0.0;  // whitted, cone_render: adaptive depth control
  // formfactor: the visibility rays of progressive radiosity's first `shots` shots on a mesh of
  // about `patches` patches: from each shooting patch (spread evenly over the mesh) to every other.
  int patches = 400, shots = 8;
  // cone: one cone per pixel from the eye along the pixel's eye ray, whose cross-section is
  // `spread` times the disc of the pixel's area (ray_sets.hpp).
  double spread = 1.0;
  std::string name;  // "eye-64x64", "shadow-64x64", "diffuse-64x64-s1", "whitted-64x64-d5", "spd-512x512",
                     // "formfactor-p400-x8-s4", "cone-64x64" ("cone-64x64-k4" for spread 4),
                     // "cone-render-32x32-d5"
};

enum class Mode { count, time, both };

struct Experiment {
  std::string name;  // results/<name>/
  std::filesystem::path file;
  std::string hash;  // FNV-1a 64 of the file bytes, hex
  std::string description;
  std::vector<SceneSpec> scenes;
  std::vector<StrategySpec> strategies;
  std::vector<WorkloadSpec> workloads;
  int repetitions = 3;
  // Builds per cell; build_ms is their median. One build is the first of its kind in the
  // process (cold caches, fresh pages); more show the steady state, as time_ms does.
  int build_repetitions = 1;
  // Untimed builds of each cell's strategy before the timed ones, until they have taken this
  // long together (at least one build when positive). The first tens of milliseconds of
  // building in a process run slower, whichever strategy comes first (results/build_time).
  double build_warmup_ms = 0.0;
  std::vector<int> threads{1};
  // Also compute each built structure's quality metrics that a build leaves out (the BVHs'
  // end-point overlap: StrategyEntry::quality), from a build of their own, untimed.
  bool quality = false;
  Mode mode = Mode::both;
  std::string baseline = "bvh";   // speed-up column "over baseline"
  std::string reference = "bvh";  // finds the eye hits the secondary rays start from
  double min_time = 0.05;         // seconds per repetition (Google Benchmark's MinTime)
  double max_prim_tests = 0;      // budget; 0 = none (estimated as rays × primitives for brute)
  // Timing order: true times the cells that differ only in strategy/params (same scene
  // instance, workload and threads) in rounds, repetition k of each in turn, so the two sides
  // of a ratio share the machine's load; false times cell after cell.
  bool interleave = true;
};

// Reads and validates; InputError "file:line: /json/pointer: message" on any mistake.
Experiment load_experiment(const std::filesystem::path& path);
// The same from the file's text; `base_dir` resolves relative scene paths, `source_dir`
// locates $SPD (../shared/scenes/spd next to it).
Experiment parse_experiment(std::string_view text, const std::string& file_label,
                            const std::filesystem::path& base_dir,
                            const std::filesystem::path& source_dir);

// The shared SPD scene folder next to `source_dir` (../shared/scenes/spd), or CB_SHARED_DIR's.
std::filesystem::path spd_dir(const std::filesystem::path& source_dir);

std::string fnv1a_hex(std::string_view bytes);
const char* mode_name(Mode m);

}  // namespace cb
