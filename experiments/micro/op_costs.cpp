// The cost of each counted operation that can be timed on its own, for a machine profile
// (scripts/machine_profile.py turns this binary's JSON output into one that
// scripts/cost_model.py --predict applies to a sweep's counts):
//   cost/bound_box      the scalar slab test of a ray against a box
//   cost/bound_box_w4   one child box of a 4-wide node's SIMD test (the node test over 4)
//   cost/bound_box_w8   ... of an 8-wide node's (the default bvh's)
//   cost/bound_sphere   the bounding-sphere test of bvh-sphere's nodes
//   cost/mailbox_skip   a hashed-mailbox lookup that finds the primitive tested already
//   cost/cell_step      one cell of the 3D-DDA (grid, hybrid)
//   cost/prim_<kind>    one exact test that misses (sphere, triangle, quad polygon, cylinder)
//   cost/hit_<kind>     what a hit adds to the test (the test on rays that hit, less one on
//                       rays that miss, per ray)
// Node, leaf and empty-leaf visits are not here: what they cost is the traversal around them
// (the stack, the branch, the cache misses of a real tree), which no loop on its own times;
// a profile made from this binary has no cost for them, and the prediction says so. Each
// benchmark's items are the operations it performed, so ns per operation = 1e9 / items/s. The
// binary's counter names are in the context ("counters"), so that a profile knows which
// binary's counts it models.
#include <benchmark/benchmark.h>

#include <bit>
#include <string>
#include <vector>

#include "accel/bvh/flat_bvh.hpp"
#include "accel/bvh/node_bounds.hpp"
#include "accel/bvh/wide/child_boxes.hpp"
#include "accel/common/dda.hpp"
#include "accel/common/mailbox.hpp"
#include "core/ray_box.hpp"
#include "core/stats.hpp"
#include "rays_near_origin.hpp"
#include "scene/primitive_set.hpp"

namespace {

using namespace cb;

constexpr int kRays = 1024;

const std::vector<PreparedRay>& fixed_rays() {
  static const std::vector<PreparedRay> rays = micro::rays_near_origin(12345, kRays);
  return rays;
}

void bound_box(benchmark::State& state) {
  const Box3 box{Vec3(-1.0f), Vec3(1.0f)};
  int hits = 0;
  for (auto _ : state)
    for (const PreparedRay& r : fixed_rays()) {
      float tnear;
      hits += slab_test(box, r, r.tmax, tnear);
    }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kRays);
}
BENCHMARK(bound_box)->Name("cost/bound_box");

// W child boxes around the origin, overlapping, so that about half of the rays enter each.
template <int W>
WideNode<W> node_of_boxes() {
  WideNode<W> n{};
  for (int i = 0; i < W; ++i)
    for (int a = 0; a < 3; ++a) {
      const float shift = 0.25f * float((i >> a) & 1) - 0.125f;
      n.lo[a][i] = -1.0f + shift;
      n.hi[a][i] = 1.0f + shift;
    }
  return n;
}

// Items are child boxes: the node test's time over W.
template <int W>
void bound_box_wide(benchmark::State& state) {
  const WideNode<W> node = node_of_boxes<W>();
  uint32_t hits = 0;
  alignas(64) float tnear[W];
  for (auto _ : state)
    for (const PreparedRay& r : fixed_rays()) {
      hits += uint32_t(std::popcount(intersect_children<W>(node, r, r.tmax, tnear)));
      benchmark::DoNotOptimize(tnear);
    }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kRays * W);
}
BENCHMARK(bound_box_wide<4>)->Name("cost/bound_box_w4");
BENCHMARK(bound_box_wide<8>)->Name("cost/bound_box_w8");

void bound_sphere(benchmark::State& state) {
  const FlatBvh flat;
  SphereBounds bounds;
  bounds.spheres.push_back(BSphere{Vec3(0.0f), 1.0f});
  int hits = 0;
  for (auto _ : state)
    for (const PreparedRay& r : fixed_rays()) {
      float tnear;
      hits += bounds.test(flat, 0, r, r.tmax, tnear);
    }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kRays);
}
BENCHMARK(bound_sphere)->Name("cost/bound_sphere");

void mailbox_skip(benchmark::State& state) {
  uint32_t ids[kRays];
  for (int i = 0; i < kRays; ++i) ids[i] = uint32_t(i * 7 % 48);  // within the 64 slots
  int seen = 0;
  for (auto _ : state) {
    HashMailbox mb;
    for (int i = 0; i < 48; ++i) mb.seen(uint32_t(i));
    for (const uint32_t id : ids) seen += mb.seen(id);
  }
  benchmark::DoNotOptimize(seen);
  state.SetItemsProcessed(state.iterations() * kRays);
}
BENCHMARK(mailbox_skip)->Name("cost/mailbox_skip");

void cell_step(benchmark::State& state) {
  const GridGeom g(Box3{Vec3(-1.0f), Vec3(1.0f)}, {64, 64, 64});
  int64_t cells = 0;
  uint64_t sum = 0;
  for (auto _ : state)
    for (const PreparedRay& r : fixed_rays()) {
      float t0, t1;
      if (!clip_to_box(g.box, r, r.tmax, t0, t1)) continue;
      dda_walk(g, r, t0, t1, [&](uint32_t c, float, float) {
        sum += c;
        ++cells;
        return false;
      });
    }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(cells);
}
BENCHMARK(cell_step)->Name("cost/cell_step");

Scene with_material() {
  Scene s;
  s.add_material(Material{});
  return s;
}

Scene one_of(const std::string& kind) {
  Scene s = with_material();
  if (kind == "sphere") {
    s.add(Sphere{Vec3(0.0f), 1.0f, 0, Side::both});
  } else if (kind == "triangle") {
    Triangle t;
    t.v[0] = Vec3(-1.0f, -1.0f, 0.1f), t.v[1] = Vec3(1.0f, -1.0f, -0.1f), t.v[2] = Vec3(0.0f, 1.0f, 0.0f);
    t.side = Side::both;
    s.add(t);
  } else if (kind == "polygon") {
    const Vec3 quad[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    s.add_polygon(quad, 4, 0, Side::both);
  } else {
    Cone c;
    c.base = Vec3(0.0f, 0.0f, -1.0f), c.apex = Vec3(0.0f, 0.0f, 1.0f);
    c.base_radius = c.apex_radius = 1.0f;
    c.side = Side::both;
    s.add(c);
  }
  return s;
}

// The fixed rays split by whether they hit the scene's one primitive.
struct Split {
  std::vector<PreparedRay> hit, miss;
};

Split split_rays(const PrimitiveSet& prims) {
  Split out;
  NoStats stats;
  for (uint64_t seed = 1; out.hit.size() < kRays || out.miss.size() < kRays; ++seed)
    for (const PreparedRay& r : micro::rays_near_origin(seed, kRays)) {
      Hit h;
      h.t = r.tmax;
      auto& into = prims.intersect(0, r, h, stats) ? out.hit : out.miss;
      if (into.size() < kRays) into.push_back(r);
    }
  return out;
}

void test_rays(benchmark::State& state, const PrimitiveSet& prims,
               const std::vector<PreparedRay>& rays) {
  NoStats stats;
  int hits = 0;
  for (auto _ : state)
    for (const PreparedRay& r : rays) {
      Hit h;
      h.t = r.tmax;
      hits += prims.intersect(0, r, h, stats);
    }
  benchmark::DoNotOptimize(hits);
}

// One primitive's exact test on rays that all miss it (cost/prim_<kind>) or all hit it
// (cost/hit_rays_<kind>, from which scripts/machine_profile.py subtracts the miss test's time
// per ray to give a hit's cost); items are rays.
void prim_rays(benchmark::State& state, std::string kind, bool hitting) {
  const Scene s = one_of(kind);
  const PrimitiveSet prims(s);
  const Split rays = split_rays(prims);
  test_rays(state, prims, hitting ? rays.hit : rays.miss);
  state.SetItemsProcessed(state.iterations() * kRays);
}

const bool registered = [] {
  std::string names;
  for (std::size_t i = 0; i < kCounterCount; ++i) {
    if (i > 0) names += ',';
    names += counter_name(Counter(i)).name;
  }
  benchmark::AddCustomContext("counters", names);
  for (const char* kind : {"sphere", "triangle", "polygon", "cone"}) {
    benchmark::RegisterBenchmark((std::string("cost/prim_") + kind).c_str(), prim_rays, kind, false);
    benchmark::RegisterBenchmark((std::string("cost/hit_rays_") + kind).c_str(), prim_rays, kind,
                                 true);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
