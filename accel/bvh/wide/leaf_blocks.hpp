// leaf_triangles=simd: a leaf's triangles (and spheres, below) in structure-of-arrays blocks of
// 4, so that one SIMD pass computes the first half of the watertight kernel (triangle_edges in
// scene/ray_triangle.hpp: sheared vertices and edge functions) for 4 triangles at once, and only
// the triangles it cannot reject go on to the kernel's scalar second half.
//
// Exact by construction: the pass performs, per lane, the very IEEE single operations of
// intersect_triangle up to u, v, w (separate mul and sub, no FMA; the build has
// -ffp-contract=off), so its values are bit-identical to the kernel's. It rejects a lane only
// where u, v, w each clear the triangle's sign margin (so the kernel keeps their float values,
// recomputing none in double) and the kernel rejects it by them alone:
//  * mixed signs: the kernel's first test;
//  * all negative on a front-only triangle, all positive on a back-only one: det = u + v + w
//    then has their sign or overflows (a sum of same-signed nonzero floats is never 0 or NaN),
//    and the kernel rejects a non-finite det or, after that, the invisible side;
//  * all of one sign, with the plane before tmin by the kernel's own t bound (t + delta_t <
//    tmin, computed with the kernel's operations, detail::kernel_t), where lanes remain after
//    the two tests above: the triangle a secondary ray leaves, just behind its origin.
// None of this depends on best.t (tmin is the ray's own), so a rejected triangle is a miss
// whatever best.t is by then, and it is counted as the kernel counts a miss (prim_triangle only).
// Every other lane — a possible hit, an exact zero, a NaN — runs the kernel's second half on the
// pass's (bit-identical) first half, which is the whole kernel's computation, in leaf order, with
// the current best.t: the ties, the shrinking interval and the first occluder of the scalar leaf
// loop are unchanged, and so is every count. The same holds on every lane set (LeafLanes),
// since each performs the same IEEE operations.
//
// Spheres share the blocks (a lane holds a triangle or a sphere; bvh/wide/leaf_spheres.hpp):
// their pass is intersect_sphere's first half (sphere_disc in scene/ray_sphere.hpp) with the
// same IEEE operations in glm::dot's order, up to the discriminant, and it rejects a lane only
// where !(disc >= 0), the kernel's first test. disc depends on the ray and the sphere alone (not
// on the interval or the side), so a rejected sphere is a miss whatever best.t is by then; it
// is counted as the kernel counts a miss (prim_sphere only). Every other sphere lane runs the
// kernel's second half on the pass's values, in leaf order, as above; a leaf's lone sphere in
// a block skips the pass (it would cost as much as the scalar first half) and runs the whole
// kernel from the block. The ray's a = dot(dir, dir) is computed once per ray (LeafRay): the
// same operations on the same ray, the same value.
// Cones share them too (a lane holds the cone's ConeFrame; bvh/wide/leaf_cones.hpp): their pass
// is intersect_cone's first half (cone_quadratic in scene/ray_cone.hpp) in double, 4 lanes at
// once, with the kernel's IEEE operations in its order, and it rejects a lane only where the
// kernel's second half returns false before any root (negative discriminant; |A| < 1e-30 with
// B = 0), for any interval and side; a rejected cone is counted as a miss (prim_cone only), the
// others run the second half on the pass's values, in leaf order. Like the sphere pass it runs
// only on two or more cones; a lone cone in a block runs the whole kernel from its lane.
// Polygons of more than two triangles keep their slots as ids, tested by id.
//
// A split polygon's triangle (LeafItems, polygons=large|triangles: the gear faces) is in a lane
// too, for the pass only: its test (intersect_polygon_triangle, occludes_counted_triangle) is
// the same kernel, counted prim_triangle, so a certain miss is counted as that; a lane the pass
// cannot reject runs the whole test by reference, with its polygon-boundary rule.
//
// A polygon of two triangles (a quad: the gear teeth's sides) takes two neighbouring lanes of
// one block, its triangles in triangulation order. PrimitiveSet::test_polygon tests exactly
// those two triangles with the same kernel, so when the pass rejects both the polygon is a
// miss, counted as one prim_polygon; otherwise the polygon is tested whole by id (its tie rule
// and counters unchanged). Its second lane is not an item of its own: `item_mask` has the
// lanes where a leaf item starts.
//
// Only leaves worth it go into blocks (worth_blocks, below: two or more items for a pass);
// the others stay with the scalar leaf loop of leaf_triangles=inline.
//
// Leaves are packed into the blocks in tree order: the strategy lays its leaf references out
// again (bvh_.prims and the nodes' leaf offsets renumbered) so that a leaf of up to 4 lanes
// never straddles two blocks (it moves on to the next block when the current one has too few
// lanes left) and a larger one starts on a block; within a leaf a quad that would straddle two
// blocks is moved on by one padding lane. A node's leaf count becomes its number of lanes
// (only the blocks' traversal reads it); the slot index is block * 4 + lane, so no index table
// is needed, and the padding stays small.
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "accel/bvh/leaf_items.hpp"
#include "accel/bvh/wide/wide_bvh.hpp"
#include "accel/bvh/wide/lanes.hpp"
#include "accel/bvh/wide/leaf_triangles.hpp"
#include "core/huge_pages.hpp"
#include "core/stats.hpp"
#include "scene/primitive_set.hpp"
#include "scene/ray_cone.hpp"
#include "scene/ray_triangle.hpp"

namespace cb {

inline constexpr uint32_t kLeafBlock = 4;

// Named for its first tenant; a lane holds a triangle, a sphere (centre, radius, side) or a cone
// (its ConeFrame: base, axis, height, base radius, slope, side).
struct alignas(16) TriangleBlock {
  // [vertex][axis][lane]; a sphere: v[0] its centre, v[1][0] radius; a cone: v[0] its base,
  // v[1] its axis, v[2] its height, base radius and slope
  float v[3][3][kLeafBlock];
  Side side[kLeafBlock];
  uint8_t triangle_mask;  // lanes holding a copied triangle (LeafTriangle::is_triangle)
  uint8_t polygon_mask;   // ... of which a one-triangle polygon (LeafTriangle::is_polygon)
  uint8_t split_mask;     // lanes holding a split polygon's triangle: for the pass only
  uint8_t quad_mask;      // first lanes of a two-triangle polygon (the next lane: its second)
  uint8_t item_mask;      // lanes where a leaf item starts: not padding, not a quad's second
  uint8_t front_only;     // lanes whose triangle is visible from the front only
  uint8_t back_only;
  uint8_t sphere_mask;  // lanes holding a sphere
  uint8_t cone_mask;    // lanes holding a cone

  void set_sphere_lane(uint32_t i, const PrimitiveSet::SphereData& s) {
    for (int a = 0; a < 3; ++a) v[0][a][i] = s.center[a];
    v[1][0][i] = s.radius;
    side[i] = s.side;
    sphere_mask |= uint8_t(1u << i);
  }
  Vec3 sphere_center(uint32_t i) const { return Vec3(v[0][0][i], v[0][1][i], v[0][2][i]); }
  float sphere_radius(uint32_t i) const { return v[1][0][i]; }

  void set_cone_lane(uint32_t i, const ConeFrame& f) {
    for (int a = 0; a < 3; ++a) v[0][a][i] = f.base[a], v[1][a][i] = f.axis[a];
    v[2][0][i] = f.height, v[2][1][i] = f.base_radius, v[2][2][i] = f.slope;
    side[i] = f.side;
    cone_mask |= uint8_t(1u << i);
  }
  ConeFrame cone_frame(uint32_t i) const {
    ConeFrame f;
    f.base = Vec3(v[0][0][i], v[0][1][i], v[0][2][i]);
    f.axis = Vec3(v[1][0][i], v[1][1][i], v[1][2][i]);
    f.height = v[2][0][i], f.base_radius = v[2][1][i], f.slope = v[2][2][i];
    f.side = side[i];
    return f;
  }

  void set_lane(uint32_t i, const LeafTriangle& t) {
    set_vertices(i, t);
    const uint8_t bit = uint8_t(1u << i);
    if (t.is_triangle) triangle_mask |= bit;
    if (t.is_polygon) polygon_mask |= bit;
  }
  void set_split_lane(uint32_t i, const PolygonTriangle& t) {
    set_vertices(i, t);
    split_mask |= uint8_t(1u << i);
  }
  void set_quad_lanes(uint32_t i, std::span<const PrimitiveSet::TriangleData> quad) {
    set_vertices(i, quad[0]);
    set_vertices(i + 1, quad[1]);
    quad_mask |= uint8_t(1u << i);
  }
  // The lanes of the pass: every lane holding a triangle.
  uint32_t pass_mask() const {
    return uint32_t(triangle_mask | split_mask | quad_mask) | uint32_t(quad_mask) << 1;
  }

  template <class Triangle>
  void set_vertices(uint32_t i, const Triangle& t) {
    const Vec3* vs[3] = {&t.v0, &t.v1, &t.v2};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) v[k][a][i] = (*vs[k])[a];
    side[i] = t.side;
    const uint8_t bit = uint8_t(1u << i);
    if (t.side == Side::front) front_only |= bit;
    if (t.side == Side::back) back_only |= bit;
  }

  LeafTriangle lane(uint32_t i) const {
    LeafTriangle t;
    t.v0 = Vec3(v[0][0][i], v[0][1][i], v[0][2][i]);
    t.v1 = Vec3(v[1][0][i], v[1][1][i], v[1][2][i]);
    t.v2 = Vec3(v[2][0][i], v[2][1][i], v[2][2][i]);
    t.side = side[i];
    t.is_triangle = true;
    t.is_polygon = polygon_mask >> i & 1;
    return t;
  }
};
// As many bytes per slot as a LeafTriangle (the layout info reports one figure for both); the
// sphere and cone masks fit in the padding that alignment already added.
static_assert(sizeof(TriangleBlock) == kLeafBlock * sizeof(LeafTriangle));

// The 4-lane set of the leaf pass for a node-test lane set L: scalar with scalar nodes (so the
// tests compare the SIMD pass with a plain loop), otherwise the best 4-lane set of the build.
template <int W, class L>
using LeafLanes =
    std::conditional_t<std::is_same_v<L, ScalarLanes<W>>, ScalarLanes<4>, DefaultLanes<4>>;

// A plain cone leaf reference.
inline bool is_cone_ref(const PrimitiveSet& prims, uint32_t ref) {
  return !LeafItems::is_triangle_of(ref) && prims.type(ref) == PrimType::cone;
}

// Whether leaf item `id` is a polygon of two triangles, which takes two lanes of a block.
inline bool is_block_quad(const PrimitiveSet& prims, uint32_t id) {
  return !LeafItems::is_triangle_of(id) && prims.type(id) == PrimType::polygon &&
         prims.polygon_triangles(id).size() == 2;
}

// A leaf's lanes: the item slots of its references, two for a quad.
inline std::size_t leaf_lanes(const PrimitiveSet& prims, std::span<const uint32_t> refs) {
  std::size_t lanes = 0;
  for (const uint32_t id : refs) lanes += is_block_quad(prims, id) ? 2 : 1;
  return lanes;
}

// Whether a leaf is worth its blocks: a pass that can reject two or more of its items at once
// (triangles and quads, spheres, or cones). A leaf with less — one triangle, a lone quad, a
// lone sphere or cone, a sphere beside a cone: the many one- and two-item leaves of the sphere
// and cone scenes (measured: putting lone cones or sphere-and-cone pairs into blocks, so that
// the cone is tested from its lane, is no faster), and
// their ground quad, which most eye rays hit, so that the pass rarely spares its whole test —
// would pay the blocks' bookkeeping (masks, lane stores, padding) for no rejection the scalar
// test does not make as cheaply, so it is left to the scalar leaf loop over the copy: the same
// kernels, the same counts.
inline bool worth_blocks(const PrimitiveSet& prims, std::span<const uint32_t> refs) {
  std::size_t triangles = 0, spheres = 0, cones = 0;
  for (const uint32_t id : refs) {
    if (LeafItems::is_triangle_of(id) || copyable_triangle(prims, id) || is_block_quad(prims, id))
      ++triangles;
    else if (is_sphere_ref(prims, id))
      ++spheres;
    else if (is_cone_ref(prims, id))
      ++cones;
  }
  return triangles >= 2 || spheres >= 2 || cones >= 2;
}

// A tree's leaves laid out for SIMD leaf tests: refs[0, block_slots) are the leaves worth
// blocks, in `blocks` (slot = block * 4 + lane); refs[block_slots, end) are the others, tested
// by the scalar leaf loop from `scalar` (their triangle copies, parallel to that range). A leaf
// is one or the other by where it starts.
struct LeafBlocks {
  std::vector<TriangleBlock> blocks;
  uint32_t block_slots = 0;
  std::vector<LeafTriangle> scalar;
  std::size_t block_leaves = 0, scalar_leaves = 0, block_cones = 0;  // for the layout info
};

// One leaf of a tree: where its first reference and its count are kept.
struct LeafRange {
  uint32_t* first;
  uint32_t* count;
};

// Renumbers the leaves (`refs`, and each leaf's first and count) so that they are laid out as
// above — leaves in blocks packed as the header says, leaf counts in lanes (padding lanes and a
// quad's second lane hold 0 or the quad's id and are never visited as items); the other leaves
// after them, unpadded, counts in references — and returns the blocks and the copies. Leaves go
// into blocks in the order given.
LeafBlocks block_leaves(const PrimitiveSet& prims, const LeafItems& items,
                        std::vector<uint32_t>& refs, std::span<const LeafRange> leaves);

// ... for a WideBvh, its leaves in node order.
template <int W>
LeafBlocks block_leaves(const PrimitiveSet& prims, const LeafItems& items, WideBvh<W>& bvh) {
  std::vector<LeafRange> leaves;
  if (bvh.root_is_leaf) {
    leaves.push_back({&bvh.root_first, &bvh.root_count});
  } else {
    for (WideNode<W>& n : bvh.nodes)
      for (int i = 0; i < W; ++i)
        if (n.count[i] > 0) leaves.push_back({&n.child[i], &n.count[i]});
  }
  return block_leaves(prims, items, bvh.prims, leaves);
}

// Whether reference `p` of a laid-out leaf is one of its items (not padding, not a quad's
// second lane).
inline bool is_leaf_item(const std::vector<TriangleBlock>& blocks, uint32_t block_slots,
                         uint32_t p) {
  return p >= block_slots || (blocks[p / kLeafBlock].item_mask >> (p % kLeafBlock) & 1u);
}

// The ray's constants of the pass, splatted once per ray rather than once per leaf (for the
// triangles; the sphere pass broadcasts org and dir from the ray as it needs them, so that
// these few stay cheap to keep), and intersect_sphere's a = dot(dir, dir): the same
// operations on the same ray, the same value every time.
template <class V4>
struct LeafRay {
  typename V4::V ox, oy, oz, sx, sy;
  float a;
  // Bytes, so that they are copied from the PreparedRay one by one: as two adjacent ints GCC
  // copies kx and ky with one 8-byte load, which spans the two 4-byte stores PreparedRay has
  // just made and so cannot be forwarded from them (a stall per ray).
  uint8_t kx, ky, kz;
  // The origin indexed through a plain array (glm's operator[] is a switch, compiled to
  // branches that incoherent rays mispredict).
  explicit LeafRay(const PreparedRay& r) : LeafRay(r, {r.org.x, r.org.y, r.org.z}) {}

 private:
  struct Origin {
    float f[3];
  };
  LeafRay(const PreparedRay& r, Origin o)
      : ox(V4::splat(o.f[r.kx])),
        oy(V4::splat(o.f[r.ky])),
        oz(V4::splat(o.f[r.kz])),
        sx(V4::splat(r.sx)),
        sy(V4::splat(r.sy)),
        a(glm::dot(r.dir, r.dir)),
        kx(r.kx),
        ky(r.ky),
        kz(r.kz) {}
};

// The kernel's first half (triangle_edges in scene/ray_triangle.hpp) on SIMD lanes, whatever a
// lane is: one of a block's triangles against one ray (BlockEdges, below), or one triangle
// against one of a packet's rays (PacketLeaves::GroupEdges). vertex(k, j) gives vertex k's
// coordinate on the ray's j-th axis (kx, ky, kz) per lane; o* and s* are the rays' origin on
// those axes and shear, per lane. The operations are the kernel's, in its order, either way.
template <class Ops>
struct ShearedEdges {
  using V = typename Ops::V;
  V ax, ay, bx, by, cx, cy, az, bz, cz, u, v, w;

  template <class Vertex>
  [[gnu::always_inline]] ShearedEdges(Vertex vertex, V ox, V oy, V oz, V sx, V sy) {
    // Inlined by force: left to itself GCC makes this an out-of-line call per vertex, its
    // vectors passed through memory.
    auto sheared = [&](int k, V& x, V& y, V& z) __attribute__((always_inline)) {
      const V dx = Ops::sub(vertex(k, 0), ox);
      const V dy = Ops::sub(vertex(k, 1), oy);
      z = Ops::sub(vertex(k, 2), oz);
      x = Ops::sub(dx, Ops::mul(sx, z));  // a[kx] - sx * a[kz]: the kernel's product commuted
      y = Ops::sub(dy, Ops::mul(sy, z));
    };
    sheared(0, ax, ay, az);
    sheared(1, bx, by, bz);
    sheared(2, cx, cy, cz);
    u = Ops::sub(Ops::mul(cx, by), Ops::mul(cy, bx));
    v = Ops::sub(Ops::mul(ax, cy), Ops::mul(ay, cx));
    w = Ops::sub(Ops::mul(bx, ay), Ops::mul(by, ax));
  }

  // The lanes that intersect_triangle rejects by their edge functions alone: of mixed signs,
  // or all of a sign the lane's triangle hides (neg_hidden: front-only triangles, pos_hidden:
  // back-only ones, as lane masks), counting only the values that clear the triangle's sign
  // margin. The kernel keeps exactly those as they are (a triangle's margin bounds each of its
  // edges' margins, scene/ray_triangle.hpp), so it rejects these lanes too.
  // `one_sign` gets the lanes whose three values clear the margin with one sign.
  [[gnu::always_inline]] uint32_t certain_misses(uint32_t neg_hidden, uint32_t pos_hidden,
                                                 uint32_t& one_sign) const {
    const V m = Ops::max_keep(Ops::max_keep(Ops::max_keep(Ops::abs(ax), Ops::abs(ay)),
                                            Ops::max_keep(Ops::abs(bx), Ops::abs(by))),
                              Ops::max_keep(Ops::abs(cx), Ops::abs(cy)));
    const V z = Ops::max_keep(Ops::max_keep(Ops::abs(az), Ops::abs(bz)), Ops::abs(cz));
    const V margin = detail::edge_sign_margin<Ops>(m, z);
    const V neg_margin = Ops::sub(Ops::splat(0.0f), margin);
    const uint32_t pu = Ops::lt_mask(margin, u), pv = Ops::lt_mask(margin, v),
                   pw = Ops::lt_mask(margin, w);
    const uint32_t nu = Ops::lt_mask(u, neg_margin), nv = Ops::lt_mask(v, neg_margin),
                   nw = Ops::lt_mask(w, neg_margin);
    one_sign = (pu & pv & pw) | (nu & nv & nw);
    return ((pu | pv | pw) & (nu | nv | nw)) | (nu & nv & nw & neg_hidden) |
           (pu & pv & pw & pos_hidden);
  }

  // certain_misses, and then, of the `wanted` lanes whose three edge functions clear the
  // margin with one sign (the kernel keeps them as they are and goes on to t), those whose
  // plane the kernel's own t bound puts before tmin: t + delta_t < tmin with t and det finite,
  // the kernel's values (detail::kernel_t, the same operations) for the rays' sz and tmin per
  // lane. The kernel rejects them: where its bound holds, t < tmin; where it does not, the
  // same test skips the double plane and rejects. This is a secondary ray's own triangle, just
  // behind its offset origin, on every ray that leaves a surface. t's sign, that of
  // (u·az + v·bz + w·cz)·det, is checked first: ten operations, against the bound's forty, for
  // the lanes on their way to a hit, as on eye rays.
  [[gnu::always_inline]] uint32_t misses(uint32_t neg_hidden, uint32_t pos_hidden, V sz, V tmin,
                                         uint32_t wanted) const {
    uint32_t one_sign = 0;
    const uint32_t m = certain_misses(neg_hidden, pos_hidden, one_sign);
    const uint32_t open = wanted & one_sign & ~m;
    if (!open) return m;
    const V det = Ops::add(Ops::add(u, v), w);
    const V saz = Ops::mul(sz, az), sbz = Ops::mul(sz, bz), scz = Ops::mul(sz, cz);
    const V num = Ops::add(Ops::add(Ops::mul(u, saz), Ops::mul(v, sbz)), Ops::mul(w, scz));
    if (!(open & Ops::lt_mask(Ops::mul(num, det), Ops::splat(0.0f)))) return m;
    const auto kt = detail::kernel_t<Ops>(ax, ay, bx, by, cx, cy, saz, sbz, scz, u, v, w, det);
    const V inf = Ops::splat(kInf);
    const uint32_t finite = Ops::lt_mask(Ops::abs(det), inf) & Ops::lt_mask(Ops::abs(kt.t), inf);
    return m | (open & finite & Ops::lt_mask(Ops::add(kt.t, kt.delta_t), tmin));
  }
};

// The kernel's first half for the 4 lanes of a block against one ray.
template <class V4>
struct BlockEdges : ShearedEdges<V4> {
  [[gnu::always_inline]] BlockEdges(const TriangleBlock& b, const LeafRay<V4>& r)
      : ShearedEdges<V4>(
            [&](int k, int j) __attribute__((always_inline)) {
              return V4::load(b.v[k][j == 0 ? r.kx : j == 1 ? r.ky : r.kz]);
            },
            r.ox, r.oy, r.oz, r.sx, r.sy) {}

  // The lanes of `wanted` the kernel rejects for ray r (ShearedEdges::misses).
  [[gnu::always_inline]] uint32_t misses(const TriangleBlock& b, const PreparedRay& r,
                                         uint32_t wanted) const {
    return ShearedEdges<V4>::misses(b.front_only, b.back_only, V4::splat(r.sz), V4::splat(r.tmin),
                                    wanted) &
           wanted;
  }
};

// The lanes' first halves as scalars, for the second half of the kernel lane by lane.
struct LaneEdges {
  alignas(16) float f[12][kLeafBlock];

  template <class V4>
  void store(const BlockEdges<V4>& e) {
    const typename V4::V* all[12] = {&e.ax, &e.ay, &e.bx, &e.by, &e.cx, &e.cy,
                                     &e.az, &e.bz, &e.cz, &e.u,  &e.v,  &e.w};
    for (int k = 0; k < 12; ++k) V4::store(f[k], *all[k]);
  }
  TriangleEdges lane(uint32_t i) const {
    return {f[0][i], f[1][i], f[2][i], f[3][i], f[4][i],  f[5][i],
            f[6][i], f[7][i], f[8][i], f[9][i], f[10][i], f[11][i]};
  }
};

// A block lane's triangle with its first half done: what intersect_triangle(t, ...) finishes.
struct LaneTriangle {
  Vec3 v0, v1, v2;
  Side side;
  bool is_polygon;
  TriangleEdges edges;
};

// PrimitiveSet::intersect's closest-hit step for primitive `id` of `type` (a sphere or a cone
// tested from a lane), whose test on [r.tmin, tmax] is test(tmax, t): the same counts and Hit.
template <PrimType type, class Stats, class Test>
inline bool leaf_closest_step(uint32_t id, Hit& best, Stats& stats, Test&& test) {
  if constexpr (Stats::counting) stats.add(detail::prim_counter(type));
  Hit h;
  if (!test(best.t, h.t)) return false;
  if constexpr (Stats::counting) stats.add(detail::hit_counter(type));
  if (!closer(h.t, id, best)) return false;
  h.prim = id;
  best = h;
  return true;
}

// ... and PrimitiveSet::occludes's step.
template <PrimType type, class Stats, class Test>
inline bool leaf_occlusion_step(const PreparedRay& r, Stats& stats, Test&& test) {
  if constexpr (Stats::counting) stats.add(detail::prim_counter(type));
  float t;
  if (!test(r.tmax, t)) return false;
  if constexpr (Stats::counting) stats.add(detail::hit_counter(type));
  return true;
}

// The block's pass on its own, for tests: the lanes it rejects for ray r.
template <class V4>
uint32_t certain_misses(const TriangleBlock& b, const PreparedRay& r) {
  return BlockEdges<V4>(b, LeafRay<V4>(r)).misses(b, r, 0xfu);
}

}  // namespace cb
