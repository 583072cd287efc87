#include "radiosity/hemicube.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <cmath>

#include "render/sampling.hpp"
#include "render/spawn.hpp"
#include "render/tracer.hpp"
#include "scene/camera.hpp"

namespace cb {

Hemicube::Hemicube(const Scene& scene, const Mesh& mesh, const SurfaceGeometry& surfaces,
                   const Strategy& strategy, uint32_t resolution, bool count)
    : scene_(scene), mesh_(mesh), surfaces_(surfaces), strategy_(strategy),
      resolution_(resolution), count_(count) {}

void Hemicube::add_row(uint32_t i, std::vector<float>& row, QueryCounters& counters) const {
  const Patch& patch = mesh_.patches[i];
  const PatchPoint centre = patch.at(Vec2(0.5f));
  const Vec3 n = centre.n;
  const Frame frame(n);
  // The eye sits off the surface by its error bound; nothing nearer than the hither distance,
  // far below the patch's own size, is lost.
  const Vec3 eye = offset_ray_origin(centre.p, centre.err, n, n);
  const uint32_t r = resolution_;
  const double pixel_area = (2.0 / r) * (2.0 / r);
  Camera camera;
  camera.from = eye;
  camera.fov_deg = float(2.0 * std::atan(1.0 - 1.0 / r) * 180.0 / double(kPi));
  camera.hither = 1e-3f * std::sqrt(patch.area);
  const Vec3 axes[5] = {n, frame.x, -frame.x, frame.y, -frame.y};
  const Vec3 ups[5] = {frame.y, n, n, n, n};
  tbb::enumerable_thread_specific<QueryCounters> local;
  // The patch each sample sees and its delta form factor, found in parallel and summed in
  // sample order, so that a row does not depend on the thread count.
  struct Seen {
    uint32_t patch;
    float factor;
  };
  std::vector<Seen> seen(std::size_t(r) * r);
  for (int face = 0; face < 5; ++face) {
    camera.at = eye + axes[face];
    camera.up = ups[face];
    const CameraFrame f(camera, int(r), int(r));
    strategy_.prepare_eye_rays(f);
    // Side faces: only the rows above the patch's horizon (sample rows 0 .. r/2 - 1 look up).
    const uint32_t rows = face == 0 ? r : r / 2;
    tbb::parallel_for(uint32_t(0), rows, [&](uint32_t y) {
      QueryCounters& c = local.local();
      const Tracer tracer{strategy_, count_};
      for (uint32_t x = 0; x < r; ++x) {
        Seen& out = seen[y * r + x];
        out.patch = PrimPatches::kNone;
        const Ray ray = f.eye_ray(float(x), float(y));
        // The sample's point p on the face plane, at unit distance along the face's axis.
        const Vec3 p = ray.dir / glm::dot(ray.dir, axes[face]);
        if (!(glm::dot(p, n) > 0.0f)) continue;
        Hit hit;
        if (!tracer.intersect_eye(y * r + x, ray, hit, c.start(QueryType::formfactor))) continue;
        const SurfacePoint s = surfaces_.at(ray, hit);
        const bool back = glm::dot(s.nf, s.ng) < 0.0f;
        out.patch = mesh_.locate(scene_, hit.prim, back, s.p, hit.u, hit.v, hit.sub).patch;
        // cos_patch · cos_face / (π |p|²) · ΔA = (p·n) ΔA / (π |p|⁴).
        const double r2 = glm::dot(p, p);
        out.factor = float(double(glm::dot(p, n)) * pixel_area / (double(kPi) * r2 * r2));
      }
    });
    for (std::size_t k = 0; k < std::size_t(rows) * r; ++k)
      if (seen[k].patch != PrimPatches::kNone) row[seen[k].patch] += seen[k].factor;
  }
  for (const QueryCounters& c : local) counters += c;
}

}  // namespace cb
