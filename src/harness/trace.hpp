// Tracing one workload through one strategy, the two passes of DESIGN.md rule 1: the timing
// pass uses the non-counting batch calls, the counting pass the counting ones with one Counters
// per thread summed at the end. Both split the rays into fixed chunks run on `threads` threads
// (oneTBB); counts are sums, so they do not depend on the thread count or the schedule.
// Render workloads (whitted, spd) run the renderer instead, in its timing or counting variant.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/render_settings.hpp"
#include "scene/scene.hpp"
#include "accel/strategy.hpp"
#include "core/query_counters.hpp"

namespace cb {

enum class Query : uint8_t { closest, any, cone };

// The rays of one workload on one scene, with the reference answers every strategy must give.
struct RaySet {
  std::string name;
  Query query = Query::closest;
  Counter ray_type = Counter::eye;
  std::vector<Ray> rays;
  std::vector<Hit> expected_hits;        // Query::closest
  std::vector<uint8_t> expected_blocked;  // Query::any
  std::vector<ConeQuery> cones;           // Query::cone, with their answers
  std::vector<std::vector<ConeFragment>> expected_fragments;
  // Render workloads: the settings, the scene, and the reference render's ray counters (the
  // renderer spawns rays from hits, so every exact strategy traces exactly these rays).
  std::optional<RenderSettings> render;
  const Scene* scene = nullptr;
  Counters expected_rays;

  uint64_t ray_count() const {
    return render ? expected_rays.rays() : query == Query::cone ? cones.size() : rays.size();
  }
};

struct TraceBuffers {
  std::vector<Hit> hits;
  std::vector<uint8_t> blocked;
  std::vector<std::vector<ConeFragment>> fragments;
  Counters render_counters;  // render workloads: the last render's counters
  QueryCounters render_by_query;  // and the same split by query type
};

// One timing pass into `out` (resized as needed).
void trace_timed(const Strategy& s, const RaySet& rays, int threads, TraceBuffers& out);

// Counting pass: the strategy's counters plus the ray counters (`ray_type`, and `eye_hit` for
// eye rays), summed over threads.
Counters trace_counted(const Strategy& s, const RaySet& rays, int threads, TraceBuffers& out);

// Rays whose answer differs from the reference. `prim`: another primitive (or none) for closest
// hits, the other answer for occlusion, another set of primitives for cones, and for renders
// the summed difference of the ray counters; `t`: the same primitive at a different distance,
// or for cones the same primitives with another coverage or depth (an exact strategy has
// neither; Embree, not exact, has t differences in the last bits).
struct Mismatches {
  uint64_t prim = 0, t = 0;
  // The first ray that differs, for finding the defect: {"ray" (index), "org", "dir", "tmin",
  // "tmax", "got", "expected"}, floats exact; null if none.
  nlohmann::json first;
};
Mismatches count_mismatches(const RaySet& rays, const TraceBuffers& out);

}  // namespace cb
