// Packet leaves SIMD over the rays (packet_leaves=simd): when a packet reaches a leaf in SIMD
// blocks (leaf_triangles=simd, bvh/wide/leaf_blocks.hpp), each triangle of the leaf is tested
// against the packet's entering rays at once, W rays per lane group, by the first half of the
// watertight kernel (triangle_edges: sheared vertices, edge functions), and only the (ray,
// triangle) pairs it cannot reject run the kernel's scalar second half. Ray by ray
// (packet_leaves=rays) each ray runs the block pass over 4 triangles instead; here a ray's
// lane is the ray, the triangle is splatted.
//
// Exact for the same reasons as the block pass: lane r performs, for triangle j, the IEEE
// single operations of intersect_triangle up to u, v, w for ray r (separate mul and sub, no
// FMA), so its values are bit-identical to the kernel's, and it rejects exactly what the block
// pass rejects (ShearedEdges::misses: edge functions clearing the sign margin, of mixed signs
// or of the invisible side's sign, or of one sign with the plane before the ray's tmin by the
// kernel's t bound). The vertices are splatted in the ray's axis order (kx, ky, kz), so
// the rays of one pass must share it: the leaf's rays are split by their axis permutation
// (six of them), and each class with enough rays runs its own passes; the others, and leaves
// that are not in blocks, go ray by ray.
//
// Per ray nothing changes: its items are tested in leaf order, each with the ray's current
// best.t, by the same kernels (a survivor's second half from the pass's edge values, as the
// block pass does; a split polygon's triangle, a quad the pass keeps, or a polygon tested by
// id runs its whole test by reference, as the block loop does), so hits, ties and the first
// occluder are the ray-by-ray leaf's. Since a ray's tests do not depend on the other rays,
// interleaving rays per item does not change them. Counting is per ray as ray by ray: `leaf`
// once per ray entering; a rejected (ray, triangle) pair counted as the kernel counts a miss
// (prim_triangle, prim_polygon for a one-triangle polygon or a quad, both of whose lanes must
// be rejected); an occluded ray leaves the pass, so nothing after its occluder is counted,
// exactly where the ray-by-ray loop stops. Leaves with a sphere or a cone lane go ray by ray
// (has_spheres_or_cones: their passes are over the block's lanes), so `run` sees triangles,
// quads, split polygons' triangles and polygons tested by id only.
#pragma once

#include <bit>
#include <cstdint>

#include "accel/bvh/wide/leaf_blocks.hpp"
#include "accel/bvh/wide/leaf_triangles.hpp"
#include "core/prepared_ray.hpp"
#include "core/stats.hpp"

namespace cb {

// Tree: WideBvhStrategy<W, L> (a friend). K: rays per packet, a multiple of W.
template <int W, class L, int K>
struct PacketLeaves {
  using V = typename L::V;
  static constexpr int kGroups = K / W;
  static constexpr int kPermutations = 6;  // dominant axis kz, and whether kx, ky swap
  // A class with fewer rays than this goes ray by ray (each ray's block pass tests 4
  // triangles per operation; a lane group of fewer rays tests fewer pairs).
  static constexpr int kMinRays = 3;

  // Whether the leaf has a sphere or a cone lane: such leaves (the sphere and cone scenes'
  // many) go ray by ray as a whole, their sphere and cone passes being over a block's lanes.
  template <class Tree>
  static bool has_spheres_or_cones(const Tree& tree, uint32_t first, uint32_t count) {
    for (uint32_t p = first, end = first + count; p < end;) {
      const uint32_t lo = p % kLeafBlock, hi = std::min(kLeafBlock, lo + (end - p));
      const TriangleBlock& b = tree.blocks_[p / kLeafBlock];
      p += hi - lo;
      // The leaf's lanes only: a block may also hold a neighbouring leaf.
      if ((b.sphere_mask | b.cone_mask) & ((1u << hi) - 1) & ~((1u << lo) - 1)) return true;
    }
    return false;
  }

  // The packet's rays in structure-of-arrays form, in each ray's own axis order.
  struct Rays {
    alignas(64) float ox[K], oy[K], oz[K], sx[K], sy[K], sz[K], tmin[K];
    uint32_t class_rays[kPermutations] = {};  // the rays of each axis permutation
    int axes[kPermutations][3] = {};          // its kx, ky, kz

    void set(int i, const PreparedRay& r) {
      const float o[3] = {r.org.x, r.org.y, r.org.z};  // not glm's operator[]: a switch
      ox[i] = o[r.kx], oy[i] = o[r.ky], oz[i] = o[r.kz];
      sx[i] = r.sx, sy[i] = r.sy, sz[i] = r.sz, tmin[i] = r.tmin;
      const int c = r.kz * 2 + (r.kx == (r.kz + 1) % 3 ? 0 : 1);
      class_rays[c] |= 1u << i;
      axes[c][0] = r.kx, axes[c][1] = r.ky, axes[c][2] = r.kz;
    }
    void clear(int i) { ox[i] = oy[i] = oz[i] = sx[i] = sy[i] = sz[i] = tmin[i] = 0.0f; }
  };

  // The first half of the kernel for block lane `lane` and the rays of lane group `o`.
  struct GroupEdges : ShearedEdges<L> {
    [[gnu::always_inline]] GroupEdges(const TriangleBlock& b, uint32_t lane, const Rays& q,
                                      const int* k, int o)
        : ShearedEdges<L>(
              [&](int vertex, int j)
                  __attribute__((always_inline)) { return L::splat(b.v[vertex][k[j]][lane]); },
              L::load(q.ox + o), L::load(q.oy + o), L::load(q.oz + o), L::load(q.sx + o),
              L::load(q.sy + o)) {}

    // The rays of `group` whose kernel rejects lane `lane` (the block pass's test, per ray
    // instead of per triangle).
    [[gnu::always_inline]] uint32_t misses(const TriangleBlock& b, uint32_t lane, const Rays& q,
                                           int o, uint32_t group) const {
      const uint32_t neg_hidden = (b.front_only >> lane & 1) ? ~0u : 0u;
      const uint32_t pos_hidden = (b.back_only >> lane & 1) ? ~0u : 0u;
      return ShearedEdges<L>::misses(neg_hidden, pos_hidden, L::load(q.sz + o), L::load(q.tmin + o),
                                     group) &
             group;
    }

    void store(float (*f)[K], int o) const {
      const V* all[12] = {&this->ax, &this->ay, &this->bx, &this->by, &this->cx, &this->cy,
                          &this->az, &this->bz, &this->cz, &this->u,  &this->v,  &this->w};
      for (int j = 0; j < 12; ++j) L::store(f[j] + o, *all[j]);
    }
  };

  // The leaf [first, first + count) of the blocks for `rays`, all of axis permutation `perm`.
  // Returns the rays occluded (Any); `found` gets the rays whose best hit changed (closest).
  template <bool Any, class Tree, class PR, class Stats>
  static uint32_t run(const Tree& tree, uint32_t first, uint32_t count, uint32_t rays,
                      const Rays& q, int perm, const PR& pr, Hit* best, Stats& stats,
                      uint32_t& found) {
    const int* k = q.axes[perm];
    uint32_t alive = rays, occluded = 0;
    alignas(64) float edges[12][K];  // the pass's values, for the survivors' second halves
    const uint32_t end = first + count;
    for (uint32_t p = first; p < end && alive;) {
      const uint32_t lo = p % kLeafBlock, hi = std::min(kLeafBlock, lo + (end - p));
      const uint32_t base = p - lo;
      p += hi - lo;
      const TriangleBlock& block = tree.blocks_[base / kLeafBlock];
      const uint32_t valid = ((1u << hi) - 1) & ~((1u << lo) - 1);
      const uint32_t pass = block.pass_mask() & valid;
      const uint32_t polygons = block.polygon_mask | block.quad_mask;
      for (uint32_t items = valid & block.item_mask; items && alive; items &= items - 1) {
        const uint32_t lane = uint32_t(std::countr_zero(items));
        const uint32_t ref = tree.bvh_.prims[base + lane];
        const bool triangle = block.triangle_mask >> lane & 1;
        uint32_t survivors = alive;
        if (pass >> lane & 1) {
          const bool quad = block.quad_mask >> lane & 1;
          uint32_t rejected = 0;
          for (int g = 0; g < kGroups; ++g) {
            const int o = g * W;
            const uint32_t group = alive >> o & ((1u << W) - 1);
            if (group == 0) continue;
            const GroupEdges e(block, lane, q, k, o);
            uint32_t miss = e.misses(block, lane, q, o, group);
            // A quad is a miss when both its triangles are.
            if (quad && miss)
              miss &= GroupEdges(block, lane + 1, q, k, o).misses(block, lane + 1, q, o, miss);
            if (triangle && (group & ~miss)) e.store(edges, o);
            rejected |= miss << o;
          }
          if constexpr (Stats::counting) {
            const Counter c = polygons >> lane & 1 ? Counter::prim_polygon : Counter::prim_triangle;
            stats.add(c, uint32_t(std::popcount(rejected)));
          }
          survivors &= ~rejected;
        }
        for (; survivors; survivors &= survivors - 1) {
          const int i = std::countr_zero(survivors);
          bool hit;
          if (triangle) {
            const LeafTriangle l = block.lane(lane);
            const TriangleEdges te{edges[0][i], edges[1][i], edges[2][i],  edges[3][i],
                                   edges[4][i], edges[5][i], edges[6][i],  edges[7][i],
                                   edges[8][i], edges[9][i], edges[10][i], edges[11][i]};
            const LaneTriangle t{l.v0, l.v1, l.v2, l.side, l.is_polygon, te};
            if constexpr (Any) {
              hit = occludes_counted_triangle(t, pr[i], stats);
            } else {
              hit = intersect_leaf_triangle(t, ref, pr[i], best[i], stats);
            }
          } else {
            // A split polygon's triangle, a quad the pass could not reject, or a polygon
            // tested by id: the whole test, by reference.
            bool f = false;
            hit = tree.leaf_tests().template item<Any>(ref, pr[i], best[i], stats, f);
            if constexpr (!Any) hit = f;
          }
          if constexpr (Any) {
            if (hit) occluded |= 1u << i, alive &= ~(1u << i);
          } else {
            found |= uint32_t(hit) << i;
          }
        }
      }
    }
    return occluded;
  }
};

}  // namespace cb
