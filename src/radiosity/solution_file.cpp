#include "radiosity/solution_file.hpp"

#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/json/json_at.hpp"
#include "core/json/json_document.hpp"
#include "core/json/json_nlohmann.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

struct Fnv {
  uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  }
  void f(float v) { bytes(&v, sizeof v); }
  void v3(Vec3 v) { f(v.x), f(v.y), f(v.z); }
  void u(uint64_t v) { bytes(&v, sizeof v); }
};

Vec3 read_vec3(const JsonAt& a) {
  if (a.kind() != JsonKind::array || a.size() != 3) a.fail("expected [r, g, b]");
  return {a.at(0).as_float(), a.at(1).as_float(), a.at(2).as_float()};
}

}  // namespace

std::string scene_fingerprint(const Scene& scene) {
  Fnv h;
  h.u(scene.prims.size());
  for (uint32_t id = 0; id < scene.prims.size(); ++id) {
    const PrimRef ref = scene.prims[id];
    h.u(uint64_t(ref.type));
    h.u(uint64_t(scene.side_of(id)));
    const Material& m = scene.materials[scene.material_of(id)];
    h.v3(m.kd * m.color), h.v3(m.emission);
    switch (ref.type) {
      case PrimType::sphere: {
        const Sphere& s = scene.spheres[ref.index];
        h.v3(s.center), h.f(s.radius);
        break;
      }
      case PrimType::polygon: {
        const Polygon& p = scene.polygons[ref.index];
        h.u(p.vertex_count);
        for (uint32_t k = 0; k < p.vertex_count; ++k) h.v3(scene.polygon_vertices[p.first_vertex + k]);
        break;
      }
      case PrimType::triangle:
        for (const Vec3& v : scene.triangles[ref.index].v) h.v3(v);
        break;
      case PrimType::cone: {
        const Cone& c = scene.cones[ref.index];
        h.v3(c.base), h.f(c.base_radius), h.v3(c.apex), h.f(c.apex_radius);
        break;
      }
    }
  }
  h.u(scene.lights.size());
  for (const PointLight& l : scene.lights) h.v3(l.position), h.v3(l.color), h.v3(l.attenuation);
  h.u(scene.area_lights.size());
  for (const AreaLight& l : scene.area_lights) {
    h.u(uint64_t(l.shape));
    h.v3(l.position), h.v3(l.u), h.v3(l.v), h.v3(l.normal), h.f(l.radius), h.v3(l.color);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.h));
  return hex;
}

std::string solution_json(const SavedSolution& s) {
  nlohmann::json radiance = nlohmann::json::array();
  for (const Vec3& l : s.radiance) radiance.push_back({l.x, l.y, l.z});
  const nlohmann::json j = {
      {"format", "cullbench-radiosity"},
      {"version", 1},
      {"scene", {{"name", s.scene_name}, {"primitives", s.primitives}, {"fingerprint", s.fingerprint}}},
      {"mesh", to_json(s.mesh)},
      {"patches", s.patches},
      {"form_factors",
       {{"rays", s.rays}, {"hemicube", s.hemicube}, {"accel", s.accel}, {"params", s.params}}},
      {"solver",
       {{"kind", s.solver}, {"iterations", s.iterations}, {"residual", s.residual},
        {"tolerance", s.tolerance}, {"converged", s.converged},
        {"ambient", {s.ambient.x, s.ambient.y, s.ambient.z}}}},
      {"radiance", radiance}};
  // One patch per line keeps a large file readable and diffable.
  std::string out = j.dump(1);
  return out + "\n";
}

SavedSolution read_solution(const std::filesystem::path& path) {
  return parse_solution(read_text_file(path), path.string());
}

SavedSolution parse_solution(std::string_view text, const std::string& name) {
  const JsonDocument doc = JsonDocument::parse(text, {name});
  JsonFields root(doc.root());
  SavedSolution s;
  if (root.get("format").as_string() != "cullbench-radiosity")
    root.at()["format"].fail("expected \"cullbench-radiosity\" (not a radiosity solution)");
  if (root.get("version").as_integer() != 1) root.at()["version"].fail("unsupported version (expected 1)");
  {
    JsonFields scene(root.get("scene"));
    s.scene_name = scene.get("name").as_string();
    s.primitives = uint64_t(scene.get("primitives").as_integer_in(0, int64_t(1) << 40));
    s.fingerprint = scene.get("fingerprint").as_string();
    scene.finish();
  }
  {
    JsonFields mesh(root.get("mesh"));
    s.mesh.patches = uint32_t(mesh.get("patches").as_integer_in(0, UINT32_MAX));
    s.mesh.patch_area = mesh.get("patch_area").as_float();
    s.mesh.max_patches = uint32_t(mesh.get("max_patches").as_integer_in(1, UINT32_MAX));
    s.mesh.min_sphere_bands = uint32_t(mesh.get("min_sphere_bands").as_integer_in(2, 1 << 20));
    s.mesh.min_sectors = uint32_t(mesh.get("min_sectors").as_integer_in(3, 1 << 20));
    mesh.finish();
    try {
      check_mesh_options(s.mesh);
    } catch (const UsageError& e) {
      root.at()["mesh"].fail(e.what());
    }
  }
  s.patches = uint64_t(root.get("patches").as_integer_in(0, UINT32_MAX));
  {
    JsonFields ff(root.get("form_factors"));
    s.rays = uint32_t(ff.get("rays").as_integer_in(1, UINT32_MAX));
    s.hemicube = uint32_t(ff.get("hemicube").as_integer_in(0, 4096));
    s.accel = ff.get("accel").as_string();
    s.params = to_nlohmann(ff.get("params"));
    ff.finish();
  }
  {
    JsonFields solver(root.get("solver"));
    s.solver = solver.get("kind").as_string();
    s.iterations = uint64_t(solver.get("iterations").as_integer_in(0, INT64_MAX));
    s.residual = solver.get("residual").as_number();
    s.tolerance = solver.get("tolerance").as_number();
    s.converged = solver.get("converged").as_bool();
    s.ambient = read_vec3(solver.get("ambient"));
    solver.finish();
  }
  const JsonAt radiance = root.get("radiance");
  if (radiance.kind() != JsonKind::array) radiance.fail("expected an array of [r, g, b]");
  if (radiance.size() != s.patches)
    radiance.fail("has " + std::to_string(radiance.size()) + " entries for " +
                  std::to_string(s.patches) + " patches");
  s.radiance.reserve(radiance.size());
  for (std::size_t i = 0; i < radiance.size(); ++i) {
    const JsonAt v = radiance.at(i);
    const Vec3 l = read_vec3(v);
    if (!(l.x >= 0.0f && l.y >= 0.0f && l.z >= 0.0f)) v.fail("radiance must be >= 0");
    s.radiance.push_back(l);
  }
  root.finish();
  return s;
}

Mesh mesh_for_solution(const Scene& scene, const SavedSolution& s, const std::string& path) {
  const std::string mine = scene_fingerprint(scene);
  if (s.primitives != scene.primitive_count() || s.fingerprint != mine)
    throw InputError(path + ": solved for another scene ('" + s.scene_name + "', " +
                     std::to_string(s.primitives) + " primitives, fingerprint " + s.fingerprint +
                     "; this scene has " + std::to_string(scene.primitive_count()) +
                     " primitives, fingerprint " + mine + ")");
  Mesh mesh = mesh_scene(scene, s.mesh);
  if (mesh.patches.size() != s.patches)
    throw InputError(path + ": " + std::to_string(s.patches) + " patches, but its mesh options "
                     "make " + std::to_string(mesh.patches.size()) + " on this scene");
  return mesh;
}

}  // namespace cb
