// The counters of DESIGN.md: one name per counter everywhere (struct, JSON, tables, goldens),
// and the two stats policies that strategies are templated on. `NoStats` compiles every count
// away (timing runs); `CountStats` counts every test exactly (counting runs).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace cb {

// Order matters only inside this file; names are what is stable.
enum class Counter : uint8_t {
  // rays: traced, by why they were spawned. `shadow` and `light_sample` count one ray per light
  // (or light sample) per shaded point; `shadow_segment` counts each further segment of such a
  // ray, traced past a transmissive blocker; `formfactor` counts the visibility rays between
  // two radiosity patches; `cone` counts cone queries (scene/cone_query.hpp), each one query
  // like a ray.
  eye, eye_hit, shadow, reflection, refraction, light_sample, glossy, diffuse, shadow_segment,
  formfactor, cone,
  // tests: bounding volumes and traversal work
  bound_box, bound_sphere, node, leaf, empty_leaf, cell_step,
  // tests: exact ray/primitive tests and their hits. A test is counted by the kernel it runs:
  // prim_polygon is one whole-polygon test (all its triangles, through its own BVH when large),
  // prim_triangle one ray/triangle kernel call — a scene triangle's, or one triangle of a
  // polygon that a strategy indexes by triangle (bvh polygons=triangles; its rare hits on a
  // shared edge are then settled by one whole-polygon test, counted as prim_polygon).
  prim_sphere, prim_polygon, prim_triangle, prim_cone,
  hit_sphere, hit_polygon, hit_triangle, hit_cone,
  // tests: strategy-specific
  mailbox_skip, fragment, fallback,
  count_
};

inline constexpr std::size_t kCounterCount = static_cast<std::size_t>(Counter::count_);

struct CounterName {
  std::string_view group;  // "rays" or "tests"
  std::string_view name;
};

CounterName counter_name(Counter c);
bool counter_from_name(std::string_view name, Counter& out);

struct Counters {
  std::array<uint64_t, kCounterCount> value{};

  uint64_t& operator[](Counter c) { return value[static_cast<std::size_t>(c)]; }
  uint64_t operator[](Counter c) const { return value[static_cast<std::size_t>(c)]; }
  Counters& operator+=(const Counters& o) {
    for (std::size_t i = 0; i < kCounterCount; ++i) value[i] += o.value[i];
    return *this;
  }
  bool operator==(const Counters&) const = default;
  uint64_t prim_tests() const;  // sum of prim_* (Havran's N_IT numerator)
  uint64_t bound_tests() const;  // bound_box + bound_sphere
  uint64_t rays() const;        // every query of every type (cones too), shadow segments included
};

// {"rays": {...}, "tests": {...}}: every counter, zeros included, so files are comparable. The
// `tests` group also carries `bound` = bound_box + bound_sphere.
void to_json(nlohmann::json& j, const Counters& c);
void from_json(const nlohmann::json& j, Counters& c);

struct NoStats {
  static constexpr bool counting = false;
  constexpr void add(Counter, uint64_t = 1) {}
};

struct CountStats {
  static constexpr bool counting = true;
  Counters* counters;
  void add(Counter c, uint64_t n = 1) { (*counters)[c] += n; }
};

}  // namespace cb
