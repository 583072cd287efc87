// `uniform`: N spheres or triangles at uniformly random points of [-1,1]^3, sized so they fill
// about 10% of the box whatever N is — the baseline density sweep, where grids do well.
#include "gen/scatter.hpp"

namespace cb::gen {

Scene make_uniform(const GeneratorOptions& o) {
  const std::size_t n = integer_size(o, "uniform", "number of primitives", 1, 20'000'000);
  Scatter s("uniform", o, n);
  SplitMix64 rng(o.seed);
  const double size = scatter_radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DVec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    s.add(rng, p, size);
  }
  return std::move(s.scene);
}

}  // namespace cb::gen
