// Quality metrics of a built hierarchy (Aila, Karras & Laine, "On quality metrics of bounding
// volume hierarchies", HPG 2013): the SAH cost, the end-point overlap and the leaves.
//
// The end-point overlap (EPO) of node n is the surface area of the primitives outside n's
// subtree that lies inside n's box: where rays end on such a primitive, they have to visit n
// although nothing in it can be their hit. The tree's EPO weights each node's by its cost (the
// SAH's traversal cost for an interior node, intersection cost times its count for a leaf) and
// divides the sum by the area of all primitives, so it is in the SAH's units. It is computed
// on the binary tree every builder makes (the one the SAH cost is computed on; the 4- and
// 8-wide trees are collapsed from it), over its boxes: for bvh-sphere too, whose nodes are
// then bounded by spheres, so there it measures the tree's partition, not its bounds.
#pragma once

#include <cstdint>

#include "accel/bvh/build/build_tree.hpp"

namespace cb {

struct TreeQuality {
  double sah = 0.0;
  double epo = 0.0;
  uint64_t leaves = 0;
  double mean_leaf_size = 0.0;  // references per leaf
};

TreeQuality tree_quality(const PrimitiveSet& prims, const BuildTree& tree, float traversal_cost,
                         float intersection_cost);

}  // namespace cb
