// Form factors by the hemicube (Cohen and Greenberg 1985): five faces of a unit cube around a
// patch's centre, each an image of R × R samples (the side faces' upper halves), whose eye rays
// go through the strategy's eye-ray path — the z-buffer strategy draws them from its item
// buffer, any other casts them — and whose visible patch collects the sample's delta form
// factor cos_i·cos_face / (π r²)·ΔA. A row F_i→j of one patch to every surface patch; area
// lights are not geometry, so their factors come from their own hemicubes by reciprocity. Each
// sample is a `formfactor` query.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/strategy.hpp"
#include "core/query_counters.hpp"
#include "radiosity/mesh.hpp"
#include "render/surface.hpp"

namespace cb {

class Hemicube {
 public:
  // Keeps references to all four; `resolution` samples across the top face (at least 2).
  Hemicube(const Scene& scene, const Mesh& mesh, const SurfaceGeometry& surfaces,
           const Strategy& strategy, uint32_t resolution, bool count);

  // Adds F_i→j for every surface patch j to `row` (as long as the mesh). Prepares the strategy's
  // eye rays for each face, so it must not run concurrently with itself on one strategy; the
  // face's samples are traced in parallel.
  void add_row(uint32_t i, std::vector<float>& row, QueryCounters& counters) const;

 private:
  const Scene& scene_;
  const Mesh& mesh_;
  const SurfaceGeometry& surfaces_;
  const Strategy& strategy_;
  uint32_t resolution_;
  bool count_;
};

}  // namespace cb
