// The cone query's per-primitive answer (scene/cone_query.hpp): bad cones refused in one line;
// the solid's profile against dense sampling; fragments of triangles on a bounded range, of
// spheres and of one-sided primitives against the cone's own rays traced one by one.
#include "scene/cone_query.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "scene/primitive_set.hpp"

namespace cb {
namespace {

constexpr double kInfD = std::numeric_limits<double>::infinity();

std::string usage_error(const ConeQuery& q) {
  try {
    checked_cone(q);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ConeQuery, BadConesAreRefusedNamingTheValue) {
  for (const double degrees : {-1.0, 90.0, 120.0, std::nan("")}) {
    try {
      cone_from_angle(DVec3(0.0), DVec3(0, 0, 1), degrees);
      FAIL() << degrees;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("is not in [0, 90)"), std::string::npos) << e.what();
    }
  }
  ConeQuery q;
  q.cone.tan_half_angle = -0.5;
  EXPECT_NE(usage_error(q).find("-0.5"), std::string::npos);
  q = {};
  q.cone.axis = DVec3(0.0);
  EXPECT_NE(usage_error(q).find("axis"), std::string::npos);
  q = {};
  q.cone.apex.x = std::nan("");
  EXPECT_NE(usage_error(q).find("apex"), std::string::npos);
  q = {};
  q.tmin = -1.0;
  EXPECT_NE(usage_error(q).find("range"), std::string::npos);
  q = {};
  q.tmax = std::nan("");
  EXPECT_NE(usage_error(q).find("range"), std::string::npos);
  q = {};
  q.cone.start_radius = kInfD;
  EXPECT_NE(usage_error(q).find("start radius"), std::string::npos);
  q = {};
  q.cone.axis = DVec3(0, 0, 3);
  EXPECT_EQ(usage_error(q), "");
  EXPECT_EQ(checked_cone(q).cone.axis, DVec3(0, 0, 1));
}

// The profile's distance and nearest t against a dense sampling of the trapezoid.
TEST(ConeQuery, ProfileDistanceAndNearestDepthMatchSampling) {
  const ConeProfile profiles[] = {{0.0, 4.0, 0.0, 0.5}, {1.0, 3.0, 0.2, 0.1}, {0.5, 2.0, 0.3, 0.0},
                                  {0.0, 5.0, 0.0, 0.0}};
  const double points[][3] = {{2.0, 0.5, 0.3},  {-1.0, 0.0, 1.5}, {5.0, 3.0, 1.2}, {2.0, 3.0, 1.0},
                              {1.5, 0.1, 0.05}, {3.5, 2.5, 0.8},  {0.2, 0.6, 0.7}, {6.0, 0.0, 0.5}};
  const int n = 1200;
  for (const ConeProfile& p : profiles)
    for (const auto& pt : points) {
      double best = kInfD, nearest = kInfD;
      for (int i = 0; i <= n; ++i) {
        const double t = p.t0 + (p.t1 - p.t0) * i / n;
        const double r = p.r0 + p.k * t;
        for (int j = 0; j <= n / 4; ++j) {
          const double s = r * j / (n / 4);
          const double d = std::hypot(t - pt[0], s - pt[1]);
          best = std::min(best, d);
          if (d <= pt[2]) nearest = std::min(nearest, t);
        }
      }
      const double step = (p.t1 - p.t0) / n + 1e-12;
      EXPECT_NEAR(p.distance(pt[0], pt[1]), best, 2.0 * step) << pt[0] << " " << pt[1];
      EXPECT_LE(p.distance(pt[0], pt[1]), best + 1e-12);
      const auto got = p.nearest_t(pt[0], pt[1], pt[2]);
      if (!std::isfinite(nearest)) {
        // Sampling may miss a sliver of contact; the exact answer then lies within a step.
        if (got) {
          EXPECT_GE(p.distance(pt[0], pt[1]), pt[2] - 2.0 * step);
        }
        continue;
      }
      ASSERT_TRUE(got.has_value()) << pt[0] << " " << pt[1] << " " << pt[2];
      EXPECT_LE(*got, nearest + 1e-12);
      EXPECT_NEAR(*got, nearest, 4.0 * step);
    }
}

// A one-triangle scene and its fragment against the cone's rays traced one by one.
Scene one(const Triangle& t) {
  Scene s;
  s.add(t);
  return s;
}

struct Traced {
  double fraction = 0.0, depth = kInfD;
};

// The share of n² stratified cone rays that meet the triangle at axial t in the range, and the
// least such t (both sides seen).
Traced trace_triangle(const ConeQuery& q, const DVec3& a, const DVec3& b, const DVec3& c, int n) {
  Traced out;
  int hits = 0, total = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const glm::dvec2 p(-1.0 + (i + 0.5) * 2.0 / n, -1.0 + (j + 0.5) * 2.0 / n);
      if (glm::dot(p, p) > 1.0) continue;
      ++total;
      const ConeRay r = cone_ray(q.cone, p);
      const DVec3 e1 = b - a, e2 = c - a, h = glm::cross(r.dir, e2);
      const double det = glm::dot(e1, h);
      if (det == 0.0) continue;
      const DVec3 s = r.org - a;
      const double u = glm::dot(s, h) / det;
      const DVec3 qv = glm::cross(s, e1);
      const double v = glm::dot(r.dir, qv) / det;
      const double t = glm::dot(e2, qv) / det;  // the axial distance (dir's axial part is 1)
      if (u < 0 || v < 0 || u + v > 1 || t < q.tmin || t > q.tmax) continue;
      ++hits;
      out.depth = std::min(out.depth, t);
    }
  out.fraction = double(hits) / total;
  return out;
}

TEST(ConeQuery, TriangleOnABoundedRangeMatchesTracedRays) {
  // A triangle tilted along the axis, so the range cuts it.
  const DVec3 a(-2.0, -2.0, 2.0), b(2.0, -2.0, 6.0), c(0.0, 2.5, 4.0);
  Triangle t;
  t.v[0] = Vec3(a), t.v[1] = Vec3(b), t.v[2] = Vec3(c);
  t.side = Side::both;
  const Scene s = one(t);
  const PrimitiveSet prims(s);
  for (const auto& [tmin, tmax] : {std::pair{0.0, kInfD}, {3.0, 5.0}, {0.0, 3.5}, {4.5, kInfD}}) {
    ConeQuery q = cone_from_angle(DVec3(0.3, 0.1, 0.0), DVec3(0.05, 0.0, 1.0), 20.0, 0.1);
    q.tmin = tmin, q.tmax = tmax;
    ConeFragment f;
    const Traced want = trace_triangle(q, a, b, c, 400);
    ASSERT_TRUE(cone_fragment(prims, 0, q, f)) << tmin << " " << tmax;
    EXPECT_NEAR(f.fraction, want.fraction, 4e-3) << tmin << " " << tmax;
    EXPECT_LE(f.depth, want.depth + 1e-9);
    EXPECT_NEAR(f.depth, want.depth, 0.05);
    EXPECT_GE(f.depth, tmin);
  }
  // A range wholly before the triangle meets nothing.
  ConeQuery q = cone_from_angle(DVec3(0.0), DVec3(0, 0, 1), 20.0);
  q.tmax = 1.5;
  ConeFragment f;
  EXPECT_FALSE(cone_fragment(prims, 0, q, f));
}

TEST(ConeQuery, OneSidedPrimitivesAreSeenFromTheirVisibleSideOnly) {
  Triangle t;
  t.v[0] = Vec3(-1, -1, 5), t.v[1] = Vec3(1, -1, 5), t.v[2] = Vec3(0, 1, 5);  // ccw from +z
  Scene s = one(t);
  Sphere ball;
  ball.center = Vec3(0, 0, 0), ball.radius = 2.0f;
  s.add(ball);  // front: outside visible
  ball.side = Side::back;
  s.add(ball);  // back: inside visible
  const PrimitiveSet prims(s);
  ConeFragment f;
  const ConeQuery from_below = cone_from_angle(DVec3(0, 0, 2.5), DVec3(0, 0, 1), 10.0);
  const ConeQuery from_above = cone_from_angle(DVec3(0, 0, 9), DVec3(0, 0, -1), 10.0);
  ASSERT_EQ(prims.type(0), PrimType::triangle);
  EXPECT_TRUE(cone_fragment(prims, 0, from_above, f));
  EXPECT_FALSE(cone_fragment(prims, 0, from_below, f));
  // From inside the ball: only the inside-visible one, covering everything at its far wall.
  const ConeQuery inside = cone_from_angle(DVec3(0.5, 0, 0), DVec3(1, 0, 0), 30.0);
  int seen = 0;
  for (uint32_t id = 0; id < prims.size(); ++id) {
    if (prims.type(id) != PrimType::sphere) continue;
    const bool met = cone_fragment(prims, id, inside, f);
    EXPECT_EQ(met, prims.sphere(id).side == Side::back);
    if (met) {
      ++seen;
      EXPECT_EQ(f.fraction, 1.0);
      EXPECT_NEAR(f.depth, 1.5, 1e-6);  // the far wall along the axis: 2 - 0.5
    }
  }
  EXPECT_EQ(seen, 1);
}

// A sphere's depth is the nearest point of the ball inside the cone: along a ray, where the
// ray enters; for a cone, at most the nearest of its traced rays' entries, and close to it.
TEST(ConeQuery, SphereDepthIsTheNearestPointInsideTheCone) {
  Scene s;
  Sphere ball;
  ball.center = Vec3(0.4f, 0.0f, 6.0f), ball.radius = 1.0f;
  s.add(ball);
  const PrimitiveSet prims(s);
  ConeFragment f;
  ASSERT_TRUE(cone_fragment(prims, 0, cone_from_angle(DVec3(0.0), DVec3(0, 0, 1), 0.0), f));
  EXPECT_NEAR(f.depth, 6.0 - std::sqrt(1.0 - 0.16), 1e-6);
  EXPECT_EQ(f.fraction, 1.0);
  for (const double degrees : {3.0, 10.0, 30.0}) {
    const ConeQuery q = cone_from_angle(DVec3(0.0), DVec3(0.2, 0, 1), degrees);
    ASSERT_TRUE(cone_fragment(prims, 0, q, f));
    double traced = kInfD;
    const int n = 300;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const glm::dvec2 p(-1.0 + (i + 0.5) * 2.0 / n, -1.0 + (j + 0.5) * 2.0 / n);
        if (glm::dot(p, p) > 1.0) continue;
        const ConeRay r = cone_ray(q.cone, p);
        const DVec3 o = r.org - DVec3(ball.center);
        const double a = glm::dot(r.dir, r.dir), b = glm::dot(o, r.dir), c = glm::dot(o, o) - 1.0;
        const double disc = b * b - a * c;
        if (disc >= 0.0) traced = std::min(traced, (-b - std::sqrt(disc)) / a);
      }
    EXPECT_LE(f.depth, traced + 1e-9) << degrees;
    EXPECT_NEAR(f.depth, traced, 0.02) << degrees;
  }
  // Off to the side by more than the spread: not met at all.
  EXPECT_FALSE(cone_fragment(prims, 0, cone_from_angle(DVec3(0.0), DVec3(1, 0, 1), 5.0), f));
}

}  // namespace
}  // namespace cb
