// A radiosity solution on disk: the scene it was solved for (name, primitive count and a
// fingerprint of everything that shapes the answer: geometry, sidedness, reflectance, emission,
// lights), the mesh options that re-make its patches, how it was solved, and one radiance per
// patch. JSON:
//   {"format": "cullbench-radiosity", "version": 1,
//    "scene": {"name": ..., "primitives": N, "fingerprint": "16 hex digits"},
//    "mesh": {MeshOptions}, "patches": P,
//    "form_factors": {"rays": k, "hemicube": R (0: ray casting), "accel": ..., "params": {...}},
//    "solver": {"kind": ..., "iterations": ..., "residual": ..., "tolerance": ...,
//               "converged": ..., "ambient": [r, g, b]},
//    "radiance": [[r, g, b], ... P of them, in mesh order]}
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "radiosity/mesh.hpp"
#include "radiosity/solver.hpp"
#include "scene/scene.hpp"

namespace cb {

struct SavedSolution {
  std::string scene_name;
  uint64_t primitives = 0;
  std::string fingerprint;
  MeshOptions mesh;
  uint64_t patches = 0;
  uint32_t rays = 0;
  uint32_t hemicube = 0;
  std::string accel;
  nlohmann::json params = nlohmann::json::object();
  std::string solver;
  uint64_t iterations = 0;
  double residual = 0.0, tolerance = 0.0;
  bool converged = false;
  Vec3 ambient{0.0f};
  std::vector<Vec3> radiance;
};

// FNV-1a over the scene's geometry, sidedness, kd·C, emission and lights, as 16 hex digits.
std::string scene_fingerprint(const Scene& scene);

std::string solution_json(const SavedSolution& s);
// Throws InputError "name:line: /pointer: ..." for a text that is not a solution.
SavedSolution parse_solution(std::string_view text, const std::string& name);
// The same for a file (InputError naming it when it cannot be read).
SavedSolution read_solution(const std::filesystem::path& path);
// The solution's mesh on `scene`; InputError naming `path` when the solution was made for
// another scene or its patches do not match.
Mesh mesh_for_solution(const Scene& scene, const SavedSolution& s, const std::string& path);

}  // namespace cb
