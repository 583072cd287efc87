// Cone queries against brute force: every strategy with a cone walk returns brute force's
// fragments exactly (the same primitives, coverages and depths, in the same order) on random
// mixed scenes and cones (apex inside and outside the scene, spreads from a ray to 45°, with
// and without a start radius, open and bounded ranges), counting and timing variants alike;
// a cone of zero spread answers as a ray does; counts are the same on any thread count.
#include <gtest/gtest.h>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "accel/registry.hpp"
#include "io/scene_io.hpp"
#include "parity.hpp"
#include "scene/cone_query.hpp"
#include "scene/primitive_set.hpp"
#include "test_support.hpp"

namespace cb::test {
namespace {

struct Config {
  std::string strategy;
  nlohmann::json params;
};

std::vector<Config> configs() {
  std::vector<Config> out;
  for (const char* b : {"median", "sah-binned", "lbvh", "sbvh"})
    for (int width : {2, 4, 8}) out.push_back({"bvh", {{"builder", b}, {"width", width}}});
  // The wide BVH's three leaf layouts (bvh/variants.hpp), each read by its own cone walk.
  for (const char* leaves : {"by-id", "inline", "simd"})
    out.push_back({"bvh", {{"width", 8}, {"leaf_triangles", leaves}, {"leaf_size", 8}}});
  out.push_back({"bvh", {{"width", 4}, {"polygons", "triangles"}, {"builder", "sbvh"}}});
  out.push_back({"bvh", {{"width", 2}, {"polygons", "triangles"}}});
  out.push_back({"bvh-sphere", nlohmann::json::object()});
  out.push_back({"bvh-sphere", {{"polygons", "triangles"}}});
  out.push_back({"grid", nlohmann::json::object()});
  out.push_back({"grid", {{"lambda", 8.0}}});
  out.push_back({"octree", nlohmann::json::object()});
  out.push_back({"octree", {{"split", "cost"}}});
  out.push_back({"hybrid", nlohmann::json::object()});
  out.push_back({"hybrid", {{"threshold", 2}}});
  out.push_back({"kdtree", nlohmann::json::object()});
  out.push_back({"kdtree", {{"builder", "median"}}});
  out.push_back({"zbuffer", nlohmann::json::object()});
  return out;
}

void expect_cone_parity(const Scene& scene, const std::vector<ConeQuery>& cones) {
  const uint64_t all_tests = uint64_t(cones.size()) * scene.primitive_count();
  const auto expected = brute_cone_answers(scene, cones);
  for (const Config& config : configs()) {
    const ConeParityReport r =
        check_cone_parity(scene, cones, expected, config.strategy, config.params);
    ASSERT_GT(r.fragments, r.cones);  // a real workload: most cones meet something
    EXPECT_EQ(r.mismatch, 0u) << config.strategy << " " << config.params.dump() << ": "
                              << r.first_failure;
    // The walk culls: it tests fewer primitives than brute force's every primitive per cone.
    EXPECT_LT(r.prim_tests, all_tests / 2) << config.strategy << " " << config.params.dump();
  }
}

TEST(ConeParity, RandomScenesEveryStrategy) {
  const Scene s = random_scene(1, 150);
  expect_cone_parity(s, random_cones(s, 11, 120));
}

TEST(ConeParity, SpdScenes) {
  CB_REQUIRE_SPD(spd);
  for (const char* name : {"balls-s2", "tetra-s3", "gears-s1", "rings-s2", "mount-s3"}) {
    const Scene s = load_scene(spd / (std::string(name) + ".nff"));
    SCOPED_TRACE(name);
    expect_cone_parity(s, random_cones(s, 5, 24));
  }
}

// A ray is a cone of no spread and no radius: its nearest fragment is the ray's closest hit,
// its fragments are everything the ray meets, each covering all of it.
TEST(ConeParity, ZeroSpreadConeAnswersAsTheRay) {
  const Scene s = random_scene(3, 150);
  const PrimitiveSet prims(s);
  const auto bvh = make_strategy("bvh", nullptr, prims);
  const auto rays = random_rays(s, 4, 3000);
  int hits = 0, same = 0, misses = 0, empty = 0;
  std::vector<ConeFragment> f;
  for (const Ray& r : rays) {
    if (r.tmin != 0.0f || std::isfinite(r.tmax)) continue;  // the cone starts at its apex
    Hit h;
    const bool hit = bvh->intersect(r, h);
    ConeQuery q;
    q.cone.apex = DVec3(r.org), q.cone.axis = DVec3(r.dir);
    bvh->cone(q, f);
    if (!hit) {
      ++misses;
      empty += f.empty();
      continue;
    }
    ++hits;
    ASSERT_FALSE(f.empty()) << "ray hit prim " << h.prim << " at " << h.t;
    for (const ConeFragment& x : f) EXPECT_EQ(x.fraction, 1.0);
    const double scale = glm::length(DVec3(r.dir));
    if (f.front().prim == h.prim) ++same;
    // Where the double-precision answer picks another primitive, it is one at the same depth
    // (a shared edge or a touching pair), within float rounding of the ray's t.
    EXPECT_NEAR(f.front().depth, double(h.t) * scale, 1e-4 * (1.0 + double(h.t) * scale));
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 100);
  // Double-precision geometry and the float kernels part only on grazing rays and edges.
  EXPECT_GE(same, hits - hits / 100);
  EXPECT_GE(empty, misses - misses / 100);
}

TEST(ConeParity, CountsAreTheSameOnAnyThreadCount) {
  const Scene s = random_scene(6, 300);
  const PrimitiveSet prims(s);
  const auto cones = random_cones(s, 7, 400);
  for (const char* name : {"bvh", "grid", "octree", "hybrid", "kdtree"}) {
    const auto strategy = make_strategy(name, nullptr, prims);
    Counters serial;
    for (const ConeQuery& q : cones) {
      std::vector<ConeFragment> f;
      strategy->cone(q, f, serial);
    }
    std::vector<Counters> each(cones.size());
    {
      tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
      tbb::parallel_for(tbb::blocked_range<size_t>(0, cones.size(), 8), [&](const auto& range) {
        std::vector<ConeFragment> f;
        for (size_t i = range.begin(); i < range.end(); ++i) strategy->cone(cones[i], f, each[i]);
      });
    }
    Counters parallel;
    for (const Counters& c : each) parallel += c;
    EXPECT_EQ(serial, parallel) << name;
    EXPECT_GT(serial.prim_tests(), 0u);
    EXPECT_GT(serial[Counter::bound_box], 0u) << name;
  }
}

TEST(ConeParity, StrategiesWithoutAConeWalkSaySo) {
#ifdef CB_HAVE_EMBREE
  const Scene s = random_scene(8, 20);
  const PrimitiveSet prims(s);
  const auto embree = make_strategy("embree", nullptr, prims);
  std::vector<ConeFragment> f;
  try {
    embree->cone(cone_from_angle(DVec3(0, 0, -5), DVec3(0, 0, 1), 5.0), f);
    FAIL() << "embree answered a cone query";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'embree' does not answer cone queries"), std::string::npos)
        << e.what();
  }
#else
  GTEST_SKIP() << "built without Embree";
#endif
}

}  // namespace
}  // namespace cb::test
