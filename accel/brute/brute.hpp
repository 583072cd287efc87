// Brute force: every ray tests every primitive. The reference all strategies are checked against.
#pragma once

#include "accel/registry.hpp"

namespace cb {

class BruteForce final : public StrategyBase<BruteForce> {
 public:
  explicit BruteForce(const PrimitiveSet& prims) : prims_(prims) {}

  template <class Stats>
  bool closest(const PreparedRay& r, Hit& hit, Stats& stats) const {
    bool found = false;
    for (uint32_t id = 0; id < prims_.size(); ++id) found |= prims_.intersect(id, r, hit, stats);
    return found;
  }
  template <class Stats>
  bool any(const PreparedRay& r, Stats& stats) const {
    for (uint32_t id = 0; id < prims_.size(); ++id)
      if (prims_.occludes(id, r, stats)) return true;
    return false;
  }

  const PrimitiveSet& primitives() const { return prims_; }
  template <class Stats>
  void cone_candidates(const PreparedCone&, std::vector<uint32_t>& ids, Stats&) const {
    ids.resize(prims_.size());
    for (uint32_t id = 0; id < prims_.size(); ++id) ids[id] = id;
  }

  nlohmann::json info() const override;

 private:
  const PrimitiveSet& prims_;
};

StrategyEntry brute_entry();

}  // namespace cb
