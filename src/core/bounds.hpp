// Axis-aligned boxes and bounding spheres, the two bounding volumes of the seed lecture.
#pragma once

#include <algorithm>

#include "core/math.hpp"

namespace cb {

struct Box3 {
  Vec3 lo{kInf};
  Vec3 hi{-kInf};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(Vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Box3& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  Vec3 extent() const { return hi - lo; }
  Vec3 center() const { return (lo + hi) * 0.5f; }
  float surface_area() const {
    if (empty()) return 0.0f;
    Vec3 e = extent();
    return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
  bool contains(Vec3 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

inline Box3 merge(Box3 a, const Box3& b) {
  a.extend(b);
  return a;
}

struct BSphere {
  Vec3 center{0.0f};
  float radius = -1.0f;  // negative: empty
};

}  // namespace cb
