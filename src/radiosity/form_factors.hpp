// Form factors by ray casting through a culling strategy. The coupling G_ij = A_i·F_ij =
// A_j·F_ji of two patches is estimated from k stratified samples: a point x on one patch, and
// where the other is planar, its exact point-to-polygon factor from x (Lambert's contour
// integral over the polygon clipped to x's hemisphere, as Baum, Rushmeier and Winget 1989 use
// it) scaled by the visibility of one ray from x to a point of it; between two curved cells,
// point pairs weighted by Wallace et al.'s (1989) disc approximation cos·cos / (π r² + ΔA),
// ΔA = (A_i + A_j) / 2k, which stays bounded where cells meet. Each visibility ray is a
// `formfactor` query. One estimate serves both directions, so the factors keep reciprocity
// exactly. Point lights reach a patch by shadow rays from k points on it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/query_counters.hpp"
#include "radiosity/mesh.hpp"
#include "render/direct_light.hpp"

namespace cb {

// Samples per pair at most: a pair's samples are held at once.
inline constexpr uint32_t kMaxRays = 1u << 16;

struct FormFactorOptions {
  uint32_t rays = 16;     // ray casting: samples (visibility rays at most) per patch pair
  uint32_t hemicube = 0;  // > 0: form factors by hemicubes of this resolution instead
};
void check_form_factor_options(const FormFactorOptions& o);  // UsageError naming the flag

class PatchCoupling {
 public:
  // Keeps references to all three.
  PatchCoupling(const Mesh& mesh, const ShadowContext& shadows, const FormFactorOptions& o);

  // G_ij, its rays traced from the sampled patch: the lower index, unless only that one is
  // planar (one-sided surfaces hide only from their back, so the direction can matter).
  double coupling(uint32_t i, uint32_t j, QueryCounters& counters) const;
  // Mean over k points of patch i of Σ_lights S·f_att·Ip·cos: with ρ it is the radiance the
  // point lights give the patch (the Whitted and path tracers' kd·C·Ip·f_att·(N·L)).
  Vec3 point_light_term(uint32_t i, std::span<const PointLight> lights, bool shadows,
                        QueryCounters& counters) const;
  uint32_t rays() const { return options_.rays; }
  float area(uint32_t i) const { return mesh_.patches[i].area; }

 private:
  const Mesh& mesh_;
  const ShadowContext& shadows_;
  FormFactorOptions options_;
};

// One sample of a patch pair: the point it starts from, the point it aims at (off the target's
// surface, toward `from`), and the point-to-patch factor its visibility scales. `ray` is false
// where the aimed-at point lies behind `from`'s plane (the target straddles it; its clipped part
// is integrated exactly and taken as seen).
struct PairSample {
  PatchPoint from;
  Vec3 target{0.0f};
  double weight = 0.0;
  bool ray = true;
};
// Fills `out` with pair (i, j)'s samples out of k (those that carry weight) and returns the
// area of the patch they start from: G_ij = area · Σ weight · visibility / k.
double pair_samples(const Mesh& mesh, uint32_t i, uint32_t j, uint32_t k,
                    std::vector<PairSample>& out);
// The visibility ray of a sample, as a shadow ray toward its target.
Ray pair_ray(const PairSample& s);

// The factor from a differential area at `x` (unit normal `n`) to a planar polygon.
double point_to_polygon(DVec3 x, DVec3 n, std::span<const DVec3> polygon);

// The full matrix F (row i: F_ij = G_ij / A_i), patches × patches floats, in parallel; counters
// summed over threads (the same on any thread count).
std::vector<float> form_factor_matrix(const PatchCoupling& coupling, std::size_t patches,
                                      QueryCounters& counters, bool progress);

}  // namespace cb
