// Stratification, the storage-free permutation and the direction warps of sampling.hpp.
#include "render/sampling.hpp"

#include <algorithm>
#include <cmath>

namespace cb {

StrataGrid::StrataGrid(uint32_t n) {
  n = std::max(n, 1u);
  uint32_t c = uint32_t(std::sqrt(double(n)));
  while (c > 1 && n % c != 0) --c;
  cols = std::max(c, 1u);
  rows = n / cols;
}

Vec2 stratified(uint32_t stratum, uint32_t n, Vec2 jitter) {
  const StrataGrid g(n);
  const uint32_t cx = stratum % g.cols, cy = (stratum / g.cols) % g.rows;
  // Clamped below 1: (c + j) / cols can round up to 1 for j just below 1.
  const auto cell = [](uint32_t c, float j, uint32_t m) {
    return std::min((float(c) + j) / float(m), 0x1.fffffep-1f);
  };
  return {cell(cx, jitter.x, g.cols), cell(cy, jitter.y, g.rows)};
}

uint32_t permute_index(uint32_t i, uint32_t n, uint32_t seed) {
  if (n <= 1) return 0;
  uint32_t mask = n - 1;
  for (int s = 1; s < 32; s <<= 1) mask |= mask >> s;
  const uint32_t a = (seed * 2u + 1u) * 0x2C1B3C6Du, b = seed >> 3;
  do {
    // Each step is a bijection of [0, mask]: xor, odd multiply, add, xor-shift right.
    i = (i ^ (seed & mask)) & mask;
    i = (i * (a | 1u)) & mask;
    i = (i + b) & mask;
    i ^= i >> 3;
    i = (i * 0x9E3779B1u) & mask;
    i ^= i >> 5;
  } while (i >= n);
  return i;
}

Vec2 concentric_disk(Vec2 u) {
  const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return {0.0f, 0.0f};
  float r, phi;
  if (std::fabs(a) > std::fabs(b)) {
    r = a;
    phi = (kPi / 4.0f) * (b / a);
  } else {
    r = b;
    phi = (kPi / 2.0f) - (kPi / 4.0f) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

Frame::Frame(Vec3 z_axis) : z(z_axis) {
  // A helper axis far from z (the coordinate axis of its smallest component).
  const Vec3 a = std::fabs(z.x) < 0.5f ? Vec3(1, 0, 0)
                                       : (std::fabs(z.y) < 0.5f ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  x = glm::normalize(glm::cross(a, z));
  y = glm::cross(z, x);
}

Vec3 sample_phong_lobe(Vec3 axis, float exponent, Vec2 u) {
  const float cos_a = std::pow(1.0f - u.x, 1.0f / (exponent + 1.0f));  // 1-u: never 0^(...)
  const float sin_a = std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a));
  const float phi = 2.0f * kPi * u.y;
  return Frame(axis).to_world({sin_a * std::cos(phi), sin_a * std::sin(phi), cos_a});
}

float phong_lobe_pdf(float cos_to_axis, float exponent) {
  if (!(cos_to_axis > 0.0f)) return 0.0f;
  return (exponent + 1.0f) / (2.0f * kPi) * std::pow(cos_to_axis, exponent);
}

Vec3 sample_uniform_hemisphere(Vec3 n, Vec2 u) {
  const float cos_a = 1.0f - u.x;
  const float sin_a = std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a));
  const float phi = 2.0f * kPi * u.y;
  return Frame(n).to_world({sin_a * std::cos(phi), sin_a * std::sin(phi), cos_a});
}

LobeSample sample_lobe(Vec3 axis, Vec3 side, float exponent, bool uniform, Vec2 u) {
  LobeSample out;
  if (uniform) {
    out.dir = sample_uniform_hemisphere(side, u);
    const float c = glm::dot(out.dir, axis);
    out.weight = c > 0.0f ? (exponent + 1.0f) * std::pow(c, exponent) : 0.0f;
  } else {
    out.dir = sample_phong_lobe(axis, exponent, u);
    out.weight = glm::dot(out.dir, side) > 0.0f ? 1.0f : 0.0f;
  }
  return out;
}

}  // namespace cb
