// The BVH strategies on the pathological scene of issue 9 (10^6 spheres overlapping in one
// spot): every builder must finish with a bounded depth, since top-down splits of coincident
// centroids and LBVH's equal Morton codes are where an unbounded recursion would hide.
#include <gtest/gtest.h>

#include <cmath>

#include "one_spot.hpp"
#include "registry.hpp"

namespace cb {
namespace {

TEST(Bvh, OverlappingSpheresInOneSpotGiveABoundedDepth) {
  const PrimitiveSet& prims = test::one_spot_spheres();
  for (const char* builder : {"sah-binned", "lbvh"}) {
    const auto s = make_strategy("bvh", {{"builder", builder}}, prims);
    const auto info = s->info();
    // log2(10^6 / leaf_size 4) is about 18: allow slack for uneven splits, but not a list.
    EXPECT_LE(info["depth"].get<int>(), 64) << builder;
    Ray r;
    r.org = Vec3(0, 0, -5);
    Hit h;
    EXPECT_TRUE(s->intersect(r, h)) << builder;
  }
}

}  // namespace
}  // namespace cb
