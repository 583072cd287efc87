// `octree` against brute force over split × traversal × leaf_size × max_depth, assignment and
// mailbox settings, on random scenes and rays.
#include <gtest/gtest.h>

#include "parity.hpp"

namespace cb::test {
namespace {

// leaf_size 1 cannot separate intersecting primitives, so it meets max_depth along every
// intersection curve: it is paired with moderate depths to keep the test fast.
void sweep(const char* traversal) {
  const Scene s = random_scene(21, 300);
  const auto rays = random_rays(s, 22, 1500);
  const std::pair<int, int> size_depth[] = {{1, 0}, {1, 3}, {1, 6}, {8, 3}, {8, 12}, {30, 12}};
  for (const char* split : {"midpoint", "cost"})
    for (auto [leaf_size, max_depth] : size_depth)
      CB_EXPECT_PARITY(s, rays, "octree",
                       (nlohmann::json{{"split", split},
                                       {"traversal", traversal},
                                       {"leaf_size", leaf_size},
                                       {"max_depth", max_depth}}));
}

TEST(OctreeParity, ParametricSplitLeafSizeDepth) { sweep("parametric"); }
TEST(OctreeParity, PointSplitLeafSizeDepth) { sweep("point"); }

TEST(OctreeParity, AssignmentAndMailbox) {
  const Scene s = random_scene(23, 400);
  const auto rays = random_rays(s, 24, 2000);
  for (const char* assign : {"exact", "bbox"})
    for (bool mailbox : {false, true})
      for (const char* traversal : {"parametric", "point"})
        CB_EXPECT_PARITY(s, rays, "octree",
                         (nlohmann::json{{"assign", assign},
                                         {"mailbox", mailbox},
                                         {"traversal", traversal},
                                         {"leaf_size", 2}}));
}

}  // namespace
}  // namespace cb::test
