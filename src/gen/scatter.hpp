// The common part of the `uniform` and `clustered` generators: a scene frame (camera on the box
// [-1,1]^3, three lights, a palette of diffuse, plastic, mirror and glass materials) and one
// random sphere or triangle of a given size at a given point.
#pragma once

#include "gen/generator_kit.hpp"
#include "gen/random.hpp"

namespace cb::gen {

enum class ScatterKind { sphere, triangle };

struct Scatter {
  Scene scene;
  ScatterKind kind;
  uint32_t palette[4];  // material ids: matte, plastic, mirror, glass

  // `name` is the generator's; `n` the number of primitives to come (reserved).
  Scatter(const char* name, const GeneratorOptions& o, std::size_t n);

  // A sphere of radius `size`, or a non-degenerate triangle with vertices within `size` of
  // `center`, with a random palette material.
  void add(SplitMix64& rng, DVec3 center, double size);
};

// Sphere radius (and triangle reach) that keeps n primitives at about 10% of the volume of
// [-1,1]^3: n·(4/3)π·r³ = 0.8.
double scatter_radius(std::size_t n);

// The cube root with only IEEE-exact operations (Newton's method, a fixed iteration count), so
// generated sizes do not depend on the platform's libm; a > 0.
double portable_cbrt(double a);

}  // namespace cb::gen
