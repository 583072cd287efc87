#include "embree/embree_strategy.hpp"

#include <embree3/rtcore.h>

#include <chrono>

namespace cb {
namespace {

enum Geom : unsigned { kTriangles = 0, kSpheres = 1, kCones = 2 };

struct TriangleRef {
  uint32_t prim, sub;
  Vec3 normal;  // counter-clockwise (front) normal, for one-sidedness
  Side side;
};

struct SceneData {
  const PrimitiveSet* prims = nullptr;
  std::vector<TriangleRef> triangles;
  std::vector<uint32_t> spheres, cones;  // Embree primID -> cullbench id
};

// Front = the ray arrives against the outward normal.
bool side_accepts(Side side, float dot_dir_normal) {
  if (side == Side::both) return true;
  return (dot_dir_normal < 0.0f) == (side == Side::front);
}

void triangle_filter(const RTCFilterFunctionNArguments* a) {
  const auto* d = static_cast<const SceneData*>(a->geometryUserPtr);
  for (unsigned i = 0; i < a->N; ++i) {
    if (a->valid[i] == 0) continue;
    const TriangleRef& t = d->triangles[RTCHitN_primID(a->hit, a->N, i)];
    const Vec3 dir(RTCRayN_dir_x(a->ray, a->N, i), RTCRayN_dir_y(a->ray, a->N, i),
                   RTCRayN_dir_z(a->ray, a->N, i));
    if (!side_accepts(t.side, glm::dot(dir, t.normal))) a->valid[i] = 0;
  }
}

void sphere_filter(const RTCFilterFunctionNArguments* a) {
  const auto* d = static_cast<const SceneData*>(a->geometryUserPtr);
  for (unsigned i = 0; i < a->N; ++i) {
    if (a->valid[i] == 0) continue;
    const auto& s = d->prims->sphere(d->spheres[RTCHitN_primID(a->hit, a->N, i)]);
    const Vec3 org(RTCRayN_org_x(a->ray, a->N, i), RTCRayN_org_y(a->ray, a->N, i),
                   RTCRayN_org_z(a->ray, a->N, i));
    const Vec3 dir(RTCRayN_dir_x(a->ray, a->N, i), RTCRayN_dir_y(a->ray, a->N, i),
                   RTCRayN_dir_z(a->ray, a->N, i));
    const Vec3 p = org + RTCRayN_tfar(a->ray, a->N, i) * dir;
    if (!side_accepts(s.side, glm::dot(dir, p - s.center))) a->valid[i] = 0;
  }
}

void cone_bounds(const RTCBoundsFunctionArguments* a) {
  const auto* d = static_cast<const SceneData*>(a->geometryUserPtr);
  const Box3& b = d->prims->bounds(d->cones[a->primID]);
  *a->bounds_o = {b.lo.x, b.lo.y, b.lo.z, 0.0f, b.hi.x, b.hi.y, b.hi.z, 0.0f};
}

bool cone_test(const SceneData* d, unsigned prim, const Vec3& org, const Vec3& dir, float tnear,
               float tfar, float& t) {
  const PreparedRay r(Ray{org, tnear, dir, tfar});
  return intersect_cone(d->prims->cone(d->cones[prim]), r, tnear, tfar, t);
}

void cone_intersect(const RTCIntersectFunctionNArguments* a) {
  if (a->N != 1 || !a->valid[0]) return;
  const auto* d = static_cast<const SceneData*>(a->geometryUserPtr);
  auto* rh = reinterpret_cast<RTCRayHit*>(a->rayhit);
  float t;
  if (!cone_test(d, a->primID, {rh->ray.org_x, rh->ray.org_y, rh->ray.org_z},
                 {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z}, rh->ray.tnear, rh->ray.tfar, t))
    return;
  rh->ray.tfar = t;
  rh->hit.geomID = a->geomID;
  rh->hit.primID = a->primID;
  rh->hit.u = rh->hit.v = 0.0f;
  rh->hit.Ng_x = rh->hit.Ng_y = 0.0f;
  rh->hit.Ng_z = 1.0f;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

void cone_occluded(const RTCOccludedFunctionNArguments* a) {
  if (a->N != 1 || !a->valid[0]) return;
  const auto* d = static_cast<const SceneData*>(a->geometryUserPtr);
  auto* ray = reinterpret_cast<RTCRay*>(a->ray);
  float t;
  if (cone_test(d, a->primID, {ray->org_x, ray->org_y, ray->org_z},
                {ray->dir_x, ray->dir_y, ray->dir_z}, ray->tnear, ray->tfar, t))
    ray->tfar = -kInf;  // Embree's "occluded" mark
}

class EmbreeStrategy final : public StrategyBase<EmbreeStrategy> {
 public:
  EmbreeStrategy(const PrimitiveSet& prims, const Params& p) {
    const auto t0 = std::chrono::steady_clock::now();
    data_.prims = &prims;
    device_ = rtcNewDevice("verbose=0");
    if (!device_) throw InputError("embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    const bool robust = p.get<bool>("robust");
    const std::string quality = p.get<std::string>("quality");
    rtcSetSceneFlags(scene_, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(scene_, quality == "high" ? RTC_BUILD_QUALITY_HIGH
                                                      : RTC_BUILD_QUALITY_MEDIUM);
    add_geometry(prims, quality);
    rtcCommitScene(scene_);
    info_ = {{"name", "embree"},
             {"params", p.json()},
             {"embree_triangles", data_.triangles.size()},
             {"embree_spheres", data_.spheres.size()},
             {"embree_user_cones", data_.cones.size()},
             {"nodes", nullptr},
             {"bytes", nullptr},
             {"depth", nullptr},
             {"counts", "none: Embree is the time reference and counts no tests"},
             {"build_ms", std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - t0)
                              .count()}};
  }
  ~EmbreeStrategy() override {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
  }
  EmbreeStrategy(const EmbreeStrategy&) = delete;
  EmbreeStrategy& operator=(const EmbreeStrategy&) = delete;

  template <class Stats>
  bool closest(const PreparedRay& r, Hit& hit, Stats&) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    set_ray(rh.ray, r, hit.t);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = rh.ray.tfar;
    hit.u = rh.hit.u;
    hit.v = rh.hit.v;
    hit.sub = 0;
    switch (rh.hit.geomID) {
      case kTriangles: {
        const TriangleRef& t = data_.triangles[rh.hit.primID];
        hit.prim = t.prim;
        hit.sub = t.sub;
        break;
      }
      case kSpheres: hit.prim = data_.spheres[rh.hit.primID]; break;
      default: hit.prim = data_.cones[rh.hit.primID]; break;
    }
    return true;
  }
  template <class Stats>
  bool any(const PreparedRay& r, Stats&) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray;
    set_ray(ray, r, r.tmax);
    rtcOccluded1(scene_, &ctx, &ray);
    return ray.tfar == -kInf;
  }
  nlohmann::json info() const override { return info_; }

 private:
  static void set_ray(RTCRay& ray, const PreparedRay& r, float tfar) {
    ray.org_x = r.org.x, ray.org_y = r.org.y, ray.org_z = r.org.z;
    ray.dir_x = r.dir.x, ray.dir_y = r.dir.y, ray.dir_z = r.dir.z;
    ray.tnear = r.tmin;
    ray.tfar = tfar;
    ray.time = 0.0f;
    ray.mask = 0xffffffffu;
    ray.id = 0;
    ray.flags = 0;
  }

  void add_geometry(const PrimitiveSet& prims, const std::string& quality) {
    std::vector<Vec3> verts;
    for (uint32_t id = 0; id < prims.size(); ++id) {
      auto add_tri = [&](const PrimitiveSet::TriangleData& t, uint32_t sub) {
        verts.insert(verts.end(), {t.v0, t.v1, t.v2});
        data_.triangles.push_back({id, sub, glm::cross(t.v1 - t.v0, t.v2 - t.v0), t.side});
      };
      switch (prims.type(id)) {
        case PrimType::triangle: add_tri(prims.triangle(id), 0); break;
        case PrimType::polygon:
          for (const auto& t : prims.polygon_triangles(id)) add_tri(t, t.index);
          break;
        case PrimType::sphere: data_.spheres.push_back(id); break;
        case PrimType::cone: data_.cones.push_back(id); break;
      }
    }
    const RTCBuildQuality q = quality == "high" ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
    // Geometry ids must match the Geom enum, so every geometry is attached (possibly empty).
    {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      const std::size_t n = data_.triangles.size();
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n + 1));
      auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
      for (std::size_t i = 0; i < verts.size(); ++i)
        vb[3 * i] = verts[i].x, vb[3 * i + 1] = verts[i].y, vb[3 * i + 2] = verts[i].z;
      for (unsigned i = 0; i < 3 * n; ++i) ib[i] = i;
      finish(g, q, triangle_filter);
    }
    {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      const std::size_t n = data_.spheres.size();
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), n));
      for (std::size_t i = 0; i < n; ++i) {
        const auto& s = prims.sphere(data_.spheres[i]);
        vb[4 * i] = s.center.x, vb[4 * i + 1] = s.center.y, vb[4 * i + 2] = s.center.z;
        vb[4 * i + 3] = s.radius;
      }
      finish(g, q, sphere_filter);
    }
    {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(g, unsigned(data_.cones.size()));
      rtcSetGeometryBoundsFunction(g, cone_bounds, &data_);
      rtcSetGeometryIntersectFunction(g, cone_intersect);
      rtcSetGeometryOccludedFunction(g, cone_occluded);
      finish(g, q, nullptr);
    }
  }

  void finish(RTCGeometry g, RTCBuildQuality q, RTCFilterFunctionN filter) {
    rtcSetGeometryUserData(g, &data_);
    rtcSetGeometryBuildQuality(g, q);
    if (filter) {
      rtcSetGeometryIntersectFilterFunction(g, filter);
      rtcSetGeometryOccludedFilterFunction(g, filter);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  SceneData data_;
  nlohmann::json info_;
};

}  // namespace

StrategyEntry embree_entry() {
  return {"embree",
          "Intel Embree 3 (the industrial time reference; counts nothing, not exact)",
          {{"quality", "medium", "BVH build quality: medium = binned SAH, high = spatial splits",
            {"medium", "high"}},
           {"robust", false, "Embree's robust traversal mode"}},
          [](const PrimitiveSet& prims, const Params& p) -> std::unique_ptr<Strategy> {
            return std::make_unique<EmbreeStrategy>(prims, p);
          },
          /*exact=*/false};
}

}  // namespace cb
