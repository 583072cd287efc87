// The item buffer of Weghorst, Hooper & Greenberg (1984), made exact: per eye-ray sample, the
// candidate primitive with the lowest depth bound and a lower bound on the depth of every other
// primitive that might be hit there. Built once per camera by scan conversion.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/ray.hpp"
#include "scene/camera.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

// "exact": triangles and polygons by edge functions with the top-left fill rule, spheres and
// cones by their projected bounds with the exact test at every sample there; "conservative":
// every primitive by its projected bounds with the exact test at every sample there.
enum class Coverage { exact, conservative };
Coverage coverage_from(const std::string& name);  // throws UsageError

struct ItemSample {
  uint32_t best = kNoPrim;  // candidate: no primitive can be hit here when kNoPrim
  float best_lo = kInf;     // its depth lower bound (its exact t when an exact test found it)
  float best_hi = kInf;     // and upper bound, should it be hit (rasterising uses it to cull)
  float other_lo = kInf;    // lower bound on the eye-ray t of every other primitive
  uint32_t fragments = 0;   // fragments rasterised into this sample
};

struct ItemBufferFigures {
  uint64_t fragments = 0;     // all fragments written
  uint64_t exact_tests = 0;   // ray/primitive tests done while rasterising (band, spheres, cones)
  uint64_t depth_culled = 0; // exact tests skipped: the box lies behind the sample's candidate
  uint64_t whole_grid = 0;    // primitives too close to the eye to be bounded: tested everywhere
  uint64_t kernel_prims = 0;  // triangles/polygons rasterised by exact tests (near plane, grazing)
};

class ItemBuffer {
 public:
  ItemBuffer(const PrimitiveSet& prims, const CameraFrame& frame, Coverage coverage);

  const CameraFrame& frame() const { return frame_; }
  std::size_t size() const { return samples_.size(); }
  const ItemSample& at(std::size_t sample) const { return samples_[sample]; }
  const ItemBufferFigures& figures() const { return figures_; }
  std::size_t bytes() const { return samples_.size() * sizeof(ItemSample); }

 private:
  CameraFrame frame_;
  std::vector<ItemSample> samples_;
  ItemBufferFigures figures_;
};

}  // namespace cb
