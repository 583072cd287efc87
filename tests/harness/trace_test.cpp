// The two passes over a ray set: counts are the same for every thread count and every run,
// and every exact strategy gives the reference's answers on shared ray sets.
#include "harness/trace.hpp"

#include <gtest/gtest.h>

#include "harness/cells.hpp"
#include "harness/scene_work.hpp"
#include "harness_fixtures.hpp"
#include "accel/registry.hpp"

namespace cb {
namespace {

TEST(Trace, CountsDoNotDependOnThreadsOrRuns) {
  nlohmann::json doc = test::tiny_experiment({3000}, 48);
  doc["workloads"].push_back({{"type", "diffuse"}, {"resolution", {48, 48}}, {"samples", 2}});
  doc["workloads"].push_back({{"type", "whitted"}, {"resolution", {24, 24}}});
  const Experiment e = test::experiment_from(doc);
  const CellPlan plan = expand_cells(e);
  const auto work = prepare_scene(e, plan.scenes[0]);
  for (const char* name : {"brute", "bvh", "bvh-sphere"}) {
    const auto s = make_strategy(name, nlohmann::json::object(), *work->prims);
    for (const RaySet& rays : work->ray_sets) {
      ASSERT_GT(rays.ray_count(), 0u) << rays.name;
      TraceBuffers out;
      const Counters one = trace_counted(*s, rays, 1, out);
      if (rays.render) {  // the render's split by query type adds up to its totals
        EXPECT_EQ(out.render_by_query.total(), one);
        EXPECT_GT(out.render_by_query[QueryType::shadow].prim_tests(), 0u);
      }
      EXPECT_EQ(count_mismatches(rays, out).prim, 0u) << name << " " << rays.name;
      EXPECT_EQ(count_mismatches(rays, out).t, 0u) << name << " " << rays.name;
      for (int threads : {2, 3, 8}) {
        TraceBuffers other;
        EXPECT_EQ(trace_counted(*s, rays, threads, other), one) << name << " " << rays.name << " t" << threads;
        EXPECT_EQ(other.render_by_query, out.render_by_query) << name << " t" << threads;
      }
      TraceBuffers again;
      EXPECT_EQ(trace_counted(*s, rays, 1, again), one);
      // The timing pass returns the same answers as the counting pass.
      TraceBuffers timed;
      trace_timed(*s, rays, 2, timed);
      EXPECT_EQ(count_mismatches(rays, timed).prim, 0u) << name << " " << rays.name;
      EXPECT_EQ(count_mismatches(rays, timed).t, 0u) << name << " " << rays.name;
      EXPECT_GT(one.prim_tests(), 0u);
    }
  }
}

// A differing answer is counted and the first one is described exactly, to find the defect by.
TEST(Trace, AMismatchIsCountedAndTheFirstOneDescribed) {
  const Experiment e = test::experiment_from(test::tiny_experiment({300}, 16));
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  const auto s = make_strategy("bvh", nlohmann::json::object(), *work->prims);
  const RaySet& eye = work->ray_sets[0];
  TraceBuffers out;
  trace_counted(*s, eye, 1, out);
  std::size_t first = 0;
  while (first < out.hits.size() && !out.hits[first].found()) ++first;
  ASSERT_LT(first + 1, out.hits.size());
  out.hits[first].prim ^= 1;                                        // another primitive
  out.hits[first + 1].t = std::nextafter(out.hits[first + 1].t, kInf);  // same primitive, t off by one ulp
  const Mismatches m = count_mismatches(eye, out);
  EXPECT_EQ(m.prim + m.t, out.hits[first + 1].found() ? 2u : 1u);
  ASSERT_FALSE(m.first.is_null());
  EXPECT_EQ(m.first["ray"], first);
  EXPECT_EQ(m.first["got"]["prim"], out.hits[first].prim);
  EXPECT_EQ(m.first["expected"]["prim"], eye.expected_hits[first].prim);
  EXPECT_EQ(float(m.first["expected"]["t"].get<double>()), eye.expected_hits[first].t);
  EXPECT_EQ(float(m.first["org"][0].get<double>()), eye.rays[first].org.x);
  EXPECT_EQ(float(m.first["tmin"].get<double>()), eye.rays[first].tmin);
}

// Cone workloads: every strategy with a cone walk gives the reference's fragments, counted
// under `cone`, the same on any thread count; a differing fragment is a mismatch, described.
TEST(Trace, ConeWorkloadsMatchTheReferenceOnAnyThreadCount) {
  nlohmann::json doc = test::tiny_experiment({300}, 16);
  doc["workloads"] = {{{"type", "cone"}, {"resolution", {16, 16}}},
                      {{"type", "cone"}, {"resolution", {12, 12}}, {"spread", 8}}};
  const Experiment e = test::experiment_from(doc);
  EXPECT_EQ(e.workloads[1].name, "cone-12x12-k8");
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  for (const char* name : {"brute", "bvh", "grid", "octree", "hybrid", "kdtree"}) {
    const auto s = make_strategy(name, nlohmann::json::object(), *work->prims);
    for (const RaySet& cones : work->ray_sets) {
      ASSERT_EQ(cones.query, Query::cone);
      TraceBuffers out;
      const Counters one = trace_counted(*s, cones, 1, out);
      EXPECT_EQ(one[Counter::cone], cones.cones.size());
      EXPECT_EQ(one[Counter::eye], 0u);
      EXPECT_EQ(one.rays(), cones.ray_count());
      EXPECT_GT(one.prim_tests(), 0u);
      const Mismatches m = count_mismatches(cones, out);
      EXPECT_EQ(m.prim + m.t, 0u) << name << " " << cones.name << ": " << m.first.dump();
      TraceBuffers two;
      EXPECT_EQ(trace_counted(*s, cones, 2, two), one) << name;
      TraceBuffers timed;
      trace_timed(*s, cones, 2, timed);
      EXPECT_EQ(count_mismatches(cones, timed).prim + count_mismatches(cones, timed).t, 0u);
    }
  }
  // Wider cones meet more: the spread-8 cones average more fragments than the pixel's.
  auto mean = [](const RaySet& r) {
    double n = 0;
    for (const auto& f : r.expected_fragments) n += double(f.size());
    return n / double(r.cones.size());
  };
  EXPECT_GT(mean(work->ray_sets[1]), 2.0 * mean(work->ray_sets[0]));
  // A changed coverage is a t mismatch, a dropped fragment a prim one; the first is described.
  TraceBuffers out;
  const auto bvh = make_strategy("bvh", nlohmann::json::object(), *work->prims);
  trace_counted(*bvh, work->ray_sets[1], 1, out);
  std::size_t first = 0;
  while (first < out.fragments.size() && out.fragments[first].size() < 2) ++first;
  ASSERT_LT(first, out.fragments.size());
  out.fragments[first][0].fraction *= 0.5;
  out.fragments.back().clear();
  const Mismatches m = count_mismatches(work->ray_sets[1], out);
  EXPECT_EQ(m.t, 1u);
  EXPECT_EQ(m.prim, work->ray_sets[1].expected_fragments.back().empty() ? 0u : 1u);
  ASSERT_FALSE(m.first.is_null());
  EXPECT_EQ(m.first["cone"], first);
  EXPECT_EQ(m.first["got"][0]["prim"], m.first["expected"][0]["prim"]);
}

// A cone render as a workload: every strategy with a cone walk traces the reference's cones and
// rays (the render's ray counters), the same on any thread count.
TEST(Trace, ConeRenderWorkloadsMatchTheReference) {
  nlohmann::json doc = test::tiny_experiment({300}, 12);
  doc["workloads"] = {{{"type", "cone-render"}, {"resolution", {12, 12}}, {"max_depth", 3}}};
  const Experiment e = test::experiment_from(doc);
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  const RaySet& render = work->ray_sets[0];
  ASSERT_TRUE(render.render.has_value());
  EXPECT_EQ(render.expected_rays[Counter::eye], 0u);
  EXPECT_GE(render.expected_rays[Counter::cone], 144u);
  for (const char* name : {"bvh", "grid", "kdtree"}) {
    const auto s = make_strategy(name, nlohmann::json::object(), *work->prims);
    TraceBuffers one, two;
    const Counters c1 = trace_counted(*s, render, 1, one);
    EXPECT_EQ(count_mismatches(render, one).prim, 0u) << name;
    EXPECT_EQ(trace_counted(*s, render, 2, two), c1) << name;
    EXPECT_GT(c1.prim_tests(), 0u);
  }
}

TEST(Trace, RayCountersNameTheWorkload) {
  const Experiment e = test::experiment_from(test::tiny_experiment({200}, 16));
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  const auto s = make_strategy("bvh", nlohmann::json::object(), *work->prims);
  TraceBuffers out;
  const Counters eye = trace_counted(*s, work->ray_sets[0], 1, out);
  EXPECT_EQ(eye[Counter::eye], 256u);
  EXPECT_LE(eye[Counter::eye_hit], 256u);
  EXPECT_EQ(eye[Counter::shadow], 0u);
  const Counters shadow = trace_counted(*s, work->ray_sets[1], 1, out);
  EXPECT_EQ(shadow[Counter::shadow], work->ray_sets[1].rays.size());
  EXPECT_EQ(shadow[Counter::eye], 0u);
}

}  // namespace
}  // namespace cb
