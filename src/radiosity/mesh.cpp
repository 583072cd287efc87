#include "radiosity/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "render/sampling.hpp"
#include "scene/triangulate.hpp"

namespace cb {
namespace {

constexpr float kTwoPi = 2.0f * kPi;

// Subdivisions of `length` into steps of at most `target`, at most a million: past that the
// patch count (a product of up to three of them) is refused by --max-patches anyway.
uint32_t steps(double length, double target) {
  return uint32_t(std::clamp(std::ceil(length / target), 1.0, 1e6));
}

// The sides a primitive shows, as indices into PrimPatches::first: 0 is the side its geometric
// normal (SurfacePoint::ng) points to, 1 the other. Triangles and polygons keep their
// counter-clockwise normal whatever their sidedness; spheres and cones turn theirs inward
// when they show only their inside (Side::back), which is then side 0.
std::vector<int> shown_sides(PrimType type, Side side) {
  if (side == Side::both) return {0, 1};
  if (side == Side::back && (type == PrimType::triangle || type == PrimType::polygon)) return {1};
  return {0};
}

// +1 when side 0's normal is the primitive's outward (counter-clockwise) one.
float side0_sign(PrimType type, Side side) {
  return (type == PrimType::sphere || type == PrimType::cone) && side == Side::back ? -1.0f : 1.0f;
}

Vec3 grid_point(Vec3 a, Vec3 b, Vec3 c, uint32_t n, uint32_t i, uint32_t j) {
  const double fi = double(i) / n, fj = double(j) / n;
  return Vec3(DVec3(a) + fi * (DVec3(b) - DVec3(a)) + fj * (DVec3(c) - DVec3(a)));
}

void subdivide_triangle(Vec3 a, Vec3 b, Vec3 c, uint32_t n, Patch proto,
                        std::vector<Patch>& out) {
  const std::size_t first = out.size();
  out.resize(first + std::size_t(n) * n);
  proto.shape = PatchShape::triangle;
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i + j < n; ++i)
      for (int upper = 0; upper < 2; ++upper) {
        if (upper && i + j + 2 > n) continue;
        Patch p = proto;
        if (!upper) {
          p.a = grid_point(a, b, c, n, i, j), p.b = grid_point(a, b, c, n, i + 1, j);
          p.c = grid_point(a, b, c, n, i, j + 1);
        } else {
          p.a = grid_point(a, b, c, n, i + 1, j), p.b = grid_point(a, b, c, n, i + 1, j + 1);
          p.c = grid_point(a, b, c, n, i, j + 1);
        }
        finish_patch(p);
        p.normal = proto.normal;  // the surface's, exact, not the sub-triangle's rounded one
        out[first + sub_triangle_index(n, i, j, upper)] = p;
      }
}

void cells(Patch proto, uint32_t n, uint32_t m, float u_lo, float u_hi, std::vector<Patch>& out) {
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = 0; j < m; ++j) {
      Patch p = proto;
      p.u0 = u_lo + (u_hi - u_lo) * float(i) / float(n);
      p.u1 = u_lo + (u_hi - u_lo) * float(i + 1) / float(n);
      p.v0 = kTwoPi * float(j) / float(m), p.v1 = kTwoPi * float(j + 1) / float(m);
      finish_patch(p);
      out.push_back(p);
    }
}

float triangle_area(Vec3 a, Vec3 b, Vec3 c) {
  return 0.5f * float(glm::length(glm::cross(DVec3(b) - DVec3(a), DVec3(c) - DVec3(a))));
}

struct ConeShape {
  Vec3 axis;   // unit
  float height, slant;
  Frame frame;
};
ConeShape cone_shape(const Cone& c) {
  const Vec3 d = c.apex - c.base;
  const float h = glm::length(d);
  const float k = c.apex_radius - c.base_radius;
  return {d / h, h, std::sqrt(h * h + k * k), Frame(d / h)};
}

// The azimuth of unit-ish `e` in the frame (x, y), in [0, 2π).
float azimuth_of(Vec3 e, Vec3 x, Vec3 y) {
  float phi = std::atan2(glm::dot(e, y), glm::dot(e, x));
  if (phi < 0.0f) phi += kTwoPi;
  return phi;
}

std::string printable_count(double n) {
  if (n < 1e15) return std::to_string(uint64_t(n));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", n);
  return text;
}

// What one primitive becomes: its grid and the patch count per side.
struct PrimPlan {
  uint32_t n = 1, m = 1, triangles = 1;
  uint64_t per_side = 0;
  double area = 0.0;
  double largest_triangle = 0.0;  // polygons: of their triangulation
};

}  // namespace

void check_mesh_options(const MeshOptions& o) {
  if (!(o.patch_area >= 0.0f) || !std::isfinite(o.patch_area))
    throw UsageError("--patch-area: must be a finite number >= 0");
  if (o.patch_area == 0.0f && o.patches == 0)
    throw UsageError("--patches: must be at least 1 (or give --patch-area)");
  if (o.max_patches == 0) throw UsageError("--max-patches: must be at least 1");
  if (o.min_sphere_bands < 2) throw UsageError("mesh: min_sphere_bands must be at least 2");
  if (o.min_sectors < 3) throw UsageError("mesh: min_sectors must be at least 3");
}

nlohmann::json to_json(const MeshOptions& o) {
  return {{"patches", o.patches},         {"patch_area", o.patch_area},
          {"max_patches", o.max_patches}, {"min_sphere_bands", o.min_sphere_bands},
          {"min_sectors", o.min_sectors}};
}

Mesh mesh_scene(const Scene& scene, const MeshOptions& options) {
  check_mesh_options(options);
  Mesh mesh;
  const std::size_t count = scene.primitive_count();
  std::vector<PrimPlan> plans(count);

  // Triangulations and areas first: the target area depends on the total.
  mesh.polygon_first_triangle.reserve(scene.polygons.size());
  for (std::size_t k = 0; k < scene.polygons.size(); ++k) {
    const Polygon& p = scene.polygons[k];
    const std::span<const Vec3> verts(scene.polygon_vertices.data() + p.first_vertex,
                                      p.vertex_count);
    const auto tris = triangulate_polygon(verts);
    if (tris.empty()) throw InputError("radiosity: polygon " + std::to_string(k) + " has no area");
    mesh.polygon_first_triangle.push_back(uint32_t(mesh.polygon_triangles.size()));
    for (const auto& t : tris)
      mesh.polygon_triangles.push_back(
          {p.first_vertex + t[0], p.first_vertex + t[1], p.first_vertex + t[2]});
  }
  const auto polygon_tris = [&](uint32_t index) {
    const uint32_t first = mesh.polygon_first_triangle[index];
    const uint32_t end = index + 1 < mesh.polygon_first_triangle.size()
                             ? mesh.polygon_first_triangle[index + 1]
                             : uint32_t(mesh.polygon_triangles.size());
    return std::span<const std::array<uint32_t, 3>>(mesh.polygon_triangles.data() + first,
                                                    end - first);
  };
  const auto& pv = scene.polygon_vertices;
  for (uint32_t id = 0; id < count; ++id) {
    const PrimRef ref = scene.prims[id];
    PrimPlan& plan = plans[id];
    switch (ref.type) {
      case PrimType::triangle: {
        const Triangle& t = scene.triangles[ref.index];
        plan.area = triangle_area(t.v[0], t.v[1], t.v[2]);
        break;
      }
      case PrimType::polygon: {
        for (const auto& t : polygon_tris(ref.index)) {
          const double a = triangle_area(pv[t[0]], pv[t[1]], pv[t[2]]);
          plan.area += a, plan.largest_triangle = std::max(plan.largest_triangle, a);
        }
        plan.triangles = uint32_t(polygon_tris(ref.index).size());
        break;
      }
      case PrimType::sphere: {
        const float r = scene.spheres[ref.index].radius;  // > 0, checked by the loaders
        plan.area = 4.0 * kPi * double(r) * r;
        break;
      }
      case PrimType::cone: {
        const Cone& c = scene.cones[ref.index];
        if (!(glm::length(c.apex - c.base) > 0.0f))
          throw InputError("radiosity: cone " + std::to_string(ref.index) + " has no height");
        plan.area = double(cone_shape(c).slant) * kPi * (double(c.base_radius) + c.apex_radius);
        break;
      }
    }
    mesh.surface_area += plan.area * double(shown_sides(ref.type, scene.side_of(id)).size());
  }
  if (!(mesh.surface_area > 0.0)) throw InputError("radiosity: the scene has no surfaces");
  mesh.target_area = options.patch_area > 0.0f ? options.patch_area
                                               : float(mesh.surface_area / options.patches);
  const double edge = std::sqrt(double(mesh.target_area));

  // Grids, and the patch count before anything is allocated (in double: a tiny target area
  // makes counts no integer type holds).
  double total = 0.0;
  for (uint32_t id = 0; id < count; ++id) {
    const PrimRef ref = scene.prims[id];
    PrimPlan& plan = plans[id];
    if (!(plan.area > 0.0)) continue;  // a degenerate triangle: nothing to light, no patch
    switch (ref.type) {
      case PrimType::triangle:
        plan.n = steps(std::sqrt(plan.area), edge);
        plan.per_side = uint64_t(plan.n) * plan.n;
        break;
      case PrimType::polygon: {
        plan.n = steps(std::sqrt(plan.largest_triangle), edge);
        plan.per_side = uint64_t(plan.n) * plan.n * plan.triangles;
        break;
      }
      case PrimType::sphere: {
        const double cells = plan.area / mesh.target_area;
        plan.n = std::max(options.min_sphere_bands, steps(std::sqrt(cells / 2.0), 1.0));
        plan.m = 2 * plan.n;
        plan.per_side = uint64_t(plan.n) * plan.m;
        break;
      }
      case PrimType::cone: {
        const Cone& c = scene.cones[ref.index];
        const float r = std::max(c.base_radius, c.apex_radius);
        plan.n = steps(cone_shape(c).slant, edge);
        plan.m = std::max(options.min_sectors, steps(2.0 * kPi * r, edge));
        plan.per_side = uint64_t(plan.n) * plan.m;
        break;
      }
    }
    total += double(plan.per_side) * double(shown_sides(ref.type, scene.side_of(id)).size());
  }
  struct LightPlan {
    uint32_t n, m;
  };
  std::vector<LightPlan> light_plans;
  for (const AreaLight& l : scene.area_lights) {
    LightPlan lp{1, 1};
    switch (l.shape) {
      case AreaShape::rectangle:
        lp = {steps(glm::length(l.u), edge), steps(glm::length(l.v), edge)};
        break;
      case AreaShape::disk:
        lp = {steps(l.radius, edge), std::max(options.min_sectors, steps(2.0 * kPi * l.radius, edge))};
        break;
      case AreaShape::sphere: {
        const double cells = 4.0 * kPi * l.radius * l.radius / mesh.target_area;
        const uint32_t n = std::max(options.min_sphere_bands, steps(std::sqrt(cells / 2.0), 1.0));
        lp = {n, 2 * n};
        break;
      }
    }
    light_plans.push_back(lp);
    total += double(lp.n) * double(lp.m);
  }
  if (total > double(options.max_patches))
    throw InputError("radiosity: the mesh would have " + printable_count(total) +
                     " patches, past --max-patches " + std::to_string(options.max_patches) +
                     "; raise --patch-area (or lower --patches) or raise --max-patches");

  mesh.patches.reserve(std::size_t(total));
  mesh.prims.resize(count);
  for (uint32_t id = 0; id < count; ++id) {
    const PrimRef ref = scene.prims[id];
    const PrimPlan& plan = plans[id];
    PrimPatches& where = mesh.prims[id];
    where.n = plan.n, where.m = plan.m, where.triangles = plan.triangles;
    const Material& mat = scene.materials[scene.material_of(id)];
    Patch proto;
    proto.prim = id;
    proto.emission = mat.emission;
    proto.reflectance = mat.kd * mat.color;
    const Side side = scene.side_of(id);
    if (plan.per_side == 0) continue;
    for (const int s : shown_sides(ref.type, side)) {
      where.first[s] = uint32_t(mesh.patches.size());
      proto.sign = side0_sign(ref.type, side) * (s == 0 ? 1.0f : -1.0f);
      switch (ref.type) {
        case PrimType::triangle: {
          const Triangle& t = scene.triangles[ref.index];
          proto.normal = proto.sign * glm::normalize(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]));
          subdivide_triangle(t.v[0], t.v[1], t.v[2], plan.n, proto, mesh.patches);
          break;
        }
        case PrimType::polygon: {
          const Polygon& poly = scene.polygons[ref.index];
          const DVec3 newell = newell_normal(
              std::span<const Vec3>(pv.data() + poly.first_vertex, poly.vertex_count));
          proto.normal = proto.sign * Vec3(glm::normalize(newell));
          for (const auto& t : polygon_tris(ref.index))
            subdivide_triangle(pv[t[0]], pv[t[1]], pv[t[2]], plan.n, proto, mesh.patches);
          break;
        }
        case PrimType::sphere: {
          const Sphere& sp = scene.spheres[ref.index];
          Patch p = proto;
          p.shape = PatchShape::sphere_cell, p.a = sp.center, p.r0 = sp.radius;
          cells(p, plan.n, plan.m, -1.0f, 1.0f, mesh.patches);
          break;
        }
        case PrimType::cone: {
          const Cone& c = scene.cones[ref.index];
          const ConeShape shape = cone_shape(c);
          Patch p = proto;
          p.shape = PatchShape::cone_cell, p.a = c.base, p.b = c.apex;
          p.r0 = c.base_radius, p.r1 = c.apex_radius, p.x = shape.frame.x, p.y = shape.frame.y;
          cells(p, plan.n, plan.m, 0.0f, 1.0f, mesh.patches);
          break;
        }
      }
    }
  }
  mesh.light_patches_begin = uint32_t(mesh.patches.size());
  for (uint32_t li = 0; li < scene.area_lights.size(); ++li) {
    const AreaLight& l = scene.area_lights[li];
    const LightPlan lp = light_plans[li];
    Patch proto;
    proto.light = li;
    proto.emission = l.color;
    switch (l.shape) {
      case AreaShape::rectangle:
        proto.shape = PatchShape::parallelogram;
        proto.b = l.u / float(lp.n), proto.c = l.v / float(lp.m);
        for (uint32_t i = 0; i < lp.n; ++i)
          for (uint32_t j = 0; j < lp.m; ++j) {
            Patch p = proto;
            p.a = l.position + float(i) * proto.b + float(j) * proto.c;
            finish_patch(p);
            mesh.patches.push_back(p);
          }
        break;
      case AreaShape::disk: {
        const Frame f(glm::normalize(l.normal));
        proto.shape = PatchShape::disk_cell, proto.a = l.position, proto.b = f.z;
        proto.x = f.x, proto.y = f.y;
        cells(proto, lp.n, lp.m, 0.0f, l.radius, mesh.patches);
        break;
      }
      case AreaShape::sphere:
        proto.shape = PatchShape::sphere_cell, proto.a = l.position, proto.r0 = l.radius;
        cells(proto, lp.n, lp.m, -1.0f, 1.0f, mesh.patches);
        break;
    }
  }
  return mesh;
}

PatchLocation Mesh::locate(const Scene& scene, uint32_t prim, bool back, Vec3 p, float u, float v,
                           uint32_t sub) const {
  PatchLocation out;
  const PrimPatches& where = prims[prim];
  const uint32_t first = where.first[back ? 1 : 0];
  if (first == PrimPatches::kNone) return out;
  const PrimRef ref = scene.prims[prim];
  const uint32_t n = where.n, m = where.m;
  switch (ref.type) {
    case PrimType::triangle:
    case PrimType::polygon: {
      out.base = ref.type == PrimType::polygon ? std::min(sub, where.triangles - 1) : 0;
      out.gx = std::clamp(u, 0.0f, 1.0f) * float(n);
      out.gy = std::clamp(v, 0.0f, 1.0f) * float(n);
      uint32_t j = std::min(uint32_t(out.gy), n - 1);
      uint32_t i = std::min(uint32_t(out.gx), n - 1 - j);
      const bool upper = (out.gx - float(i)) + (out.gy - float(j)) > 1.0f && i + j + 2 <= n;
      out.patch = first + out.base * n * n + sub_triangle_index(n, i, j, upper);
      return out;
    }
    case PrimType::sphere: {
      const Vec3 d = glm::normalize(p - scene.spheres[ref.index].center);
      out.gx = std::clamp(0.5f * (d.z + 1.0f), 0.0f, 1.0f) * float(n);
      out.gy = azimuth_of(d, Vec3(1, 0, 0), Vec3(0, 1, 0)) / kTwoPi * float(m);
      break;
    }
    case PrimType::cone: {
      const Cone& c = scene.cones[ref.index];
      const ConeShape shape = cone_shape(c);
      const Vec3 q = p - c.base;
      const float h = glm::dot(q, shape.axis);
      out.gx = std::clamp(h / shape.height, 0.0f, 1.0f) * float(n);
      out.gy = azimuth_of(q - h * shape.axis, shape.frame.x, shape.frame.y) / kTwoPi * float(m);
      break;
    }
  }
  const uint32_t i = std::min(uint32_t(out.gx), n - 1), j = std::min(uint32_t(out.gy), m - 1);
  out.patch = first + i * m + j;
  return out;
}

}  // namespace cb
