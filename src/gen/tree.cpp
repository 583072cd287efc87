// `tree`: a recursively branching tree of cones and spheres on a ground quad, after the idea of
// SPD's tree database (written from that idea, not from its code). Every branch is an open cone
// tapering from its parent's tip radius; a non-terminal branch ends in a joint sphere of its tip
// radius, from which grow a leader (nearly straight on, longer) and three laterals (45° out,
// 120° apart, turned 60° every other level); a terminal branch ends in a leaf sphere. Directions
// lean a little towards the sky, as real branches do. The sphere- and cone-heavy benchmark
// scene: with recursion depth s it has (4^(s+1)-1)/3 cones, as many spheres and one polygon.
//
// Only IEEE-exact arithmetic (products, sums, quotients and square roots; the angles' sines
// and cosines are square-root expressions), so every platform builds the same bits.
#include <cmath>

#include "gen/generator_kit.hpp"

namespace cb::gen {

namespace {

constexpr double kTrunkLength = 1.0;
constexpr double kTrunkRadius = 0.08;
constexpr double kTaper = 0.65;         // tip radius / base radius of every branch
constexpr double kLeaderLength = 0.75;  // child length / parent length
constexpr double kLateralLength = 0.6;
constexpr double kSkyward = 0.25;   // weight of +z added to each child direction
constexpr double kLeafSize = 0.45;  // leaf radius / terminal branch length

DVec3 unit(DVec3 v) { return v / std::sqrt(glm::dot(v, v)); }

// A branch's direction d and two unit vectors u, v completing a right-handed frame; children
// take their azimuths from u and v, carried down the tree so the pattern does not spin.
struct Frame {
  DVec3 d, u, v;
};

// The frame of a child growing along `d`, keeping the parent's u as nearly as possible.
Frame transported(const Frame& parent, DVec3 d) {
  DVec3 u = parent.u - glm::dot(parent.u, d) * d;
  const double len2 = glm::dot(u, u);
  if (len2 < 1e-12) {
    // u happens to lie along d: any perpendicular does (Duff et al.'s branch-free basis).
    const double sign = std::copysign(1.0, d.z), a = -1.0 / (sign + d.z);
    u = DVec3(1.0 + sign * d.x * d.x * a, sign * d.x * d.y * a, -sign * d.x);
  } else {
    u = u / std::sqrt(len2);
  }
  return {d, u, glm::cross(d, u)};
}

struct Grower {
  Scene& scene;
  uint32_t bark, leaf;
  // cos and sin of the leader's 15° and the laterals' 45° lean, and of the lateral azimuths.
  double c15, s15, c45, s60;

  void branch(DVec3 base, const Frame& f, double length, double radius, int levels_left,
              int level) {
    const DVec3 tip = base + length * f.d;
    const double tip_radius = radius * kTaper;
    scene.add(Cone{Vec3(base), float(radius), Vec3(tip), float(tip_radius), bark, Side::front});
    if (levels_left == 0) {
      scene.add(Sphere{Vec3(tip), float(kLeafSize * length), leaf, Side::front});
      return;
    }
    scene.add(Sphere{Vec3(tip), float(tip_radius), bark, Side::front});
    // Leader along azimuth 0 (u), laterals at 120° steps starting at 60° or 180°.
    grow(tip, f, c15, s15, 1.0, 0.0, length * kLeaderLength, tip_radius, levels_left, level);
    const double even = level % 2 == 0 ? 1.0 : -1.0;
    const double cos_az[3] = {0.5 * even, -1.0 * even, 0.5 * even};
    const double sin_az[3] = {s60 * even, 0.0, -s60 * even};
    for (int k = 0; k < 3; ++k)
      grow(tip, f, c45, c45, cos_az[k], sin_az[k], length * kLateralLength, tip_radius, levels_left,
           level);
  }

  void grow(DVec3 base, const Frame& f, double cos_lean, double sin_lean, double cos_az,
            double sin_az, double length, double radius, int levels_left, int level) {
    const DVec3 lean = cos_lean * f.d + sin_lean * (cos_az * f.u + sin_az * f.v);
    const DVec3 d = unit(lean + DVec3(0.0, 0.0, kSkyward));
    branch(base, transported(f, d), length, radius, levels_left - 1, level + 1);
  }
};

}  // namespace

Scene make_tree(const GeneratorOptions& o) {
  const int depth = int(integer_size(o, "tree", "recursion depth", 0, 9));
  Scene s;
  s.name = scene_name("tree", o, "cone", false);
  s.background = kSpdBackground;
  set_lights(s, {Vec3(10, 6, 12), Vec3(-8, 10, 9), Vec3(3, -10, 14)});
  const uint32_t ground =
      s.add_material(nff_material(Vec3(0.45f, 0.55f, 0.3f), 0.9f, 0.0f, 1.0f, 0, 1));
  const uint32_t bark =
      s.add_material(nff_material(Vec3(0.55f, 0.35f, 0.2f), 0.85f, 0.05f, 5.0f, 0, 1));
  const uint32_t leaf =
      s.add_material(nff_material(Vec3(0.3f, 0.65f, 0.2f), 0.7f, 0.3f, 20.0f, 0, 1));
  s.materials[ground].name = "ground";
  s.materials[bark].name = "bark";
  s.materials[leaf].name = "leaf";
  add_quad(s, Vec3(8, 8, 0), Vec3(-8, 8, 0), Vec3(-8, -8, 0), Vec3(8, -8, 0), ground);

  std::size_t per_kind = 0;  // (4^(depth+1)-1)/3 cones, as many spheres
  for (std::size_t k = 0, p = 1; k <= std::size_t(depth); ++k, p *= 4) per_kind += p;
  s.cones.reserve(per_kind);
  s.spheres.reserve(per_kind);
  s.prims.reserve(2 * per_kind + 1);
  const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
  Grower g{s, bark, leaf, (r6 + r2) / 4.0, (r6 - r2) / 4.0, r2 / 2.0, std::sqrt(3.0) / 2.0};
  g.branch(DVec3(0.0), Frame{DVec3(0, 0, 1), DVec3(1, 0, 0), DVec3(0, 1, 0)}, kTrunkLength,
           kTrunkRadius, depth, 0);

  Box3 crown;
  for (uint32_t id = 1; id < s.primitive_count(); ++id) crown.extend(s.bounds_of(id));
  s.camera = camera_framing(crown, Vec3(1.0f, 0.55f, 0.3f));
  return s;
}

}  // namespace cb::gen
