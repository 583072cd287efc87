// Hard case 8, no NaN or inf ever leaves the renderer: invalid rays (NaN/inf origin or
// direction, zero direction, NaN interval, tmin < 0) are rejected at the Strategy API with UsageError, in
// every entry point; and renders of a mixed scene (every primitive kind, one- and two-sided,
// diffuse, mirror and glass materials, lights, regular and SPD mode) are scanned pixel by pixel.
// (Every other render of this suite goes through the same scan, render_kit.hpp.)
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "parity.hpp"
#include "render_kit.hpp"

namespace cb::test {
namespace {

std::vector<Ray> invalid_rays() {
  const float nan = std::nanf("");
  std::vector<Ray> out;
  auto with = [&](auto change) {
    Ray r;
    r.org = Vec3(0.1f), r.dir = Vec3(0.0f, 0.0f, 1.0f);
    change(r);
    out.push_back(r);
  };
  with([&](Ray& r) { r.org.x = nan; });
  with([&](Ray& r) { r.org.y = kInf; });
  with([&](Ray& r) { r.dir.z = nan; });
  with([&](Ray& r) { r.dir.x = -kInf; });
  with([&](Ray& r) { r.dir = Vec3(0.0f); });
  with([&](Ray& r) { r.dir = Vec3(-0.0f); });
  with([&](Ray& r) { r.tmin = nan; });
  with([&](Ray& r) { r.tmax = nan; });
  with([&](Ray& r) { r.tmin = -1.0f; });  // Embree would abort on a negative tnear
  with([&](Ray& r) { r.tmin = -kInf; });
  return out;
}

int rejections(const Strategy& s, const Ray& r) {
  int n = 0;
  Hit h;
  Counters c;
  std::vector<Ray> batch{Ray{}, r};
  std::vector<Hit> hits(2);
  std::vector<uint8_t> blocked(2);
  auto count = [&](auto call) {
    try {
      call();
    } catch (const UsageError&) {
      ++n;
    }
  };
  count([&] { s.intersect(r, h); });
  count([&] { s.intersect(r, h, c); });
  count([&] { s.occluded(r); });
  count([&] { s.occluded(r, c); });
  count([&] { s.intersect(batch, hits); });
  count([&] { s.intersect(batch, hits, c); });
  count([&] { s.occluded(batch, blocked); });
  count([&] { s.occluded(batch, blocked, c); });
  return n;
}

Scene mixed_scene() {
  Scene s = random_scene(8, 150);
  s.materials.clear();
  Material diffuse;
  diffuse.color = Vec3(0.8f, 0.6f, 0.4f), diffuse.ka = 0.1f, diffuse.kd = 0.8f, diffuse.ks = 0.2f;
  diffuse.shine = 20.0f;
  Material mirror;
  mirror.color = Vec3(0.2f), mirror.kd = 0.2f, mirror.ks = 0.8f, mirror.shine = 80.0f;
  Material glass = glass_material(0.85f, 0.15f, 1.5f);
  s.add_material(diffuse), s.add_material(mirror), s.add_material(glass);
  for (uint32_t id = 0; id < s.prims.size(); ++id) {
    const PrimRef r = s.prims[id];
    const uint32_t m = id % 3;
    switch (r.type) {
      case PrimType::sphere: s.spheres[r.index].material = m; break;
      case PrimType::triangle: s.triangles[r.index].material = m; break;
      case PrimType::polygon: s.polygons[r.index].material = m; break;
      case PrimType::cone: s.cones[r.index].material = m; break;
    }
  }
  s.background = Vec3(0.1f, 0.2f, 0.3f);
  s.ambient = Vec3(0.3f);
  for (Vec3 p : {Vec3(3, -3, 4), Vec3(-2, -4, 1), Vec3(0.2f, 0.1f, 0.3f)}) {
    PointLight l;
    l.position = p, l.color = Vec3(0.7f);
    s.lights.push_back(l);
  }
  s.camera.fov_deg = 40.0f, s.camera.width = s.camera.height = 24;
  return s;
}

TEST(NoNaN, InvalidRaysAreRejectedAndRendersAreFinite) {
  const Scene scene = mixed_scene();
  const auto bad = invalid_rays();
  for_each_variant("8 no NaN", strategy_variants(), [&](const StrategyVariant& v, Tally& tally,
                                                       std::string& note) {
    note = "invalid rays not rejected with UsageError (10 kinds x 8 entry points), and "
           "NaN/inf pixels or replaced samples in renders (regular depth 6 and SPD mode)";
    const BuiltStrategy s(scene, v);
    for (const Ray& r : bad) {
      tally.rays += 8;
      const int n = rejections(*s.strategy, r);
      for (int k = n; k < 8; ++k) tally.fail("invalid ray accepted " + describe(r));
    }
    for (bool spd : {false, true}) {
      RenderSettings rs;
      rs.width = rs.height = spd ? 12 : 24;
      rs.spd = spd;
      rs.max_depth = 6;
      rs.count = false;
      rs.progress = false;
      rs.depth_image = true;
      const RenderResult r = render(scene, *s.strategy, rs);
      scan_render(r, INFINITY, tally, spd ? "SPD render" : "render");
      for (const Vec3& p : r.depth->pixels)
        if (!is_finite(p)) tally.fail("non-finite depth pixel");
    }
  });
}

}  // namespace
}  // namespace cb::test
