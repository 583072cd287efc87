#include "radiosity/patch.hpp"

#include <algorithm>
#include <cmath>

namespace cb {
namespace {

float lerp(float a, float b, float t) { return a + (b - a) * t; }

Vec3 azimuth(const Patch& p, float phi) { return std::cos(phi) * p.x + std::sin(phi) * p.y; }

// The height fraction in [u0, u1] below which a share t of the cone cell's area lies: the area
// element grows with the radius r(h) = r0 + k·h, so h solves r0·h + k·h²/2 = C, taken in the
// form that stays exact as k goes to 0.
float cone_height(const Patch& p, float t) {
  const double r0 = p.r0, k = double(p.r1) - double(p.r0);
  const auto cdf = [&](double h) { return r0 * h + 0.5 * k * h * h; };
  const double c = cdf(p.u0) + t * (cdf(p.u1) - cdf(p.u0));
  const double root = std::sqrt(std::max(0.0, r0 * r0 + 2.0 * k * c));
  const double h = r0 + root > 0.0 ? 2.0 * c / (r0 + root) : p.u0;
  return float(std::clamp(h, double(p.u0), double(p.u1)));
}

}  // namespace

PatchPoint Patch::at(Vec2 u) const {
  PatchPoint out;
  switch (shape) {
    case PatchShape::triangle: {
      const float s = std::sqrt(u.x);
      const float b1 = s * (1.0f - u.y), b2 = s * u.y, b0 = 1.0f - b1 - b2;
      out.p = b0 * a + b1 * b + b2 * c;
      out.err = Vec3(gamma_bound(7) * (max_component(glm::abs(a)) + max_component(glm::abs(b)) +
                                       max_component(glm::abs(c))));
      out.n = normal;
      return out;
    }
    case PatchShape::parallelogram:
      out.p = a + u.x * b + u.y * c;
      out.err = Vec3(gamma_bound(5) * (max_component(glm::abs(a)) + max_component(glm::abs(b)) +
                                       max_component(glm::abs(c))));
      out.n = normal;
      return out;
    case PatchShape::sphere_cell: {
      const float z = std::clamp(lerp(u0, u1, u.x), -1.0f, 1.0f);
      const float phi = lerp(v0, v1, u.y), rxy = std::sqrt(std::max(0.0f, 1.0f - z * z));
      const Vec3 dir(rxy * std::cos(phi), rxy * std::sin(phi), z);
      const Vec3 q = r0 * dir;
      out.p = a + q;
      out.err = gamma_bound(5) * (glm::abs(q) + glm::abs(out.p));
      out.n = sign * dir;
      return out;
    }
    case PatchShape::cone_cell: {
      const float h = cone_height(*this, u.x), phi = lerp(v0, v1, u.y);
      const Vec3 axis = b - a;
      const float height = glm::length(axis), k = r1 - r0;
      const Vec3 e = azimuth(*this, phi);
      out.p = a + h * axis + (r0 + k * h) * e;
      out.err = Vec3(gamma_bound(7) * (max_component(glm::abs(out.p)) +
                                       max_component(glm::abs(a)) + height + r0 + r1));
      out.n = sign * glm::normalize(height * e - k * (axis / height));
      return out;
    }
    case PatchShape::disk_cell: {
      const float r = std::sqrt(lerp(u0 * u0, u1 * u1, u.x)), phi = lerp(v0, v1, u.y);
      out.p = a + r * azimuth(*this, phi);
      out.err = Vec3(gamma_bound(5) * (max_component(glm::abs(a)) + r));
      out.n = normal;
      return out;
    }
  }
  return out;
}

void finish_patch(Patch& p) {
  switch (p.shape) {
    case PatchShape::triangle: {
      const Vec3 n = glm::cross(p.b - p.a, p.c - p.a);
      p.area = 0.5f * glm::length(n);
      p.normal = p.sign * glm::normalize(n);
      p.centre = (p.a + p.b + p.c) / 3.0f;
      return;
    }
    case PatchShape::parallelogram: {
      const Vec3 n = glm::cross(p.b, p.c);
      p.area = glm::length(n);
      p.normal = p.sign * glm::normalize(n);
      p.centre = p.a + 0.5f * (p.b + p.c);
      return;
    }
    case PatchShape::sphere_cell:
      p.area = p.r0 * p.r0 * (p.u1 - p.u0) * (p.v1 - p.v0);
      break;
    case PatchShape::cone_cell: {
      const float height = glm::length(p.b - p.a), k = p.r1 - p.r0;
      const float slant = std::sqrt(height * height + k * k);
      const float radial = p.r0 * (p.u1 - p.u0) + 0.5f * k * (p.u1 * p.u1 - p.u0 * p.u0);
      p.area = slant * radial * (p.v1 - p.v0);
      break;
    }
    case PatchShape::disk_cell:
      p.area = 0.5f * (p.u1 * p.u1 - p.u0 * p.u0) * (p.v1 - p.v0);
      break;
  }
  // Curved cells and disk sectors: the point and normal at the cell's parameter midpoint (the
  // disk's normal is its own, set by the mesher in b).
  if (p.shape == PatchShape::disk_cell) p.normal = glm::normalize(p.b);
  const PatchPoint mid = p.at(Vec2(0.5f));
  p.centre = mid.p;
  p.normal = mid.n;
}

}  // namespace cb
