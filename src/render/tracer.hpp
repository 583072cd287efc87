// A strategy with the choice between its counting and its timing variant: every integrator
// traces through one, so the choice is made in one place.
#pragma once

#include "accel/strategy.hpp"
#include "core/stats.hpp"

namespace cb {

struct Tracer {
  const Strategy& strategy;
  bool count;
  bool intersect(const Ray& r, Hit& h, Counters& c) const {
    return count ? strategy.intersect(r, h, c) : strategy.intersect(r, h);
  }
  bool occluded(const Ray& r, Counters& c) const {
    return count ? strategy.occluded(r, c) : strategy.occluded(r);
  }
  void cone(const ConeQuery& q, std::vector<ConeFragment>& out, Counters& c) const {
    count ? strategy.cone(q, out, c) : strategy.cone(q, out);
  }
  // An eye ray that is sample `sample` of the grid announced by Strategy::prepare_eye_rays.
  bool intersect_eye(uint32_t sample, const Ray& r, Hit& h, Counters& c) const {
    return count ? strategy.intersect_eye(sample, r, h, c) : strategy.intersect_eye(sample, r, h);
  }
};

}  // namespace cb
