// `stadium`: Haines' "teapot in a stadium" — a dense object about 2 units across standing on the
// floor of a 200 x 200 x 50 room (floor and four walls facing inward). Nearly all primitives sit
// in a tiny part of the scene box, so uniform grids sized by the box get almost nothing from
// their cells; hierarchies cope.
#include "gen/generator_kit.hpp"

namespace cb::gen {

Scene make_stadium(const GeneratorOptions& o) {
  const int level = int(integer_size(o, "stadium", "density level", 1, 7));
  Scene s;
  s.name = scene_name("stadium", o, "sphere", false);
  s.background = kSpdBackground;
  s.camera = camera_looking_at(Vec3(4.2f, 2.6f, 2.4f), Box3{Vec3(-1.0f), Vec3(1.0f)});
  set_lights(s, {Vec3(4, 3, 2), Vec3(1, -4, 4), Vec3(-3, 1, 5)});
  const uint32_t object =
      s.add_material(nff_material(Vec3(1.0f, 0.9f, 0.7f), 0.5f, 0.5f, 3.0827f, 0, 1));
  const uint32_t floor =
      s.add_material(nff_material(Vec3(0.6f, 0.6f, 0.6f), 0.8f, 0.2f, 20.0f, 0, 1));
  const uint32_t walls = s.add_material(nff_material(Vec3(0.8f, 0.75f, 0.6f), 0.8f, 0, 1, 0, 1));
  s.materials[object].name = "object";
  s.materials[floor].name = "floor";
  s.materials[walls].name = "walls";

  const float half = 100.0f, ground = -0.5f, top = 49.5f;
  add_quad(s, Vec3(half, half, ground), Vec3(-half, half, ground), Vec3(-half, -half, ground),
           Vec3(half, -half, ground), floor);
  // Corners clockwise seen from above, so each wall's front faces into the room.
  const Vec3 corner[4] = {Vec3(half, half, 0), Vec3(half, -half, 0), Vec3(-half, -half, 0),
                          Vec3(-half, half, 0)};
  for (int i = 0; i < 4; ++i) {
    const Vec3 p = corner[i], q = corner[(i + 1) % 4];
    add_quad(s, Vec3(p.x, p.y, ground), Vec3(q.x, q.y, ground), Vec3(q.x, q.y, top),
             Vec3(p.x, p.y, top), walls);
  }
  if (o.primitive == "triangle")
    add_icosphere(s, Vec3(0.0f, 0.0f, 0.5f), 1.0f, level + 2, false, object);
  else
    add_sphereflake(s, DVec3(0.0), 0.5, level, object);
  return s;
}

}  // namespace cb::gen
