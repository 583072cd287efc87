// Pixel jitter and the thin-lens model of camera_sample.hpp.
#include "render/camera_sample.hpp"

#include "core/rng.hpp"
#include "render/sampling.hpp"

namespace cb {

namespace {
enum : uint32_t { kPurposePixel = 1, kPurposeLens = 2 };
}

Ray camera_ray(const CameraFrame& frame, const Camera& camera, bool lens, const PixelSample& ps) {
  Vec2 film(0.5f);
  if (ps.count > 1) {
    Rng rng(RngKey{ps.pixel, ps.index, 0, kPurposePixel});
    const Vec2 jitter(rng.uniform(), rng.uniform());
    film = stratified(ps.index, ps.count, jitter);
  }
  Ray r = frame.eye_ray(float(ps.x) + film.x - 0.5f, float(ps.y) + film.y - 0.5f);
  if (!lens) return r;
  Rng rng(RngKey{ps.pixel, ps.index, 0, kPurposeLens});
  const Vec2 jitter(rng.uniform(), rng.uniform());
  // Lens strata shuffled per pixel so they do not line up with the film strata.
  const Vec2 u =
      ps.count > 1 ? shuffled_stratum(ps.index, ps.count, ps.pixel * 2654435761u, jitter) : jitter;
  const Vec2 disk = 0.5f * camera.aperture * concentric_disk(u);
  const float focus =
      camera.focal_distance > 0.0f ? camera.focal_distance : glm::length(camera.at - camera.from);
  const Vec3 target = r.org + r.dir * (focus / glm::dot(r.dir, frame.forward));
  r.org = frame.origin + disk.x * frame.right + disk.y * frame.up;
  r.dir = glm::normalize(target - r.org);
  r.tmin = frame.hither / glm::dot(r.dir, frame.forward);
  return r;
}

}  // namespace cb
