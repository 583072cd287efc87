// The honest reference: Embree 3 driven directly, with nothing of cullbench between it and the
// rays, beside the `embree` strategy and the default `bvh` through the harness's loop
// (harness/trace.hpp), and a strategy that does no work through the same loop (the harness's own
// per-ray cost). The same rays for all: the harness's ray sets (harness/ray_sets.hpp) at
// 512x512 on the shared SPD scenes at their standard size. Names are WORKLOAD/SCENE/CONFIG:
//   bare    Embree's own scene of the same geometry (triangles and polygon triangulations as one
//           triangle geometry, spheres as sphere points, cones as user geometry calling the
//           cone test, which Embree lacks), high build quality, no filter functions, and
//           rtcIntersect1 / rtcOccluded1 in a loop over the rays
//   embree  the `embree` strategy at high quality, through the harness
//   bvh     the default `bvh`, through the harness
//   null    a strategy that answers "no hit" without looking, through the harness
// and in packets, like for like: bare-p8 and bare-p16 (the bare scene through rtcIntersect8/16,
// rtcOccluded8/16 on consecutive rays; 16 is native where Embree has AVX-512), embree-p8 (the
// strategy's packet=8), bvh-p8 and bvh-p16 (the default bvh's packet=8 and 16).
// Each reports Mrays/s (per CPU second, one thread) and `hits`: the rays that hit (closest) or
// are blocked (any), which must agree between bare, embree and bvh. Compare ratios within one
// run, e.g.
//   build/release/experiments/micro_embree_reference --benchmark_repetitions=5
//       --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// Built only where Embree is found; registers nothing when ../shared/scenes/spd is absent.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <map>
#include <memory>

#include "accel/registry.hpp"
#include "harness/trace.hpp"
#include "scene/primitive_set.hpp"
#include "spd_ray_sets.hpp"

namespace {

using namespace cb;

// Embree's own scene of the primitive set: the geometry only, no cullbench in the queries but
// the cone test (Embree has no cone primitive).
class BareEmbree {
 public:
  explicit BareEmbree(const PrimitiveSet& prims) : prims_(prims) {
    device_ = rtcNewDevice("verbose=0");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    std::vector<TriangleData> tris;
    std::vector<uint32_t> spheres;
    for (uint32_t id = 0; id < prims.size(); ++id) switch (prims.type(id)) {
        case PrimType::triangle: tris.push_back(prims.triangle(id)); break;
        case PrimType::polygon:
          for (const TriangleData& t : prims.polygon_triangles(id)) tris.push_back(t);
          break;
        case PrimType::sphere: spheres.push_back(id); break;
        case PrimType::cone: cones_.push_back(id); break;
      }
    if (!tris.empty()) add_triangles(tris);
    if (!spheres.empty()) add_spheres(spheres);
    if (!cones_.empty()) add_cones();
    rtcCommitScene(scene_);
  }
  ~BareEmbree() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  BareEmbree(const BareEmbree&) = delete;
  BareEmbree& operator=(const BareEmbree&) = delete;

  RTCScene scene() const { return scene_; }
  bool native_ray16() const {
    return rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
  }

 private:
  void attach(RTCGeometry g) {
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  void add_triangles(const std::vector<TriangleData>& tris) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    const std::size_t n = tris.size();
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n + 1));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 v[3] = {tris[i].v0, tris[i].v1, tris[i].v2};
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) vb[9 * i + 3 * k + c] = v[k][c];
    }
    for (unsigned i = 0; i < 3 * n; ++i) ib[i] = i;
    attach(g);
  }
  void add_spheres(const std::vector<uint32_t>& ids) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), ids.size()));
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto& s = prims_.sphere(ids[i]);
      vb[4 * i] = s.center.x, vb[4 * i + 1] = s.center.y, vb[4 * i + 2] = s.center.z;
      vb[4 * i + 3] = s.radius;
    }
    attach(g);
  }
  // Lane i of a ray packet of N (1 for rtcIntersect1) against cone `prim`.
  static bool cone_hit(const BareEmbree* self, unsigned prim, RTCRayN* ray, unsigned N,
                       unsigned i, float& t) {
    const Ray r{{RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i), RTCRayN_org_z(ray, N, i)},
                RTCRayN_tnear(ray, N, i),
                {RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i), RTCRayN_dir_z(ray, N, i)},
                RTCRayN_tfar(ray, N, i)};
    return intersect_cone(self->prims_.cone(self->cones_[prim]), PreparedRay(r), r.tmin, r.tmax,
                          t);
  }
  void add_cones() {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(cones_.size()));
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(
        g,
        [](const RTCBoundsFunctionArguments* a) {
          const auto* self = static_cast<const BareEmbree*>(a->geometryUserPtr);
          const Box3& b = self->prims_.bounds(self->cones_[a->primID]);
          *a->bounds_o = {b.lo.x, b.lo.y, b.lo.z, 0.0f, b.hi.x, b.hi.y, b.hi.z, 0.0f};
        },
        this);
    rtcSetGeometryIntersectFunction(g, [](const RTCIntersectFunctionNArguments* a) {
      RTCRayN* ray = RTCRayHitN_RayN(a->rayhit, a->N);
      RTCHitN* hit = RTCRayHitN_HitN(a->rayhit, a->N);
      for (unsigned i = 0; i < a->N; ++i) {
        float t;
        if (!a->valid[i] ||
            !cone_hit(static_cast<const BareEmbree*>(a->geometryUserPtr), a->primID, ray, a->N, i, t))
          continue;
        RTCRayN_tfar(ray, a->N, i) = t;
        RTCHitN_geomID(hit, a->N, i) = a->geomID;
        RTCHitN_primID(hit, a->N, i) = a->primID;
        RTCHitN_u(hit, a->N, i) = RTCHitN_v(hit, a->N, i) = 0.0f;
        RTCHitN_Ng_x(hit, a->N, i) = RTCHitN_Ng_y(hit, a->N, i) = 0.0f;
        RTCHitN_Ng_z(hit, a->N, i) = 1.0f;
        RTCHitN_instID(hit, a->N, i, 0) = RTC_INVALID_GEOMETRY_ID;
      }
    });
    rtcSetGeometryOccludedFunction(g, [](const RTCOccludedFunctionNArguments* a) {
      for (unsigned i = 0; i < a->N; ++i) {
        float t;
        if (a->valid[i] &&
            cone_hit(static_cast<const BareEmbree*>(a->geometryUserPtr), a->primID, a->ray, a->N, i, t))
          RTCRayN_tfar(a->ray, a->N, i) = -kInf;
      }
    });
    attach(g);
  }

  const PrimitiveSet& prims_;
  std::vector<uint32_t> cones_;  // Embree primID -> cullbench id
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// The bare loop: each ray straight into Embree, the answer kept as Embree gives it (geomID;
// tfar = -inf for an occluded ray), nothing converted. Returns the rays that hit.
[[gnu::noinline]] uint64_t bare_pass(RTCScene scene, const RaySet& set, std::vector<unsigned>& out) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  out.resize(set.rays.size());
  uint64_t hits = 0;
  for (std::size_t i = 0; i < set.rays.size(); ++i) {
    const Ray& r = set.rays[i];
    RTCRayHit rh;
    rh.ray = {r.org.x, r.org.y, r.org.z, r.tmin, r.dir.x, r.dir.y, r.dir.z, 0.0f, r.tmax,
              0xffffffffu, 0, 0};
    if (set.query == Query::closest) {
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &ctx, &rh);
      out[i] = rh.hit.geomID;
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    } else {
      rtcOccluded1(scene, &ctx, &rh.ray);
      out[i] = rh.ray.tfar == -kInf;
      hits += out[i];
    }
  }
  return hits;
}

// The bare loop in packets of N consecutive rays (rtcIntersect8/16, rtcOccluded8/16), the last
// one masked where the rays run out. Returns the rays that hit.
template <int N, class RayHitN>
[[gnu::noinline]] uint64_t bare_packets(RTCScene scene, const RaySet& set,
                                        std::vector<unsigned>& out) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  out.resize(set.rays.size());
  uint64_t hits = 0;
  for (std::size_t base = 0; base < set.rays.size(); base += N) {
    alignas(64) RayHitN rh;
    alignas(64) int valid[N];
    for (int i = 0; i < N; ++i) {
      valid[i] = base + i < set.rays.size() ? -1 : 0;
      const Ray& r = set.rays[valid[i] ? base + i : base];
      rh.ray.org_x[i] = r.org.x, rh.ray.org_y[i] = r.org.y, rh.ray.org_z[i] = r.org.z;
      rh.ray.dir_x[i] = r.dir.x, rh.ray.dir_y[i] = r.dir.y, rh.ray.dir_z[i] = r.dir.z;
      rh.ray.tnear[i] = r.tmin, rh.ray.tfar[i] = r.tmax, rh.ray.time[i] = 0.0f;
      rh.ray.mask[i] = 0xffffffffu, rh.ray.id[i] = 0, rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    if (set.query == Query::closest) {
      if constexpr (N == 8) rtcIntersect8(valid, scene, &ctx, &rh);
      else rtcIntersect16(valid, scene, &ctx, &rh);
      for (int i = 0; i < N && base + i < set.rays.size(); ++i) {
        out[base + i] = rh.hit.geomID[i];
        hits += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
      }
    } else {
      if constexpr (N == 8) rtcOccluded8(valid, scene, &ctx, &rh.ray);
      else rtcOccluded16(valid, scene, &ctx, &rh.ray);
      for (int i = 0; i < N && base + i < set.rays.size(); ++i) {
        out[base + i] = rh.ray.tfar[i] == -kInf;
        hits += out[base + i];
      }
    }
  }
  return hits;
}

// No work: every ray misses, answered through StrategyBase like any strategy. Benchmark-only,
// never registered: it is the harness's loop and the query frame alone.
class NullStrategy final : public StrategyBase<NullStrategy> {
 public:
  template <class Stats>
  bool closest(const Ray&, Hit&, Stats&) const {
    return false;
  }
  template <class Stats>
  bool any(const Ray&, Stats&) const {
    return false;
  }
  nlohmann::json info() const override { return {{"name", "null"}}; }
};

// A scene's rays with the four configurations built over it.
struct Loaded {
  const micro::SpdRays* rays;
  std::unique_ptr<BareEmbree> bare;
  std::map<std::string, std::unique_ptr<Strategy>> strategies;
};

Loaded& scene(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  auto& slot = cache[file];
  if (!slot) {
    slot = std::make_unique<Loaded>();
    slot->rays = &micro::spd_rays(file);
    const PrimitiveSet& prims = *slot->rays->prims;
    slot->bare = std::make_unique<BareEmbree>(prims);
    slot->strategies["embree"] = make_strategy("embree", {{"quality", "high"}}, prims);
    slot->strategies["embree-p8"] =
        make_strategy("embree", {{"quality", "high"}, {"packet", 8}}, prims);
    slot->strategies["bvh"] = make_strategy("bvh", nullptr, prims);
    slot->strategies["bvh-p8"] = make_strategy("bvh", {{"packet", 8}}, prims);
    slot->strategies["bvh-p16"] = make_strategy("bvh", {{"packet", 16}}, prims);
    slot->strategies["null"] = std::make_unique<NullStrategy>();
  }
  return *slot;
}

uint64_t answers(const RaySet& set, const TraceBuffers& out) {
  uint64_t n = 0;
  if (set.query == Query::closest)
    for (const Hit& h : out.hits) n += h.found();
  else
    for (uint8_t b : out.blocked) n += b;
  return n;
}

void run(benchmark::State& state, std::string file, int workload, std::string config) {
  Loaded& s = scene(file);
  const RaySet& set = s.rays->sets[workload];
  uint64_t hits = 0;
  if (config.starts_with("bare")) {
    std::vector<unsigned> out;
    for (auto _ : state) {
      hits = config == "bare"       ? bare_pass(s.bare->scene(), set, out)
             : config == "bare-p8" ? bare_packets<8, RTCRayHit8>(s.bare->scene(), set, out)
                                   : bare_packets<16, RTCRayHit16>(s.bare->scene(), set, out);
      benchmark::DoNotOptimize(out.data());
    }
  } else {
    const Strategy& st = *s.strategies.at(config);
    TraceBuffers out;
    micro::timed_passes(state, st, set, out);
    hits = answers(set, out);
  }
  state.counters["Mrays/s"] = benchmark::Counter(
      double(set.rays.size()) * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["hits"] = double(hits);
}

int register_all() {
  if (!micro::spd_scenes_present()) return 0;
  for (int w = 0; w < 3; ++w)
    for (const char* f : micro::kSpdScenes)
      for (const char* config : {"bare", "embree", "bvh", "null", "bare-p8", "embree-p8", "bvh-p8",
                                 "bare-p16", "bvh-p16"}) {
        const std::string name = std::string(micro::kWorkloads[w]) + "/" + f + "/" + config;
        benchmark::RegisterBenchmark(name.c_str(), run, std::string(f), w, std::string(config))
            ->Unit(benchmark::kMillisecond);
      }
  return 0;
}

const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
