// Saved solutions: a round trip keeps every value, a solution is refused on another scene, and
// a damaged file is named with its line.
#include "radiosity/solution_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "radiosity_scenes.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

using test::diffuse_material;

Scene box() {
  Scene s;
  test::add_closed_box(s, diffuse_material(s, 0.5f, Vec3(1.0f), Vec3(0.25f)));
  return s;
}

SavedSolution saved_for(const Scene& s, const Mesh& mesh) {
  SavedSolution out;
  out.scene_name = "box";
  out.primitives = s.primitive_count();
  out.fingerprint = scene_fingerprint(s);
  out.mesh.patches = 40;
  out.patches = mesh.patches.size();
  out.rays = 4;
  out.accel = "bvh";
  out.solver = "gauss-seidel";
  out.iterations = 7;
  out.residual = 1.5e-4;
  out.tolerance = 1e-3;
  out.converged = true;
  for (std::size_t i = 0; i < mesh.patches.size(); ++i)
    out.radiance.push_back(Vec3(0.1f * float(i), 1.0f / 3.0f, 2.0f));
  return out;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(SolutionFile, RoundTripKeepsEveryValue) {
  const Scene s = box();
  MeshOptions mo;
  mo.patches = 40;
  const Mesh mesh = mesh_scene(s, mo);
  const SavedSolution a = saved_for(s, mesh);
  const auto path = write_temp("cb_solution_roundtrip.json", solution_json(a));
  const SavedSolution b = read_solution(path);
  EXPECT_EQ(b.radiance, a.radiance);
  EXPECT_EQ(b.fingerprint, a.fingerprint);
  EXPECT_EQ(b.iterations, 7u);
  EXPECT_EQ(b.mesh.patches, 40u);
  EXPECT_EQ(mesh_for_solution(s, b, path.string()).patches.size(), mesh.patches.size());
  std::filesystem::remove(path);
}

TEST(SolutionFile, IsRefusedOnAnotherScene) {
  const Scene s = box();
  MeshOptions mo;
  mo.patches = 40;
  const SavedSolution saved = saved_for(s, mesh_scene(s, mo));
  Scene other = box();
  other.materials[0].kd = 0.4f;  // same geometry, other reflectance: another answer
  const std::string message =
      test::input_error([&] { mesh_for_solution(other, saved, "sol.json"); });
  EXPECT_NE(message.find("sol.json: solved for another scene"), std::string::npos) << message;
  SavedSolution fewer = saved;
  fewer.mesh.patches = 400;  // the options now make another mesh
  EXPECT_NE(test::input_error([&] { mesh_for_solution(s, fewer, "sol.json"); }).find("patches"),
            std::string::npos);
}

TEST(SolutionFile, ADamagedFileIsNamedWithItsLine) {
  const Scene s = box();
  MeshOptions mo;
  mo.patches = 40;
  std::string text = solution_json(saved_for(s, mesh_scene(s, mo)));
  const auto negative = text.find("0.10000000149011612");
  ASSERT_NE(negative, std::string::npos);
  text = text.substr(0, negative) + "-" + text.substr(negative);
  auto path = write_temp("cb_solution_bad.json", text);
  std::string message = test::input_error([&] { read_solution(path); });
  EXPECT_NE(message.find("cb_solution_bad.json:"), std::string::npos) << message;
  EXPECT_NE(message.find(">= 0"), std::string::npos) << message;

  path = write_temp("cb_solution_truncated.json", text.substr(0, text.size() / 2));
  message = test::input_error([&] { read_solution(path); });
  EXPECT_NE(message.find("cb_solution_truncated.json:"), std::string::npos) << message;

  path = write_temp("cb_solution_scene.json", R"({"format": "cullbench-scene", "version": 1})");
  message = test::input_error([&] { read_solution(path); });
  EXPECT_NE(message.find("not a radiosity solution"), std::string::npos) << message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cb
