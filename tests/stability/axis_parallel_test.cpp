// Hard case 5, axis-parallel and degenerate rays on an integer-coordinate scene: directions
// with 0 and -0 components (and a denormal one), rays lying in the coordinate planes through
// primitive vertices (the planes grids and octrees split on and boxes have faces in), starting
// on boundaries, outside the scene box and inside primitives, with point, empty and finite
// intervals. Answers must equal brute force bit for bit and agree with the double reference;
// no NaN; and every traversal stays within the step bound its info() states.
#include <gtest/gtest.h>

#include "stability_kit.hpp"

namespace cb::test {
namespace {

Scene lattice_scene() {
  Scene s;
  const uint32_t m = s.add_material(Material{});
  Rng rng(3);
  auto lattice = [&] { return Vec3(float(rng.below(5)), float(rng.below(5)), float(rng.below(5))); };
  for (int n = 0; n < 40;) {
    Triangle t;
    for (Vec3& v : t.v) v = lattice();
    if (glm::length(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0])) == 0.0f) continue;
    t.material = m;
    t.side = Side::both;
    s.add(t);
    ++n;
  }
  const Vec3 wall[4] = {{0, 0, 0}, {0, 4, 0}, {0, 4, 4}, {0, 0, 4}};
  s.add_polygon(wall, 4, m, Side::both);
  const Vec3 floor[4] = {{0, 0, 0}, {4, 0, 0}, {4, 0, 4}, {0, 0, 4}};
  s.add_polygon(floor, 4, m, Side::both);
  for (Vec3 c : {Vec3(2, 2, 2), Vec3(1, 3, 1)}) {
    Sphere sp;
    sp.center = c;
    sp.radius = 1.0f;
    sp.material = m;
    sp.side = Side::both;
    s.add(sp);
  }
  return s;
}

bool denormal(Vec3 d) {
  for (int i = 0; i < 3; ++i)
    if (d[i] != 0.0f && std::fabs(d[i]) < std::numeric_limits<float>::min()) return true;
  return false;
}

std::vector<Vec3> directions() {
  std::vector<Vec3> out;
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f})
      for (float z0 : {0.0f, -0.0f})
        for (float z1 : {0.0f, -0.0f}) {
          Vec3 d(0.0f);
          d[axis] = sign, d[(axis + 1) % 3] = z0, d[(axis + 2) % 3] = z1;
          out.push_back(d);
        }
  for (int axis = 0; axis < 3; ++axis)  // diagonals in a coordinate plane (through edges)
    for (float a : {1.0f, -1.0f})
      for (float b : {1.0f, -1.0f}) {
        Vec3 d(0.0f);
        d[axis] = a, d[(axis + 1) % 3] = b, d[(axis + 2) % 3] = a > 0 ? -0.0f : 0.0f;
        out.push_back(d);
      }
  for (float a : {1.0f, -1.0f})  // through corners
    for (float b : {1.0f, -1.0f}) out.push_back(Vec3(a, b, a * b));
  out.push_back(Vec3(1.0f, 1e-40f, 0.0f));  // denormal component: its reciprocal overflows
  out.push_back(Vec3(-0.0f, -1e-40f, 1.0f));
  return out;
}

// Steps a traversal may take on one ray: every node and leaf at most once, plus the cells of
// the longest line where a grid says so. Null when the strategy does not say (Embree).
std::optional<uint64_t> step_bound(const nlohmann::json& info) {
  if (!info.contains("nodes") || !info["nodes"].is_number()) return std::nullopt;
  uint64_t b = info["nodes"].get<uint64_t>();
  for (const char* key : {"leaves", "max_cells_on_line"})
    if (info.contains(key) && info[key].is_number()) b += info[key].get<uint64_t>();
  return b;
}

TEST(AxisParallel, ZeroComponentsPlanesBoundariesAndIntervals) {
  const Scene scene = lattice_scene();
  const auto dirs = directions();
  const float intervals[][2] = {{0.0f, kInf}, {0.5f, 3.0f}, {2.0f, 2.0f}, {3.0f, 1.0f},
                                {0.0f, 0.0f}, {1.0f, kInf}};
  std::vector<Ray> rays;
  uint32_t k = 0;
  for (int x = -1; x <= 5; ++x)
    for (int y = -1; y <= 5; ++y)
      for (int z = -1; z <= 5; ++z)
        for (const Vec3& d : dirs) {
          Ray r;
          r.org = Vec3(float(x), float(y), float(z));
          r.dir = d;
          r.tmin = intervals[k % 6][0], r.tmax = intervals[k % 6][1];
          ++k;
          rays.push_back(r);
        }
  const BuiltStrategy brute(scene, {"brute", nlohmann::json::object()});
  std::vector<Hit> expect(rays.size());
  std::vector<uint8_t> expect_occ(rays.size());
  std::vector<RefHit> refs(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    refs[i] = reference_closest(scene, rays[i]);
    brute->intersect(rays[i], expect[i]);
    expect_occ[i] = brute->occluded(rays[i]);
  }
  for_each_variant("5 axis-parallel", strategy_variants(), [&](const StrategyVariant& v,
                                                              Tally& tally, std::string& note) {
    const BuiltStrategy s(scene, v);
    const auto bound = step_bound(s->info());
    note = bound ? "step bound from info() (nodes + leaves + max_cells_on_line) asserted per ray"
                 : "no step bound exposed in info(): termination only";
    if (bound && s->info().contains("depth") && s->info()["depth"].is_number()) {
      EXPECT_LE(s->info()["depth"].get<uint64_t>(), 120u) << v.label();
    }
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      ++tally.rays;
      Hit h, hc;
      Counters c;
      const bool hit = s->intersect(r, h);
      const bool occ = s->occluded(r);
      if (hit && !std::isfinite(h.t)) tally.fail("NaN/inf t " + describe(r));
      if (v.exact()) {
        const bool hit_c = s->intersect(r, hc, c);
        if (hit != expect[i].found() || (hit && (h.prim != expect[i].prim || h.t != expect[i].t)))
          tally.fail("differs from brute " + describe(r) + versus(h, {expect[i].t, expect[i].prim}));
        else if (occ != bool(expect_occ[i]) || hit_c != hit || hc.prim != h.prim || hc.t != h.t)
          tally.fail("occluded or counting variant differs " + describe(r));
        const uint64_t steps = c[Counter::node] + c[Counter::leaf] + c[Counter::cell_step];
        if (bound && steps > *bound) tally.fail("step bound reached " + describe(r));
      }
      // A denormal direction component is below what float arithmetic resolves (its products
      // underflow): the double reference sees the ray a few 1e-40 off an edge, the kernel on
      // it. Such rays are checked against brute force and for NaN only.
      if (denormal(r.dir)) continue;
      const RefHit& ref = refs[i];
      if (ref.found() != hit) {
        // A hit exactly at an interval end is decided by rounding (t = tmax = 3 on a lattice).
        if ((ref.found() && at_interval_end(r, ref.t)) || (hit && at_interval_end(r, h.t)))
          continue;
        tally.fail("hit/miss differs from the reference " + describe(r) + versus(h, ref));
      } else if (hit) {
        const PrimRef pr = scene.prims[ref.prim];
        const double e = pr.type == PrimType::sphere
                             ? sphere_t_ratio(r, h.t, ref.t, scene.spheres[pr.index].center, 1.0f)
                             : triangle_t_ratio(r, h.t, ref);
        tally.error(e);
        if (!(e <= 1.0)) tally.fail("t off the reference " + describe(r) + versus(h, ref));
      }
    }
  });
}

}  // namespace
}  // namespace cb::test
