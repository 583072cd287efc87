// The scene's primitives as the file describes them, one struct per type. Each primitive has
// a material and a sidedness; ids are assigned by Scene in input order.
#pragma once

#include <cstdint>

#include "core/math.hpp"

namespace cb {

enum class PrimType : uint8_t { sphere = 0, polygon = 1, triangle = 2, cone = 3 };
inline constexpr int kPrimTypeCount = 4;
const char* prim_type_name(PrimType t);

// Which side of a surface can be hit. NFF: opaque surfaces show only their front (outside);
// a negative radius shows only the inside; transmissive surfaces (and the SPD teapot) show both.
enum class Side : uint8_t { front = 0, back = 1, both = 2 };

struct Sphere {
  Vec3 center{0.0f};
  float radius = 1.0f;  // > 0; Side::back encodes NFF's negative radius
  uint32_t material = 0;
  Side side = Side::front;
};

// Planar polygon with any number of vertices (convex or concave), vertices counter-clockwise
// seen from the front. Its vertices live in Scene::polygon_vertices.
struct Polygon {
  uint32_t first_vertex = 0;
  uint32_t vertex_count = 0;
  uint32_t material = 0;
  Side side = Side::front;
};

// Triangle; with vertex normals it is a polygonal patch (smooth shading).
struct Triangle {
  Vec3 v[3]{};
  Vec3 n[3]{};
  bool has_normals = false;
  uint32_t material = 0;
  Side side = Side::front;
};

// NFF cone or cylinder without end caps, from base (radius base_radius) to apex.
struct Cone {
  Vec3 base{0.0f};
  float base_radius = 1.0f;
  Vec3 apex{0.0f, 0.0f, 1.0f};
  float apex_radius = 1.0f;
  uint32_t material = 0;
  Side side = Side::front;
};

struct PrimRef {
  PrimType type;
  uint32_t index;  // into the Scene array of that type
};

}  // namespace cb
