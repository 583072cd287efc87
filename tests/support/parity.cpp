#include "parity.hpp"

#include <bit>
#include <cmath>
#include <random>
#include <sstream>

#include "accel/registry.hpp"
#include "scene/primitive_set.hpp"
#include "test_strategy.hpp"

namespace cb::test {
namespace {

Vec3 rand_vec(std::mt19937& rng, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  const float x = u(rng), y = u(rng), z = u(rng);
  return {x, y, z};
}

std::string describe(const Ray& r) {
  std::ostringstream s;
  s.precision(9);
  s << "ray org (" << r.org.x << ", " << r.org.y << ", " << r.org.z << ") dir (" << r.dir.x
    << ", " << r.dir.y << ", " << r.dir.z << ") [" << r.tmin << ", " << r.tmax << "]";
  return s.str();
}

}  // namespace

Scene random_scene(uint32_t seed, uint32_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Scene s;
  s.name = "random-" + std::to_string(seed);
  s.add_material(Material{});
  const Side sides[3] = {Side::front, Side::back, Side::both};
  for (uint32_t i = 0; i < n; ++i) {
    const Vec3 c = rand_vec(rng, -1.0f, 1.0f);
    const float size = 0.02f + 0.3f * u(rng) * u(rng);
    const Side side = sides[std::uniform_int_distribution<int>(0, 2)(rng)];
    switch (i % 5) {
      case 0:
        s.add(Sphere{c, size, 0, side});
        break;
      case 1: {
        Triangle t;
        for (Vec3& v : t.v) v = c + rand_vec(rng, -size, size) * 2.0f;
        t.side = side;
        s.add(t);
        break;
      }
      case 2: {  // convex quad in a random plane
        const Vec3 a = glm::normalize(rand_vec(rng, -1, 1) + Vec3(1e-3f));
        const Vec3 b = glm::normalize(glm::cross(a, glm::normalize(rand_vec(rng, -1, 1) + Vec3(0, 0, 2))));
        const Vec3 q[4] = {c - a * size - b * size, c + a * size - b * size,
                           c + a * size + b * size, c - a * size + b * size};
        s.add_polygon(q, 4, 0, side);
        break;
      }
      case 3: {  // concave star in an axis plane; every other one large enough for a BVH
        const int points = (i / 5) % 2 ? 5 : 24;
        Vec3 q[48];
        for (int k = 0; k < 2 * points; ++k) {
          const float ang = kPi * float(k) / float(points), r = (k % 2) ? size : size * 0.4f;
          q[k] = c + Vec3(r * std::cos(ang), r * std::sin(ang), 0.0f);
        }
        s.add_polygon(q, uint32_t(2 * points), 0, side);
        break;
      }
      case 4: {
        const Vec3 axis = rand_vec(rng, -1, 1) * size * 3.0f + Vec3(0, 0, 1e-3f);
        const float rb = size * 0.5f, ra = (u(rng) < 0.5f) ? rb : rb * u(rng);
        s.add(Cone{c, rb, c + axis, ra, 0, side});
        break;
      }
    }
  }
  s.camera.from = {0.3f, -3.5f, 1.2f};
  s.camera.at = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  return s;
}

std::vector<Ray> random_rays(const Scene& scene, uint32_t seed, uint32_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const Box3 box = scene.bounds();
  const Vec3 lo = box.lo, ext = box.extent();
  std::vector<Ray> rays;
  rays.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    Ray r;
    const Vec3 inside = lo + Vec3(u(rng), u(rng), u(rng)) * ext;
    switch (i % 6) {
      case 0:  // from outside towards a point inside
      case 1: {
        const Vec3 far = box.center() + glm::normalize(rand_vec(rng, -1, 1) + Vec3(1e-4f)) *
                                            glm::length(ext) * 1.5f;
        r.org = far;
        r.dir = glm::normalize(inside - far);
        break;
      }
      case 2:  // from inside, random direction
        r.org = inside;
        r.dir = glm::normalize(rand_vec(rng, -1, 1) + Vec3(1e-4f));
        break;
      case 3: {  // axis-parallel, with 0 and -0 components
        r.org = inside;
        const int axis = int(u(rng) * 3) % 3;
        r.dir = Vec3(u(rng) < 0.5f ? 0.0f : -0.0f);
        r.dir[axis] = u(rng) < 0.5f ? 1.0f : -1.0f;
        break;
      }
      case 4: {  // starting on the box boundary
        r.org = inside;
        const int axis = int(u(rng) * 3) % 3;
        r.org[axis] = u(rng) < 0.5f ? box.lo[axis] : box.hi[axis];
        r.dir = glm::normalize(rand_vec(rng, -1, 1) + Vec3(1e-4f));
        break;
      }
      case 5:  // finite segment (shadow-ray like)
        r.org = inside;
        r.dir = glm::normalize(rand_vec(rng, -1, 1) + Vec3(1e-4f));
        r.tmax = u(rng) * glm::length(ext) * 0.5f;
        break;
    }
    rays.push_back(r);
  }
  return rays;
}

std::vector<Ray> camera_rays(const Scene& scene, int width, int height) {
  const CameraFrame frame(scene.camera, width, height);
  std::vector<Ray> rays;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rays.push_back(frame.eye_ray(float(x), float(y)));
  return rays;
}

namespace {

DVec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const DVec3 v(n(rng), n(rng), n(rng));
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

std::string describe(const ConeQuery& q) {
  const ConeSpec& c = q.cone;
  std::ostringstream s;
  s.precision(17);
  s << "cone apex (" << c.apex.x << ", " << c.apex.y << ", " << c.apex.z << ") axis (" << c.axis.x
    << ", " << c.axis.y << ", " << c.axis.z << ") tan " << c.tan_half_angle << " start "
    << c.start_radius << " [" << q.tmin << ", " << q.tmax << "]";
  return s.str();
}

std::string describe(const std::vector<ConeFragment>& fragments) {
  std::ostringstream s;
  s.precision(17);
  s << fragments.size() << " fragments";
  for (const ConeFragment& f : fragments) s << " (" << f.prim << " " << f.fraction << " " << f.depth << ")";
  return s.str();
}

}  // namespace

std::vector<ConeQuery> random_cones(const Scene& scene, uint32_t seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Box3 box = scene.bounds();
  const DVec3 lo(box.lo), hi(box.hi);
  const double size = glm::length(hi - lo);
  const double degrees[] = {0.0, 0.5, 2.0, 5.0, 20.0, 45.0};
  std::vector<ConeQuery> out;
  for (int i = 0; i < n; ++i) {
    const DVec3 target = lo + (hi - lo) * DVec3(u(rng), u(rng), u(rng));
    const DVec3 apex = i % 3 == 0 ? target + random_unit(rng) * (0.15 * size)
                                  : 0.5 * (lo + hi) + random_unit(rng) * (1.5 * size);
    DVec3 axis = target - apex;
    if (i % 7 == 0 || !(glm::length(axis) > 0.0)) axis = random_unit(rng);
    const double start = i % 4 == 1 ? 0.02 * size * u(rng) : 0.0;
    ConeQuery q = cone_from_angle(apex, axis, degrees[i % 6], start);
    if (i % 5 == 2) q.tmin = 0.25 * size * u(rng), q.tmax = q.tmin + size * u(rng);
    out.push_back(q);
  }
  return out;
}

std::vector<std::vector<ConeFragment>> brute_cone_answers(const Scene& scene,
                                                          const std::vector<ConeQuery>& cones) {
  const PrimitiveSet prims(scene);
  const auto brute = make_strategy("brute", nullptr, prims);
  std::vector<std::vector<ConeFragment>> out(cones.size());
  for (std::size_t i = 0; i < cones.size(); ++i) brute->cone(cones[i], out[i]);
  return out;
}

ConeParityReport check_cone_parity(const Scene& scene, const std::vector<ConeQuery>& cones,
                                   const std::vector<std::vector<ConeFragment>>& expected,
                                   const std::string& strategy, const nlohmann::json& params) {
  const PrimitiveSet prims(scene);
  const auto tested = test::make_test_strategy(strategy, params, prims);
  ConeParityReport rep;
  std::vector<ConeFragment> got, counted;
  for (std::size_t i = 0; i < cones.size(); ++i) {
    const ConeQuery& q = cones[i];
    const std::vector<ConeFragment>& want = expected[i];
    ++rep.cones;
    rep.fragments += want.size();
    tested->cone(q, got);
    Counters c1, c2;
    tested->cone(q, counted, c1);
    tested->cone(q, counted, c2);
    rep.prim_tests += c1.prim_tests();
    const uint64_t hits = c1[Counter::hit_sphere] + c1[Counter::hit_polygon] +
                          c1[Counter::hit_triangle] + c1[Counter::hit_cone];
    std::string failure;
    if (got != want) failure = "brute " + describe(want) + ", " + strategy + " " + describe(got);
    else if (counted != want) failure = "the counting variant answers otherwise: " + describe(counted);
    else if (hits != want.size()) failure = std::to_string(hits) + " hits counted for " + describe(want);
    else if (!(c1 == c2)) failure = "counts differ between runs";
    if (failure.empty()) continue;
    if (rep.mismatch++ == 0) rep.first_failure = describe(q) + ": " + failure;
  }
  return rep;
}

ParityReport check_parity(const Scene& scene, const std::vector<Ray>& rays,
                          const std::string& strategy, const nlohmann::json& params) {
  const PrimitiveSet prims(scene);
  const auto reference = make_strategy("brute", nullptr, prims);
  const auto tested = test::make_test_strategy(strategy, params, prims);
  ParityReport rep;
  auto fail = [&](uint64_t& counter, const std::string& what) {
    if (counter++ == 0 && rep.first_failure.empty()) rep.first_failure = what;
  };
  // The tested strategy's single-ray answers (each checked against brute force below), which
  // its batch queries must repeat.
  std::vector<Hit> single_hits(rays.size());
  std::vector<uint8_t> single_blocked(rays.size());
  // The whole hit, bit for bit: which triangle of a polygon (sub) and where on it (u, v)
  // follow from the primitive test alone, so every exact strategy must agree on them too.
  const auto same_hit = [](const Hit& a, const Hit& b) {
    return a.prim == b.prim && a.t == b.t && a.sub == b.sub &&
           std::bit_cast<uint32_t>(a.u) == std::bit_cast<uint32_t>(b.u) &&
           std::bit_cast<uint32_t>(a.v) == std::bit_cast<uint32_t>(b.v);
  };
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    ++rep.rays;
    Hit want, got, got_counted;
    Counters c1, c2;
    const bool w = reference->intersect(r, want);
    rep.hits += w;
    const bool g = tested->intersect(r, got);
    const bool gc = tested->intersect(r, got_counted, c1);
    single_hits[i] = got;
    if (w != g || (w && !same_hit(want, got))) {
      std::ostringstream s;
      s.precision(9);
      s << describe(r) << ": brute " << (w ? std::to_string(want.prim) : "miss") << " t=" << want.t
        << " sub=" << want.sub << " u=" << want.u << " v=" << want.v << ", " << strategy << " "
        << (g ? std::to_string(got.prim) : "miss") << " t=" << got.t << " sub=" << got.sub
        << " u=" << got.u << " v=" << got.v;
      fail(rep.closest_mismatch, s.str());
    }
    if (g != gc || (g && !same_hit(got, got_counted)))
      fail(rep.count_mismatch, describe(r) + ": counting and timing variants disagree");
    // Counting is deterministic: the same ray counted twice gives the same counts.
    tested->intersect(r, got_counted, c2);
    if (!(c1 == c2)) fail(rep.count_mismatch, describe(r) + ": counts differ between runs");
    const bool wo = reference->occluded(r);
    const bool go = tested->occluded(r);
    Counters c3;
    const bool goc = tested->occluded(r, c3);
    single_blocked[i] = go;
    if (wo != go || go != goc)
      fail(rep.occluded_mismatch, describe(r) + ": occluded brute " + std::to_string(wo) + ", " +
                                      strategy + " " + std::to_string(go) + "/" +
                                      std::to_string(goc));
  }
  // The batch queries (the harness's; the wide BVH answers them in packets with `packet`),
  // timing and counting variants, answer every ray as the single-ray queries did.
  std::vector<Hit> batch_hits(rays.size()), counted_hits(rays.size());
  std::vector<uint8_t> batch_blocked(rays.size()), counted_blocked(rays.size());
  Counters batch_counts;
  tested->intersect(rays, batch_hits);
  tested->intersect(rays, counted_hits, batch_counts);
  tested->occluded(rays, batch_blocked);
  tested->occluded(rays, counted_blocked, batch_counts);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const bool single = single_hits[i].found();
    if (batch_hits[i].found() != single || (single && !same_hit(batch_hits[i], single_hits[i])) ||
        !same_hit(batch_hits[i], counted_hits[i]))
      fail(rep.closest_mismatch, describe(rays[i]) + ": the batch query's hit differs from the single ray's");
    if (batch_blocked[i] != single_blocked[i] || counted_blocked[i] != single_blocked[i])
      fail(rep.occluded_mismatch, describe(rays[i]) + ": the batch query's occlusion differs from the single ray's");
  }
  return rep;
}

}  // namespace cb::test
