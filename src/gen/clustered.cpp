// `clustered`: N spheres or triangles in about N^(1/3) Gaussian clusters of unequal population
// and spread — dense clumps in empty space, where uniform subdivision wastes its cells.
#include <vector>

#include "gen/scatter.hpp"

namespace cb::gen {

Scene make_clustered(const GeneratorOptions& o) {
  const std::size_t n = integer_size(o, "clustered", "number of primitives", 1, 20'000'000);
  Scatter s("clustered", o, n);
  SplitMix64 rng(o.seed);
  const std::size_t k = std::max<std::size_t>(1, std::size_t(portable_cbrt(double(n)) + 0.5));
  struct Cluster {
    DVec3 center;
    double sigma;
  };
  std::vector<Cluster> clusters(k);
  for (Cluster& c : clusters) {
    c.center = DVec3(rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8));
    c.sigma = rng.uniform(0.03, 0.15);
  }
  // Half the uniform size: the clusters are far denser than the box on average.
  const double size = 0.5 * scatter_radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    // u² skews the choice towards the first clusters: populations differ by a factor ~ k.
    const double u = rng.uniform();
    const Cluster& c = clusters[std::min(k - 1, std::size_t(u * u * double(k)))];
    const DVec3 p = c.center + c.sigma * DVec3(rng.gaussian(), rng.gaussian(), rng.gaussian());
    s.add(rng, p, size);
  }
  return std::move(s.scene);
}

}  // namespace cb::gen
