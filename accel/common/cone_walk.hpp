// What every strategy's cone walk shares (scene/cone_query.hpp): the checked cone with its
// range cut to the scene, the conservative tests of a box or a sphere against it, and the end
// of every query — duplicates dropped, each candidate's exact fragment, depth order.
//
// A strategy walks its structure, testing node boxes (or spheres, or cells) with `overlaps`,
// and hands every primitive of every leaf or cell it enters to the candidate list. The tests
// only cull: a box the cone meets never fails them (they are padded against rounding), so every
// primitive the cone meets is a candidate wherever its surface meets the cone, and the answer
// is brute force's. They may pass a box the cone misses (they bound the cone's solid by its
// bounding box, its axial range and the box's bounding sphere, not exactly).
#pragma once

#include <cstdint>
#include <vector>

#include "core/bounds.hpp"
#include "core/stats.hpp"
#include "scene/cone_query.hpp"

namespace cb {

class PrimitiveSet;

class PreparedCone {
 public:
  // Checks the query (checked_cone throws UsageError) and cuts its range to the part that
  // can reach `scene`'s box.
  PreparedCone(const ConeQuery& query, const Box3& scene);

  const ConeQuery& query() const { return query_; }
  bool empty() const { return empty_; }  // the range misses the scene's box
  const Box3& bounds() const { return box_; }  // the solid's box on the cut range
  // The box of the solid's part at axial distances in [t0, t1] (within the cut range; empty
  // when they miss it), padded outward like bounds().
  Box3 bounds_between(double t0, double t1) const;
  // The solid's largest radius on the cut range.
  double max_radius() const { return query_.cone.radius_at(query_.tmax); }

  bool overlaps(const Box3& box) const;
  bool overlaps_sphere(const Vec3& centre, float radius) const;

 private:
  ConeQuery query_;  // the checked query, its tmax cut to the scene
  Box3 box_;
  bool empty_ = false;
};

// The query's answer from its candidates (ids, with repeats, in any order): each distinct id
// tested once for its exact fragment (counted as prim_* and, when it meets the cone, hit_*; a
// repeat as mailbox_skip), nearest first (nearer_fragment). `counters` may be null.
void finish_cone(const PrimitiveSet& prims, const PreparedCone& cone,
                 std::vector<uint32_t>& candidates, std::vector<ConeFragment>& out,
                 Counters* counters);

}  // namespace cb
