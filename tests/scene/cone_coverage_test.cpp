// Cone coverage (scene/cone_coverage.hpp): polygons exactly, against closed forms and a fine
// sampling of the cone's rays; spheres exactly along a cylinder, against integration, and by
// Amanatides' disc rule within a measured bound; NFF cones by their sample pattern within a
// bound against a much finer one; and the limit of a ray. Set CB_CONE_REPORT=1 to print the
// measured errors (docs/cone-tracing.md quotes them).
#include "scene/cone_coverage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <vector>

#include "scene/disc_area.hpp"

namespace cb {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The reference samplings' size.
constexpr int kFine = 40000;

bool report() { return std::getenv("CB_CONE_REPORT") != nullptr; }

// A few cones of every kind, on a skew axis away from the origin.
ConeSpec cone(double tan_half_angle, double start_radius) {
  return {{1.0, -2.0, 0.5}, glm::normalize(DVec3(0.3, -0.4, 0.8)), tan_half_angle, start_radius};
}
const std::vector<ConeSpec>& cones() {
  static const std::vector<ConeSpec> all = {cone(0.1, 0.0), cone(1.0, 0.0),  cone(0.05, 0.3),
                                            cone(0.0, 0.4), cone(1e-4, 0.2), cone(1e-200, 0.3)};
  return all;
}

// The point at axial distance t and cross-section coordinates (x, y) in cone_basis' basis.
DVec3 at(const ConeSpec& c, double t, double x, double y) {
  DVec3 u, v;
  cone_basis(c.axis, u, v);
  return c.apex + t * c.axis + x * u + y * v;
}

// Ray through a planar polygon (3D, double) at t >= 0: plane hit, then the winding test in
// the plane's dominant projection.
bool ray_hits_polygon(const ConeRay& r, const std::vector<DVec3>& poly, double& t) {
  DVec3 n(0.0);
  for (size_t i = 0; i < poly.size(); ++i) n += glm::cross(poly[i], poly[(i + 1) % poly.size()]);
  const double denom = glm::dot(n, r.dir);
  if (denom == 0.0) return false;
  t = glm::dot(n, poly[0] - r.org) / denom;
  if (!(t >= 0.0)) return false;
  const DVec3 p = r.org + t * r.dir;
  const DVec3 an = glm::abs(n);
  const int k = an.x > an.y ? (an.x > an.z ? 0 : 2) : (an.y > an.z ? 1 : 2);
  const int i0 = (k + 1) % 3, i1 = (k + 2) % 3;
  int winding = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const DVec3 a = poly[i] - p, b = poly[(i + 1) % poly.size()] - p;
    const double cr = a[i0] * b[i1] - a[i1] * b[i0];
    if (a[i1] <= 0.0) {
      if (b[i1] > 0.0 && cr > 0.0) ++winding;
    } else if (b[i1] <= 0.0 && cr < 0.0) {
      --winding;
    }
  }
  return winding != 0;
}

// Whether the ray's part at t >= 0 meets the solid ball.
bool ray_meets_ball(const ConeRay& r, const DVec3& c, double radius) {
  const DVec3 f = r.org - c;
  const double a = glm::dot(r.dir, r.dir), b = glm::dot(f, r.dir);
  const DVec3 l = f - (b / a) * r.dir;  // the centre's offset from the ray's line
  const double disc = radius * radius - glm::dot(l, l);
  if (disc < 0.0) return false;
  const double t_out = (-b + std::sqrt(a * disc)) / a;
  return t_out >= 0.0;
}

// The fraction of n of the cone's rays for which `hit` holds, the rays spread uniformly over
// the cross-section by the sunflower spiral (a polar grid's rings would quantise the radius of
// a disc centred on the axis to 1 / rings).
double sampled_fraction(const ConeSpec& c, int n, const std::function<bool(const ConeRay&)>& hit) {
  long hits = 0;
  for (int i = 0; i < n; ++i) hits += hit(cone_ray(c, nff_cone_sample(i, n)));
  return double(hits) / n;
}

// A quad in the cross-section plane at axial distance t: [x0, x1] x [y0, y1].
std::vector<DVec3> cross_quad(const ConeSpec& c, double t, double x0, double x1, double y0,
                              double y1) {
  return {at(c, t, x0, y0), at(c, t, x1, y0), at(c, t, x1, y1), at(c, t, x0, y1)};
}

TEST(ConePolygonCoverage, WholeCrossSectionHalfAndQuarter) {
  for (const ConeSpec& c : cones()) {
    SCOPED_TRACE(testing::Message() << "tan " << c.tan_half_angle << " start " << c.start_radius);
    const double t = 5.0, big = 10.0 * c.radius_at(t) + 1.0;
    const ConeCoverage whole =
        polygon_coverage_and_depth(c, cross_quad(c, t, -big, big, -big, big));
    EXPECT_NEAR(whole.fraction, 1.0, 1e-12);
    EXPECT_NEAR(whole.depth, t, 1e-12);
    EXPECT_NEAR(polygon_coverage(c, cross_quad(c, t, 0, big, -big, big)), 0.5, 1e-12);
    EXPECT_NEAR(polygon_coverage(c, cross_quad(c, t, -big, 0, 0, big)), 0.25, 1e-12);
    // A plane tilted 30 degrees about a line through the axis: still half.
    const std::vector<DVec3> tilted = {
        at(c, t - big * 0.5, -big * 0.866, -big), at(c, t + big * 0.5, big * 0.866, -big),
        at(c, t + big * 0.5, big * 0.866, 0.0), at(c, t - big * 0.5, -big * 0.866, 0.0)};
    if (c.tan_half_angle < 1.0) {  // the tilted plane stays in front across the whole cone
      EXPECT_NEAR(polygon_coverage(c, tilted), 0.5, 1e-12);
    }
  }
}

TEST(ConePolygonCoverage, BehindTheApexCoversNothing) {
  for (const ConeSpec& c : cones()) {
    const ConeCoverage behind =
        polygon_coverage_and_depth(c, cross_quad(c, -2.0, -50, 50, -50, 50));
    EXPECT_EQ(behind.fraction, 0.0);
    EXPECT_EQ(behind.depth, std::numeric_limits<double>::infinity());
    // A polygon across the start plane, off the apex: only its part at t >= 0 counts.
    const double r = c.radius_at(0.0);
    const std::vector<DVec3> across = {
        at(c, -0.5, -3 * r - 1, -3 * r - 1), at(c, 1.5, 3 * r + 1, -3 * r - 1),
        at(c, 1.5, 3 * r + 1, 3 * r + 1), at(c, -0.5, -3 * r - 1, 3 * r + 1)};
    const ConeCoverage part = polygon_coverage_and_depth(c, across);
    const double want = sampled_fraction(c, kFine, [&](const ConeRay& ray) {
      double t = 0;
      return ray_hits_polygon(ray, across, t);
    });
    EXPECT_NEAR(part.fraction, want, 2e-3);
  }
}

TEST(ConePolygonCoverage, SameAtAnyDepthWhenScaledWithTheCone) {
  for (const ConeSpec& c : cones()) {
    // Cylinders have no virtual apex; near-cylinders' is too far to move a polygon by.
    if (c.tan_half_angle < 1e-6) continue;
    SCOPED_TRACE(testing::Message() << "tan " << c.tan_half_angle << " start " << c.start_radius);
    // A tilted triangle partly in the cone, and its image under the scaling about the virtual
    // apex that maps the cone onto itself.
    const double r = c.radius_at(3.0);
    const std::vector<DVec3> tri = {at(c, 2.5, -0.6 * r, -1.2 * r), at(c, 3.6, 1.3 * r, 0.1 * r),
                                    at(c, 3.1, -0.2 * r, 0.9 * r)};
    const DVec3 virtual_apex = c.apex - c.axis * (c.start_radius / c.tan_half_angle);
    const ConeCoverage near = polygon_coverage_and_depth(c, tri);
    EXPECT_GT(near.fraction, 0.05);
    EXPECT_LT(near.fraction, 0.95);
    for (double k : {1.5, 4.0, 1e3}) {
      std::vector<DVec3> far;
      for (const DVec3& p : tri) far.push_back(virtual_apex + k * (p - virtual_apex));
      const ConeCoverage moved = polygon_coverage_and_depth(c, far);
      EXPECT_NEAR(moved.fraction, near.fraction, 1e-9) << k;
      const double s0 = c.start_radius / c.tan_half_angle;
      EXPECT_NEAR(moved.depth, k * (near.depth + s0) - s0, 1e-9 * k * (near.depth + s0)) << k;
    }
  }
}

TEST(ConePolygonCoverage, CylinderIsTheSameAtAnyDepth) {
  const ConeSpec c = cone(0.0, 0.4);
  const std::vector<DVec3> tri = {at(c, 2.0, -0.3, -0.5), at(c, 2.4, 0.6, 0.1),
                                  at(c, 2.2, 0.0, 0.45)};
  const double f = polygon_coverage(c, tri);
  std::vector<DVec3> moved;
  for (const DVec3& p : tri) moved.push_back(p + 7.0 * c.axis);
  EXPECT_NEAR(polygon_coverage(c, moved), f, 1e-12);
  EXPECT_GT(f, 0.05);
}

// A concave L in the plane t = 4 + 0.3 x / r - 0.2 y / r, across the cone's axis.
std::vector<DVec3> tilted_l(const ConeSpec& c, double r) {
  const auto p = [&](double x, double y) { return at(c, 4.0 + 0.3 * x - 0.2 * y, x * r, y * r); };
  return {p(-2, -0.3), p(2, -0.3), p(2, 0.2), p(0.2, 0.2), p(0.2, 2), p(-2, 2)};
}

TEST(ConePolygonCoverage, MatchesSampledRaysAndDepth) {
  // Tilted triangles and a concave polygon against the cone's rays sampled on a fine grid.
  for (const ConeSpec& c : cones()) {
    SCOPED_TRACE(testing::Message() << "tan " << c.tan_half_angle << " start " << c.start_radius);
    const double r = c.radius_at(4.0);
    const std::vector<std::vector<DVec3>> polys = {
        {at(c, 3.0, -0.9 * r, -1.1 * r), at(c, 5.5, 1.2 * r, -0.2 * r),
         at(c, 4.2, 0.1 * r, 0.8 * r)},
        tilted_l(c, r),
    };
    for (const auto& poly : polys) {
      const ConeCoverage got = polygon_coverage_and_depth(c, poly);
      double nearest = std::numeric_limits<double>::infinity();
      const double want = sampled_fraction(c, kFine, [&](const ConeRay& ray) {
        double t = 0;
        const bool h = ray_hits_polygon(ray, poly, t);
        if (h) nearest = std::min(nearest, t);
        return h;
      });
      if (report())
        std::printf("polygon  tan %.4f start %.2f  exact %.5f sampled %.5f error %+.6f\n",
                    c.tan_half_angle, c.start_radius, got.fraction, want, want - got.fraction);
      EXPECT_NEAR(got.fraction, want, 5e-4);
      // The sampled rays' nearest hit lies at or a little beyond the exact nearest point.
      EXPECT_LE(got.depth, nearest + 1e-9);
      EXPECT_GE(got.depth, nearest - 0.05 * r);
    }
  }
}

// The exact covered fraction of a cylinder by a ball, by polar integration over the start
// disc: at radius q from the axis, the fraction of the circle inside the silhouette disc.
double integrated_cylinder_ball(double start, double across, double silhouette) {
  const auto arc = [&](double q) {
    if (q == 0.0) return across < silhouette ? 2.0 * kPi : 0.0;
    if (across == 0.0) return q < silhouette ? 2.0 * kPi : 0.0;
    const double c = (q * q + across * across - silhouette * silhouette) / (2.0 * q * across);
    return 2.0 * std::acos(std::clamp(c, -1.0, 1.0));
  };
  // Midpoint rule on a fine grid refined where the arc's measure has kinks.
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double q = start * (i + 0.5) / n;
    sum += arc(q) * q;
  }
  return sum * (start / n) / (kPi * start * start);
}

TEST(ConeSphereCoverage, CylinderIsExact) {
  const ConeSpec c = cone(0.0, 0.5);
  struct Case {
    double along, across, radius;
  };
  for (const Case& k : {Case{3, 0, 0.2}, Case{3, 0.4, 0.3}, Case{3, 0.6, 0.2}, Case{3, 0.1, 2.0},
                        Case{3, 0.9, 0.3}, Case{-0.2, 0.3, 0.5}, Case{-0.6, 0.0, 0.5}}) {
    SCOPED_TRACE(testing::Message() << k.along << " " << k.across << " " << k.radius);
    const DVec3 centre = at(c, k.along, k.across, 0.0);
    const double silhouette =
        k.along >= 0 ? k.radius : std::sqrt(std::max(0.0, k.radius * k.radius - k.along * k.along));
    const double want = integrated_cylinder_ball(c.start_radius, k.across, silhouette);
    EXPECT_NEAR(sphere_coverage(c, centre, k.radius), want, 1e-6 * std::max(want, 1e-3));
    const double sampled = sampled_fraction(
        c, 10000, [&](const ConeRay& r) { return ray_meets_ball(r, centre, k.radius); });
    EXPECT_NEAR(sphere_coverage(c, centre, k.radius), sampled, 1e-2);
    // A cone of vanishing angle tends to the cylinder (for a ball in front of the start: the
    // rule looks from the virtual apex and does not cut a ball at the start plane).
    if (k.along >= k.radius) {
      const ConeSpec nearly = cone(1e-200, c.start_radius);
      EXPECT_NEAR(sphere_coverage(nearly, at(nearly, k.along, k.across, 0.0), k.radius), want,
                  1e-9);
    }
  }
}

// Amanatides' disc rule against the exact fraction of the cone's rays that meet the ball.
// With CB_CONE_REPORT set it also prints, for comparison, a disc through the ends of the true
// silhouette ellipse's major axis (at tan(beta -+ alpha) from the axis), which is not the rule.
TEST(ConeSphereCoverage, DiscRuleErrorIsBounded) {
  struct Bound {
    double half_angle_deg, start, bound;
  };
  // Per cone: the largest error the rule is allowed over the spheres below. A cone with a
  // start radius is the pointed cone from its virtual apex, so one such case stands for all.
  for (const Bound b : {Bound{0.5, 0.0, 5e-4}, Bound{5, 0.0, 5e-3}, Bound{5, 0.5, 5e-3},
                        Bound{20, 0.0, 7e-2}, Bound{45, 0.0, 7e-2}}) {
    const double theta = b.half_angle_deg * kDeg;
    const ConeSpec c = cone(std::tan(theta), b.start);
    const DVec3 virtual_apex = c.apex - c.axis * (b.start / c.tan_half_angle);
    DVec3 u, v;
    cone_basis(c.axis, u, v);
    struct Sphere {
      const char* name;
      double beta, alpha;  // in units of the half angle
    };
    double worst = 0.0, worst_major = 0.0;
    for (const Sphere s : {Sphere{"centred small", 0.0, 0.2}, Sphere{"centred large", 0.0, 3.0},
                           Sphere{"offset small", 0.5, 0.2}, Sphere{"offset", 0.5, 0.5},
                           Sphere{"at the edge", 1.0, 0.3}, Sphere{"partly outside", 1.3, 0.5},
                           Sphere{"offset large", 0.8, 1.5}, Sphere{"mostly outside", 1.6, 0.8}}) {
      const double beta = s.beta * theta, alpha = std::min(s.alpha * theta, 80 * kDeg);
      if (alpha + beta >= 85 * kDeg) continue;
      const double distance = 10.0 + b.start / c.tan_half_angle;
      const DVec3 centre = virtual_apex + distance * (std::cos(beta) * c.axis + std::sin(beta) * u);
      const double radius = distance * std::sin(alpha);
      const double exact = sampled_fraction(
          c, kFine, [&](const ConeRay& r) { return ray_meets_ball(r, centre, radius); });
      const double rule = sphere_coverage(c, centre, radius);
      worst = std::max(worst, std::fabs(rule - exact));
      EXPECT_NEAR(rule, exact, b.bound) << s.name << " half angle " << b.half_angle_deg;
      if (report()) {
        const double lo = std::tan(beta - alpha), hi = std::tan(beta + alpha);
        const double major =
            std::min(1.0, circle_overlap_area(0.5 * (hi - lo), c.tan_half_angle, 0.5 * (hi + lo)) /
                              (kPi * c.tan_half_angle * c.tan_half_angle));
        worst_major = std::max(worst_major, std::fabs(major - exact));
        std::printf(
            "sphere  half-angle %4.1f deg start %.1f  %-15s exact %.5f rule %+.5f "
            "major-axis disc %+.5f\n",
            b.half_angle_deg, b.start, s.name, exact, rule - exact, major - exact);
      }
    }
    if (report())
      std::printf("worst at %.1f deg start %.1f: rule %.5f, major-axis disc %.5f\n",
                  b.half_angle_deg, b.start, worst, worst_major);
  }
}

TEST(ConeSphereCoverage, ContainmentAndBehind) {
  const ConeSpec pointed = cone(0.2, 0.0);
  EXPECT_EQ(sphere_coverage(pointed, pointed.apex + 0.5 * pointed.axis, 1.0), 1.0);
  EXPECT_EQ(sphere_coverage(pointed, pointed.apex - 3.0 * pointed.axis, 1.0), 0.0);
  EXPECT_EQ(sphere_coverage(pointed, at(pointed, 10.0, 8.0, 0.0), 1.0), 0.0);
  // Seen from the apex, a sphere wider than the cone around the axis covers all of it.
  EXPECT_EQ(sphere_coverage(pointed, at(pointed, 10.0, 0.1, 0.0), 5.0), 1.0);
  const ConeSpec wide_start = cone(0.2, 1.0);
  EXPECT_EQ(sphere_coverage(wide_start, wide_start.apex - 2.0 * wide_start.axis, 1.5), 0.0);
}

// NFF cones and cylinders, in front of the cone in several poses.
std::vector<ConeFrame> nff_cones(const ConeSpec& c, double t) {
  const double r = c.radius_at(t);
  const auto make = [&](DVec3 base, double rb, DVec3 apex, double ra, Side side) {
    return make_cone_frame(Cone{Vec3(base), float(rb), Vec3(apex), float(ra), 0, side});
  };
  return {
      // A pole across the cone, through the axis and off it.
      make(at(c, t, -3 * r, 0.0), 0.3 * r, at(c, t, 3 * r, 0.0), 0.3 * r, Side::front),
      make(at(c, t, -3 * r, 0.6 * r), 0.3 * r, at(c, t, 3 * r, 0.8 * r), 0.2 * r, Side::front),
      // A cone seen from its open end, both sides showing, and only its inside.
      make(at(c, t, 0.2 * r, 0.0), 0.8 * r, at(c, t + 2 * r, 0.2 * r, 0.0), 0.0, Side::both),
      make(at(c, t, 0.2 * r, 0.0), 0.8 * r, at(c, t + 2 * r, 0.2 * r, 0.0), 0.0, Side::back),
      // A fat cylinder slanted through the cone's edge.
      make(at(c, t - r, 0.5 * r, -2 * r), 0.7 * r, at(c, t + r, 1.5 * r, 2 * r), 0.7 * r,
           Side::front),
  };
}

TEST(ConeNffCoverage, SamplePatternErrorIsBounded) {
  double worst = 0.0, worst_depth = 0.0;
  for (const ConeSpec& c : cones()) {
    for (const ConeFrame& f : nff_cones(c, 4.0)) {
      const ConeCoverage got = nff_cone_coverage_and_depth(c, f);
      const ConeCoverage fine = nff_cone_coverage_and_depth(c, f, 1 << 15);
      worst = std::max(worst, std::fabs(got.fraction - fine.fraction));
      if (report())
        std::printf("nff cone  tan %.4f start %.2f  K=%d %.5f fine %.5f error %+.5f\n",
                    c.tan_half_angle, c.start_radius, kNffConeSamples, got.fraction, fine.fraction,
                    got.fraction - fine.fraction);
      EXPECT_NEAR(got.fraction, fine.fraction, 0.025);
      if (fine.fraction > 0.0) {
        EXPECT_GE(got.depth, fine.depth - 1e-4 * fine.depth);
        worst_depth = std::max(worst_depth, (got.depth - fine.depth) / c.radius_at(fine.depth));
      }
    }
  }
  if (report()) std::printf("nff worst %.5f, depth %.5f radii\n", worst, worst_depth);
}

TEST(ConeZeroSpread, ARayCoversAllOrNothing) {
  const ConeSpec ray = cone(0.0, 0.0);
  const double big = 3.0;
  // Polygons: hit (1, at the hit's distance), missed, behind.
  const ConeCoverage hit =
      polygon_coverage_and_depth(ray, cross_quad(ray, 4.0, -0.1, big, -big, big));
  EXPECT_EQ(hit.fraction, 1.0);
  EXPECT_NEAR(hit.depth, 4.0, 1e-12);
  EXPECT_EQ(polygon_coverage(ray, cross_quad(ray, 4.0, 0.1, big, -big, big)), 0.0);
  EXPECT_EQ(polygon_coverage(ray, cross_quad(ray, -4.0, -big, big, -big, big)), 0.0);
  // The limit of small cones around the same ray agrees.
  for (const ConeSpec& small : {cone(1e-9, 0.0), cone(0.0, 1e-9), cone(1e-9, 1e-9)}) {
    EXPECT_NEAR(polygon_coverage(small, cross_quad(ray, 4.0, -0.1, big, -big, big)), 1.0, 1e-9);
    EXPECT_NEAR(polygon_coverage(small, cross_quad(ray, 4.0, 0.1, big, -big, big)), 0.0, 1e-9);
  }
  // Spheres: the ray meets the ball or not, also from inside it.
  EXPECT_EQ(sphere_coverage(ray, at(ray, 5.0, 0.5, 0.0), 0.6), 1.0);
  EXPECT_EQ(sphere_coverage(ray, at(ray, 5.0, 0.7, 0.0), 0.6), 0.0);
  EXPECT_EQ(sphere_coverage(ray, at(ray, -0.5, 0.0, 0.0), 0.6), 1.0);
  EXPECT_EQ(sphere_coverage(ray, at(ray, -0.7, 0.0, 0.0), 0.6), 0.0);
  // NFF cones: the kernel's answer for the axis ray.
  for (const ConeFrame& f : nff_cones(cone(0.05, 0.1), 4.0)) {
    const ConeRay r = cone_ray(ray, {0.0, 0.0});
    float t = 0.0f;
    const bool kernel =
        intersect_cone(f, PreparedRay(Ray{Vec3(r.org), 0.0f, Vec3(r.dir), kInf}), 0.0f, kInf, t);
    const ConeCoverage got = nff_cone_coverage_and_depth(ray, f);
    EXPECT_EQ(got.fraction, kernel ? 1.0 : 0.0);
    if (kernel) {
      EXPECT_EQ(got.depth, double(t));
    }
  }
}

}  // namespace
}  // namespace cb
