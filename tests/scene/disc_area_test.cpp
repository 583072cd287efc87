// The exact disc areas (scene/disc_area.hpp) against numerical integration over vertical
// chords: adaptive Simpson on the length of each vertical line's part inside both figures.
#include "scene/disc_area.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace cb {
namespace {

using glm::dvec2;
constexpr double kPi = std::numbers::pi;

double simpson_step(const std::function<double(double)>& f, double a, double b, double fa,
                    double fm, double fb, double whole, double eps, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::fabs(left + right - whole) <= 15.0 * eps)
    return left + right + (left + right - whole) / 15.0;
  return simpson_step(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
         simpson_step(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
}

// Adaptive Simpson over [a, b] split at the given breakpoints (where f has kinks), each piece
// to an absolute tolerance of eps times its share of the interval.
double integrate(const std::function<double(double)>& f, double a, double b,
                 std::vector<double> breaks, double eps) {
  breaks.push_back(a);
  breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  double sum = 0.0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double lo = std::max(a, breaks[i]), hi = std::min(b, breaks[i + 1]);
    if (!(hi > lo)) continue;
    const double fa = f(lo), fb = f(hi), fm = f(0.5 * (lo + hi));
    const double whole = (hi - lo) / 6.0 * (fa + 4.0 * fm + fb);
    sum += simpson_step(f, lo, hi, fa, fm, fb, whole, eps * (hi - lo) / (b - a), 48);
  }
  return sum;
}

double half_chord(double r, double x) { return std::sqrt(std::max(r * r - x * x, 0.0)); }

// Discs at (0, 0) and (d, 0): each vertical line's part inside both has length 2 min(h1, h2).
double numeric_overlap(double r1, double r2, double d) {
  const double lo = std::max(-r1, d - r2), hi = std::min(r1, d + r2);
  if (!(hi > lo)) return 0.0;
  const auto f = [&](double x) { return 2.0 * std::min(half_chord(r1, x), half_chord(r2, x - d)); };
  // The chord lengths' kink (where the circles cross) and the smaller disc's centre.
  std::vector<double> breaks{d > 0 ? (d * d + r1 * r1 - r2 * r2) / (2.0 * d) : 0.0,
                             r1 < r2 ? 0.0 : d};
  const double height = std::max({f(breaks[0]), f(breaks[1]), f(0.5 * (lo + hi))});
  return integrate(f, lo, hi, breaks, 1e-10 * (hi - lo) * height);
}

// The polygon's part on the vertical line at x (even-odd crossings) within the disc's chord.
double polygon_chord_in_disc(const std::vector<dvec2>& poly, dvec2 c, double r, double x) {
  const double h = half_chord(r, x - c.x);
  if (h == 0.0) return 0.0;
  std::vector<double> ys;
  for (size_t i = 0; i < poly.size(); ++i) {
    const dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if ((a.x <= x) == (b.x <= x)) continue;
    ys.push_back(a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x));
  }
  std::sort(ys.begin(), ys.end());
  double length = 0.0;
  for (size_t i = 0; i + 1 < ys.size(); i += 2)
    length += std::max(0.0, std::min(ys[i + 1], c.y + h) - std::max(ys[i], c.y - h));
  return length;
}

double numeric_polygon_disc(const std::vector<dvec2>& poly, dvec2 c, double r) {
  std::vector<double> breaks;
  for (const dvec2& p : poly) breaks.push_back(p.x);
  const auto f = [&](double x) { return polygon_chord_in_disc(poly, c, r, x); };
  return integrate(f, c.x - r, c.x + r, breaks, 1e-11 * r * r);
}

// Within rel of want, or of the scale's square where want is 0 (the sum of pieces that cancel
// is 0 only to rounding).
void expect_relative(double got, double want, double rel, const char* what, double scale = 0) {
  EXPECT_TRUE(std::isfinite(got)) << what;
  EXPECT_NEAR(got, want, std::max(rel * std::fabs(want), 1e-15 * scale * scale)) << what;
}

TEST(ConeCircleOverlap, MatchesIntegrationInManyConfigurations) {
  struct Case {
    double r1, r2, d;
  };
  std::vector<Case> cases = {
      {1, 1, 1},        {1, 1, 0.1},           {1, 0.5, 0.2},     {1, 0.5, 0.5 + 1e-6},
      {1, 0.5, 0.7},    {1, 0.5, 1.4},         {1, 1, 2 - 1e-3},  {1, 1, 2 - 1e-6},
      {2, 0.1, 1.95},   {2, 0.1, 2.05},        {1e-3, 1, 1},      {3, 1, 3.9999},
      {1, 3, 2.0001},   {0.5, 2, 1.5 + 1e-9},  {1, 1, 1.9999999}, {5, 4, 8.5},
      {1, 1, 2 - 1e-9}, {1, 0.5, 0.5 + 1e-10}, {1e-4, 1, 1},      {1e3, 1e-3, 1e3},
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const double r1 = 0.01 + 2.0 * u(rng), r2 = 0.01 + 2.0 * u(rng);
    const double lo = std::fabs(r1 - r2), hi = r1 + r2;
    cases.push_back({r1, r2, lo + (hi - lo) * u(rng)});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << "r1 " << c.r1 << " r2 " << c.r2 << " d " << c.d);
    const double want = numeric_overlap(c.r1, c.r2, c.d);
    expect_relative(circle_overlap_area(c.r1, c.r2, c.d), want, 1e-6, "lens");
    expect_relative(circle_overlap_area(c.r2, c.r1, -c.d), want, 1e-6, "swapped");
  }
}

TEST(ConeCircleOverlap, ContainmentDisjointTangentAndZeroRadii) {
  EXPECT_DOUBLE_EQ(circle_overlap_area(1, 1, 0), kPi);
  EXPECT_DOUBLE_EQ(circle_overlap_area(2, 0.5, 0), kPi * 0.25);
  EXPECT_DOUBLE_EQ(circle_overlap_area(2, 0.5, 1.5), kPi * 0.25);  // internally tangent
  EXPECT_DOUBLE_EQ(circle_overlap_area(0.5, 2, 1.2), kPi * 0.25);
  EXPECT_EQ(circle_overlap_area(1, 1, 2), 0.0);  // externally tangent
  EXPECT_EQ(circle_overlap_area(1, 1, 5), 0.0);
  EXPECT_EQ(circle_overlap_area(0, 1, 0.5), 0.0);
  EXPECT_EQ(circle_overlap_area(0, 0, 0), 0.0);
  EXPECT_EQ(circle_overlap_area(-1, 1, 0), 0.0);
}

TEST(ConeCircleOverlap, NoNanJustOutsideTheLensRange) {
  const double r1 = 0.7, r2 = 0.3;
  for (double d : {r1 + r2, std::fabs(r1 - r2)}) {
    for (int ulps = -4; ulps <= 4; ++ulps) {
      double x = d;
      for (int k = 0; k < std::abs(ulps); ++k) x = std::nextafter(x, ulps > 0 ? 10.0 : -10.0);
      const double a = circle_overlap_area(r1, r2, x);
      EXPECT_TRUE(std::isfinite(a));
      EXPECT_GE(a, 0.0);
      EXPECT_LE(a, kPi * r2 * r2);
    }
  }
  // Equal radii at d = 0 and d just above 0.
  EXPECT_DOUBLE_EQ(circle_overlap_area(1, 1, 1e-300), kPi);
  EXPECT_NEAR(circle_overlap_area(1, 1, 1e-12), kPi, 1e-11);
}

std::vector<dvec2> reversed(std::vector<dvec2> p) {
  std::reverse(p.begin(), p.end());
  return p;
}

std::vector<dvec2> regular(int n, dvec2 c, double r, double phase = 0.0) {
  std::vector<dvec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * kPi * i / n;
    p.push_back(c + r * dvec2(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(ConePolygonDisc, MatchesIntegrationEitherOrientation) {
  const dvec2 c(0.3, -0.2);
  const double r = 0.8;
  struct Case {
    const char* name;
    std::vector<dvec2> poly;
  };
  const std::vector<Case> cases = {
      {"square across the circle", {{0, -1}, {1.5, -1}, {1.5, 0.5}, {0, 0.5}}},
      {"triangle inside", {{0.2, -0.3}, {0.5, -0.1}, {0.3, 0.1}}},
      {"triangle through", {{-1, -1}, {2, -0.5}, {0.2, 1.4}}},
      {"concave L", {{-1, -1}, {1, -1}, {1, -0.4}, {0.1, -0.4}, {0.1, 1}, {-1, 1}}},
      {"concave comb",
       {{-0.8, -0.9},
        {1.4, -0.9},
        {1.4, 0.7},
        {0.9, 0.7},
        {0.9, -0.5},
        {0.5, -0.5},
        {0.5, 0.7},
        {0.1, 0.7},
        {0.1, -0.5},
        {-0.3, -0.5},
        {-0.3, 0.7},
        {-0.8, 0.7}}},
      {"star",
       [&] {
         std::vector<dvec2> p;
         for (int i = 0; i < 10; ++i) {
           const double a = kPi * i / 5, rr = i % 2 ? 0.4 : 1.1;
           p.push_back(c + dvec2(0.1, 0.05) + rr * dvec2(std::cos(a), std::sin(a)));
         }
         return p;
       }()},
      {"encloses the disc", {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}},
      {"disjoint", {{2, 2}, {3, 2}, {3, 3}}},
      {"edge tangent", {{c.x + r, -2}, {3, -2}, {3, 2}, {c.x + r, 2}}},
      {"edge tangent inside", {{c.x - 2, -2}, {c.x + r, -2}, {c.x + r, 2}, {c.x - 2, 2}}},
      {"inscribed square", regular(4, c, r, 0.3)},
      {"inscribed triangle", regular(3, c, r, 1.0)},
      {"vertices on the circle, edges out", {{c.x + r, c.y}, {c.x + 2, c.y + 2}, {c.x, c.y + r}}},
      {"repeated vertices",
       {{0, -1}, {0, -1}, {1.5, -1}, {1.5, 0.5}, {1.5, 0.5}, {0, 0.5}, {0, -1}}},
      {"far huge triangle", {{-1e3, -1e3}, {1e3, -1e3}, {0.3, -0.2 + 0.5}}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    const double want = numeric_polygon_disc(k.poly, c, r);
    expect_relative(polygon_disc_area(k.poly, c, r), want, 1e-6, "ccw", r);
    expect_relative(polygon_disc_area(reversed(k.poly), c, r), want, 1e-6, "cw", r);
  }
}

TEST(ConePolygonDisc, KnownAreas) {
  const double r = 1.5;
  EXPECT_NEAR(polygon_disc_area(regular(4, {0, 0}, r, 0.1), {0, 0}, r), 2 * r * r, 1e-12);
  const std::vector<dvec2> half{{0, -10}, {10, -10}, {10, 10}, {0, 10}};
  EXPECT_NEAR(polygon_disc_area(half, {0, 0}, r), 0.5 * kPi * r * r, 1e-12);
  const std::vector<dvec2> quarter{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_NEAR(polygon_disc_area(quarter, {0, 0}, r), 0.25 * kPi * r * r, 1e-12);
  EXPECT_NEAR(polygon_disc_area(reversed(quarter), {0, 0}, r), 0.25 * kPi * r * r, 1e-12);
  EXPECT_EQ(polygon_disc_area(quarter, {0, 0}, 0.0), 0.0);
  EXPECT_EQ(polygon_disc_area(std::vector<dvec2>{{0, 0}, {1, 1}}, {0, 0}, 1.0), 0.0);
}

TEST(ConePolygonDisc, MinLinearAndContainment) {
  const std::vector<dvec2> square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  EXPECT_TRUE(polygon_contains(square, {0.5, 0.5}));
  EXPECT_TRUE(polygon_contains(reversed(square), {0.5, 0.5}));
  EXPECT_FALSE(polygon_contains(square, {1.5, 0.5}));
  const auto lowest = [](const std::vector<dvec2>& poly, dvec2 c, double r, dvec2 g) {
    const auto p = polygon_disc_argmin_linear(poly, c, r, g);
    return p ? glm::dot(g, *p) : std::numeric_limits<double>::infinity();
  };
  // The disc's lowest point inside the polygon.
  EXPECT_NEAR(lowest(square, {0, 0}, 0.5, {0, 1}), -0.5, 1e-15);
  // A polygon inside the disc: its lowest vertex.
  EXPECT_NEAR(lowest(square, {0, 0}, 5.0, {1, 1}), -2.0, 1e-15);
  // Where an edge crosses the circle: the square's right half from x = 0.5 on; the disc of
  // radius 1 meets it lowest in y at (0.5, -sqrt(0.75)).
  const std::vector<dvec2> strip{{0.5, -2}, {2, -2}, {2, 2}, {0.5, 2}};
  EXPECT_NEAR(lowest(strip, {0, 0}, 1.0, {0, 1}), -std::sqrt(0.75), 1e-15);
  EXPECT_FALSE(polygon_disc_argmin_linear(strip, {-3, 0}, 1.0, {0, 1}));
  // A constant function over a polygon enclosing the disc: some point of it.
  EXPECT_TRUE(polygon_disc_argmin_linear(square, {0, 0}, 0.5, {0, 0}));
}

}  // namespace
}  // namespace cb
