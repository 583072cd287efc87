// Vector math for cullbench: GLM types under short names, plus the few helpers every module
// needs. Geometry and rays are float32 (as in Embree and pbrt); doubles appear only in
// reference code and in the rare exact fallbacks.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace cb {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using DVec3 = glm::dvec3;

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kPi = 3.14159265358979323846f;

// pbrt's gamma(n): a bound on the relative error of n successive float operations.
inline constexpr float gamma_bound(int n) {
  constexpr float eps = std::numeric_limits<float>::epsilon() * 0.5f;
  return (n * eps) / (1 - n * eps);
}

inline float max_component(Vec3 v) { return std::fmax(v.x, std::fmax(v.y, v.z)); }
inline float min_component(Vec3 v) { return std::fmin(v.x, std::fmin(v.y, v.z)); }
inline int max_dimension(Vec3 v) { return v.x > v.y ? (v.x > v.z ? 0 : 2) : (v.y > v.z ? 1 : 2); }
inline bool is_finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline float luminance(Vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace cb
