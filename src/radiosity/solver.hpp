// Radiosity solvers on a mesh, in radiance (L = B / π) per colour channel:
//   L_i = E_i + ρ_i · Σ_j F_ij · L_j,   E_i = Le_i + ρ_i · (the point lights' term of patch i).
// Gauss–Seidel sweeps the full form-factor matrix (Cohen and Greenberg 1985) until no
// reflecting patch changes by more than the tolerance times the brightest reflecting one; progressive refinement (Cohen et al.
// 1988) shoots from the patch with the most unshot power, one row of couplings per shot, until
// the unshot power is below the tolerance times the emitted, and adds the ambient estimate of
// what is still unshot to the displayed result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accel/strategy.hpp"
#include "core/query_counters.hpp"
#include "radiosity/form_factors.hpp"
#include "radiosity/mesh.hpp"
#include "scene/scene.hpp"

namespace cb {

enum class SolverKind : uint8_t { automatic, gauss_seidel, progressive };
const char* solver_name(SolverKind k);
SolverKind solver_from_name(const std::string& name);  // UsageError naming --solver

struct SolveOptions {
  SolverKind kind = SolverKind::automatic;  // Gauss–Seidel when the matrix fits, else progressive
  double tolerance = 1e-3;
  uint32_t max_iterations = 500;   // Gauss–Seidel sweeps
  uint64_t max_shots = 0;          // progressive shots; 0 = 50 per patch
  uint64_t max_matrix_mb = 2048;   // the full matrix is refused past this
  bool ambient = true;             // progressive: display the ambient estimate
  bool count = true;               // the strategy's counting variant
  bool progress = true;            // shown only when stderr is a terminal
};
void check_solve_options(const SolveOptions& o);  // UsageError naming the flag

struct RadiosityResult {
  std::vector<Vec3> radiance;  // per patch, as displayed (progressive: with the ambient term)
  Vec3 ambient{0.0f};          // the ambient term included (progressive only)
  SolverKind solver = SolverKind::gauss_seidel;
  uint64_t iterations = 0;     // sweeps or shots
  // Gauss–Seidel: max |L - E - ρFL| / max L over the reflecting patches; progressive: unshot /
  // emitted power.
  double residual = 0.0;
  bool converged = false;
  double form_factor_ms = 0.0, solve_ms = 0.0;
  QueryCounters counters;      // formfactor and shadow queries, with their tests when counting
};

// Throws InputError for a scene with nothing to light it or nothing diffuse, and UsageError when
// Gauss–Seidel is asked for a matrix past max_matrix_mb (naming progressive as the way) or the
// iteration diverges (naming --rays).
RadiosityResult solve_radiosity(const Scene& scene, const Mesh& mesh, const Strategy& strategy,
                                const FormFactorOptions& ff, const SolveOptions& options);

}  // namespace cb
