// `octree` against brute force over split × traversal × leaf_size × max_depth, assignment and
// mailbox settings, on random scenes and rays.
#include <gtest/gtest.h>

#include "accel/octree/octree.hpp"
#include "parity.hpp"
#include "scene/primitive_set.hpp"
#include "spatial_cases.hpp"
#include "spd_parity.hpp"
#include "test_support.hpp"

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
TEST(OctreeParity, NeighbourSplitLeafSizeDepth) { sweep("neighbour"); }

TEST(OctreeParity, AssignmentAndMailbox) {
  const Scene s = random_scene(23, 400);
  const auto rays = random_rays(s, 24, 1200);
  for (const char* assign : {"exact", "bbox"})
    for (bool mailbox : {false, true})
      for (const char* traversal : {"parametric", "point", "neighbour"})
        CB_EXPECT_PARITY(s, rays, "octree",
                         (nlohmann::json{{"assign", assign},
                                         {"mailbox", mailbox},
                                         {"traversal", traversal},
                                         {"leaf_size", 2}}));
}

// Rays on the octree's own split planes (origins on them, lying in them, through the points
// where three meet), parallel to them and from outside.
TEST(OctreeParity, RaysOnSplitPlanes) {
  const Scene s = random_scene(25, 300);
  const PrimitiveSet prims(s);
  for (const char* split : {"midpoint", "cost"})
    for (const char* traversal : {"parametric", "point", "neighbour"}) {
      const nlohmann::json params = {{"split", split}, {"traversal", traversal}, {"leaf_size", 4}};
      const Octree o(prims, Params("octree", octree_entry().params, params));
      std::array<std::vector<float>, 3> planes;
      for (const OctNode& n : o.nodes())
        if (!(n.child & kOctLeaf))
          for (int a = 0; a < 3; ++a) planes[a].push_back(n.split[a]);
      const Box3 box = s.bounds();
      CB_EXPECT_PARITY(s, plane_rays(planes, box, box.extent() / 16.0f, 26, 3000), "octree",
                       params);
    }
}

TEST(OctreeParity, PrimitivesSpanningManyCellsAndGrazingRays) {
  const Scene s = spanning_scene(27);
  auto rays = grazing_rays(28, 1500);
  const auto more = random_rays(s, 29, 1500);
  rays.insert(rays.end(), more.begin(), more.end());
  for (const char* traversal : {"parametric", "point", "neighbour"})
    for (bool mailbox : {false, true})
      CB_EXPECT_PARITY(s, rays, "octree",
                       (nlohmann::json{{"traversal", traversal}, {"mailbox", mailbox},
                                       {"leaf_size", 2}}));
}

// Primitives one ulp beyond the root's split plane (see spatial_cases.hpp).
TEST(OctreeParity, PrimitivesJustBeyondASplitPlane) {
  Scene s = random_scene(43, 40);
  const PrimitiveSet before(s);
  const Octree o(before, Params("octree", octree_entry().params, nullptr));
  const float plane = o.nodes()[0].split.x;  // the midpoint does not move as triangles are added
  const Box3 box = before.scene_bounds();
  const std::size_t first = s.triangles.size();
  add_near_plane_pairs(s, plane, Box3{box.lo + box.extent() * 0.2f, box.hi - box.extent() * 0.2f},
                       48);
  ASSERT_EQ(s.bounds().lo, box.lo);
  ASSERT_EQ(s.bounds().hi, box.hi);
  const auto rays = near_plane_rays(s, first, 48, 44, 6000);
  for (const char* traversal : {"parametric", "point", "neighbour"})
    CB_EXPECT_PARITY(s, rays, "octree", (nlohmann::json{{"traversal", traversal}}));
}

TEST(OctreeParity, SpdScenes) {
  CB_REQUIRE_SPD(spd);
  expect_spd_parity(spd, "octree", {nlohmann::json::object(), {{"traversal", "point"}, {"split", "cost"}}, {{"traversal", "neighbour"}, {"split", "midpoint"}}, {{"split", "cost"}, {"mailbox", true}}}, false);
}

TEST(OctreeParity, SpdScenesAtStandardSize) {
  CB_REQUIRE_SPD(spd);
  expect_spd_parity(spd, "octree", {nlohmann::json::object(), {{"traversal", "point"}}, {{"traversal", "neighbour"}}}, true);
}

}  // namespace
}  // namespace cb::test
