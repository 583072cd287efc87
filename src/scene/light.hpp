// Light sources: point lights with optional distance attenuation, and area lights (rectangle,
// disk, sphere) that distributed ray tracing samples.
#pragma once

#include "core/math.hpp"

namespace cb {

struct PointLight {
  Vec3 position{0.0f};
  Vec3 color{1.0f};  // intensity Ip per channel
  // f_att = min(1, 1 / (c0 + c1·d + c2·d²)); all zero = no attenuation (f_att = 1).
  Vec3 attenuation{0.0f};

  float f_att(float distance) const {
    const float denom = attenuation.x + attenuation.y * distance +
                        attenuation.z * distance * distance;
    return denom > 0.0f ? std::fmin(1.0f, 1.0f / denom) : 1.0f;
  }
};

enum class AreaShape : uint8_t { rectangle, disk, sphere };

struct AreaLight {
  AreaShape shape = AreaShape::rectangle;
  Vec3 position{0.0f};  // rectangle: a corner; disk, sphere: the centre
  Vec3 u{1.0f, 0.0f, 0.0f}, v{0.0f, 1.0f, 0.0f};  // rectangle: edge vectors
  Vec3 normal{0.0f, 0.0f, -1.0f};                // disk: facing direction
  float radius = 1.0f;                           // disk, sphere
  Vec3 color{1.0f};                              // emitted radiance
  int samples = 16;                              // light samples per shading point
};

}  // namespace cb
