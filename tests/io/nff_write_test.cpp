// NFF writer: parse -> write -> parse gives bit-identical geometry, materials, lights and
// camera (SPD files and a hand-made scene), and the header lists what NFF cannot express.
#include <gtest/gtest.h>

#include "io/nff.hpp"
#include "io/scene_io.hpp"
#include "scene_compare.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

TEST(NffWrite, SpdFilesRoundTripBitExactly) {
  CB_REQUIRE_SPD(spd);
  for (const char* f : {"balls-s3.nff", "gears-s2.nff", "mount-s4.nff", "rings-s3.nff",
                        "teapot-s3.nff", "tetra-s4.nff", "teapot-s1.nff"}) {
    SCOPED_TRACE(f);
    const Scene a = load_scene(spd / f);
    const std::string text = write_nff(a);
    const Scene b = parse_nff(text, "rewritten.nff");
    test::expect_same_scene(a, b, test::Fields::nff);
    // Nothing of an NFF scene is lost by writing it as NFF.
    EXPECT_EQ(text.find("dropped"), std::string::npos) << text.substr(0, 400);
  }
}

TEST(NffWrite, HandMadeSceneRoundTrips) {
  const std::string text =
      "b 0.1 0.2 0.30000001\n"
      "v\nfrom 1.0000001 -5 0.1\nat 0 0 0\nup 0 0.1 1\nangle 33.3\nhither 0.001\n"
      "resolution 320 200\n"
      "l 1 2 3 0.5 0.5 0.5\nl -1 2 3 1 1 1\n"
      "f 0.9 0.8 0.7 0.6 0.4 3.0827 0 0\n"
      "s 0 0 0 1e-7\ns 0 0 1 -0.3\n"
      "c 0 0 0 1 0 0 2 0\nc 5 0 0 -1 5 0 2 -0.5\n"
      "f 1 1 1 0.1 0.1 101.148 0.9 1.5\n"
      "s 3 3 3 1\nc 0 3 0 1 0 3 2 1\n"
      "p 5\n0 0 0\n2 0 0\n2 2 0\n1 0.5 0\n0 2 0\n"
      "pp 3\n0 0 0 -0 0 1\n1 0 0 0 0 1\n0 1 0 0 0.6 0.8\n"
      "f 0.9 0.8 0.7 0.6 0.4 3.0827 0 0\n"
      "p 3\n0 0 7\n1 0 7\n0 1 7\n";
  const Scene a = parse_nff(text, "hand.nff");
  const Scene b = parse_nff(write_nff(a), "rewritten.nff");
  test::expect_same_scene(a, b, test::Fields::nff);
  EXPECT_EQ(a.lights[0].color, Vec3(0.5f));
  EXPECT_EQ(a.materials.size(), 2u);
}

TEST(NffWrite, HeaderListsWhatNffCannotSay) {
  Scene s;
  s.materials.push_back(Material{});
  s.materials[0].emission = Vec3(1.0f);  // and ka = 0, which NFF reloads as 1
  Triangle t;
  t.v[1] = Vec3(1, 0, 0);
  t.v[2] = Vec3(0, 1, 0);
  s.add(t);
  s.area_lights.push_back(AreaLight{});
  s.motions.push_back(Motion{0, Vec3(1, 0, 0)});
  s.camera.aperture = 0.1f;
  const std::string text = write_nff(s);
  for (const char* what : {"area lights (1)", "motion (1)", "aperture", "material fields",
                           "triangles without normals", "ambient"})
    EXPECT_NE(text.find(what), std::string::npos) << what << "\n" << text;
  // The output is still a valid NFF scene.
  const Scene b = parse_nff(text, "lossy.nff");
  EXPECT_EQ(b.polygons.size(), 1u);
}

}  // namespace
}  // namespace cb
