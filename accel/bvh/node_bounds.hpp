// The two bounding volumes a binary BVH node can carry: its box (the classic slab test) or a
// sphere enclosing its children (cheaper to store, looser to fit — the seed's trade-off).
// Each policy tests node i and says which counter the test belongs to.
#pragma once

#include <cmath>
#include <vector>

#include "accel/bvh/flat_bvh.hpp"
#include "accel/bvh/leaf_items.hpp"
#include "accel/common/cone_walk.hpp"
#include "core/ray_box.hpp"

namespace cb {

struct BoxBounds {
  static constexpr Counter counter = Counter::bound_box;

  bool test(const FlatBvh& bvh, uint32_t i, const PreparedRay& r, float tmax,
            float& tnear) const {
    return slab_test(bvh.nodes[i].box, r, tmax, tnear);
  }
  bool cone_test(const FlatBvh& bvh, uint32_t i, const PreparedCone& cone) const {
    return cone.overlaps(bvh.nodes[i].box);
  }
};

struct SphereBounds {
  static constexpr Counter counter = Counter::bound_sphere;
  std::vector<BSphere> spheres;  // one per flat node

  // Conservative: the radius is padded by a bound on this test's rounding, which grows with
  // the distance from the ray origin to the centre (|f|, here its cheaper 1-norm).
  bool test(const FlatBvh&, uint32_t i, const PreparedRay& r, float tmax, float& tnear) const {
    const BSphere& s = spheres[i];
    const Vec3 f = r.org - s.center;
    const float a = glm::dot(r.dir, r.dir);
    const float b = -glm::dot(f, r.dir);
    const Vec3 l = f + (b / a) * r.dir;
    const Vec3 af = glm::abs(f);
    const float radius = s.radius + 16.0f * gamma_bound(1) * (af.x + af.y + af.z + s.radius);
    const float disc = radius * radius - glm::dot(l, l);
    if (disc < 0.0f) return false;
    // A sphere of radius beyond ~1e19 overflows radius² and |l|² to inf, and inf − inf is NaN:
    // undecidable in float, so the test passes from tmin on (found by fuzz_nff on a mesh with a
    // vertex at 6.7e33, whose root sphere was culled).
    if (std::isnan(disc)) {
      tnear = r.tmin;
      return true;
    }
    const float root = std::sqrt(a * disc);
    const float t0 = (b - root) / a, t1 = (b + root) / a;
    tnear = t0 > r.tmin ? t0 : r.tmin;
    return t0 <= tmax && t1 >= r.tmin;
  }
  // The sphere encloses the node's items (node_spheres), so passing it is conservative.
  bool cone_test(const FlatBvh&, uint32_t i, const PreparedCone& cone) const {
    return cone.overlaps_sphere(spheres[i].center, spheres[i].radius);
  }
};

// Spheres for every node of `bvh`: a leaf's sphere encloses its items' spheres (primitives, or
// triangles of split polygons), an interior node's sphere encloses its two children's spheres.
std::vector<BSphere> node_spheres(const FlatBvh& bvh, const PrimitiveSet& prims,
                                  const LeafItems& items);

}  // namespace cb
