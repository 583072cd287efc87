#include "accel/common/cone_walk.hpp"

#include <algorithm>
#include <cmath>

#include "scene/primitive_set.hpp"

namespace cb {

namespace {

// Relative slack of the culling tests: far above double rounding of a few dozen operations,
// far below any gap that matters to culling.
constexpr double kSlack = 1e-9;

Box3 outward(const DVec3& lo, const DVec3& hi) {
  Box3 b;
  for (int a = 0; a < 3; ++a) {
    const double pad = kSlack * (std::fabs(lo[a]) + std::fabs(hi[a])) + 1e-30;
    b.lo[a] = std::nextafter(float(lo[a] - pad), -kInf);
    b.hi[a] = std::nextafter(float(hi[a] + pad), kInf);
  }
  return b;
}

// The axial extent of a box about the apex.
void axial_extent(const Box3& box, const ConeSpec& cone, double& lo, double& hi) {
  lo = hi = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double e0 = (double(box.lo[a]) - cone.apex[a]) * cone.axis[a];
    const double e1 = (double(box.hi[a]) - cone.apex[a]) * cone.axis[a];
    lo += std::min(e0, e1);
    hi += std::max(e0, e1);
  }
}

// The box of the solid between the discs at t0 and t1 (a disc of radius r across unit axis n
// reaches r sqrt(1 - n_a^2) along axis a), padded outward.
Box3 solid_box(const ConeSpec& c, double t0, double t1) {
  DVec3 lo(kInf), hi(-kInf);
  for (const double t : {t0, t1}) {
    const DVec3 centre = c.apex + t * c.axis;
    const double r = c.radius_at(t);
    for (int a = 0; a < 3; ++a) {
      const double reach = r * std::sqrt(std::max(0.0, 1.0 - c.axis[a] * c.axis[a]));
      lo[a] = std::min(lo[a], centre[a] - reach);
      hi[a] = std::max(hi[a], centre[a] + reach);
    }
  }
  return outward(lo, hi);
}

}  // namespace

Box3 PreparedCone::bounds_between(double t0, double t1) const {
  t0 = std::max(t0, query_.tmin), t1 = std::min(t1, query_.tmax);
  if (empty_ || !(t0 <= t1)) return Box3{};
  return solid_box(query_.cone, t0, t1);
}

PreparedCone::PreparedCone(const ConeQuery& query, const Box3& scene)
    : query_(checked_cone(query)) {
  const ConeSpec& c = query_.cone;
  double lo, hi;
  if (scene.empty()) {
    empty_ = true;
    return;
  }
  axial_extent(scene, c, lo, hi);
  query_.tmax = std::min(query_.tmax, hi + kSlack * (std::fabs(hi) + std::fabs(lo)) + 1e-30);
  if (!(query_.tmin <= query_.tmax)) {
    empty_ = true;
    return;
  }
  box_ = solid_box(c, query_.tmin, query_.tmax);
}

bool PreparedCone::overlaps(const Box3& box) const {
  if (empty_ || box.empty()) return false;
  for (int a = 0; a < 3; ++a)
    if (box.lo[a] > box_.hi[a] || box.hi[a] < box_.lo[a]) return false;
  double lo, hi;
  axial_extent(box, query_.cone, lo, hi);
  const double slack = kSlack * (std::fabs(lo) + std::fabs(hi)) + 1e-30;
  if (hi < query_.tmin - slack || lo > query_.tmax + slack) return false;
  const DVec3 blo(box.lo), bhi(box.hi);
  return cone_may_meet_ball(query_, 0.5 * (blo + bhi), 0.5 * glm::length(bhi - blo));
}

bool PreparedCone::overlaps_sphere(const Vec3& centre, float radius) const {
  if (empty_ || !(radius >= 0.0f)) return false;
  return cone_may_meet_ball(query_, DVec3(centre), double(radius));
}

void finish_cone(const PrimitiveSet& prims, const PreparedCone& cone,
                 std::vector<uint32_t>& candidates, std::vector<ConeFragment>& out,
                 Counters* counters) {
  out.clear();
  std::sort(candidates.begin(), candidates.end());
  const auto last = std::unique(candidates.begin(), candidates.end());
  if (counters) (*counters)[Counter::mailbox_skip] += uint64_t(candidates.end() - last);
  candidates.erase(last, candidates.end());
  for (const uint32_t id : candidates) {
    const PrimType type = prims.type(id);
    if (counters) (*counters)[detail::prim_counter(type)] += 1;
    ConeFragment f;
    if (!cone_fragment(prims, id, cone.query(), f)) continue;
    if (counters) (*counters)[detail::hit_counter(type)] += 1;
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), nearer_fragment);
}

}  // namespace cb
