// The generator table and dispatch: every listed generator runs for every primitive kind it
// offers and yields a well-formed, renderable scene; bad names, kinds and sizes are UsageErrors;
// the same options give the same scene bit for bit, here and on every other platform (golden
// fingerprints).
#include "gen/generators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "core/error.hpp"
#include "io/json_scene.hpp"
#include "scene_compare.hpp"

namespace cb {
namespace {

// A small size every generator accepts.
double small_size(const std::string& name) {
  if (name == "uniform" || name == "clustered" || name == "terrain") return 200;
  return name == "icosphere" || name == "cube-mesh" ? 3 : 2;
}

std::string error_of(const std::string& name, const GeneratorOptions& o) {
  try {
    generate(name, o);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Generators, ListHasTheIssuesGeneratorsOnceEach) {
  std::set<std::string> names;
  for (const GeneratorInfo& g : generator_list()) {
    EXPECT_TRUE(names.insert(g.name).second) << g.name;
    EXPECT_FALSE(g.description.empty());
    EXPECT_FALSE(g.size_meaning.empty());
    EXPECT_FALSE(g.primitives.empty());
  }
  for (const char* required : {"balls", "tetra", "uniform", "clustered", "stadium", "terrain",
                               "icosphere", "cube-mesh", "tree"})
    EXPECT_EQ(names.count(required), 1u) << required;
}

// Everything a renderer needs is there and consistent.
void expect_well_formed(const Scene& s, const std::string& generator) {
  EXPECT_EQ(s.name.rfind(generator + "-", 0), 0u) << s.name;
  ASSERT_GT(s.primitive_count(), 0u);
  ASSERT_FALSE(s.lights.empty());
  const float intensity = std::sqrt(float(s.lights.size())) / (2.0f * float(s.lights.size()));
  for (const PointLight& l : s.lights) EXPECT_FLOAT_EQ(l.color.x, intensity);
  EXPECT_FLOAT_EQ(s.ambient.x, intensity);
  const Vec3 forward = s.camera.at - s.camera.from;
  ASSERT_GT(glm::length(forward), 0.0f);
  EXPECT_GT(glm::length(glm::cross(forward, s.camera.up)), 0.0f);  // up not along the view
  // The camera looks at the bulk of the primitives (a room's walls may be behind it): their
  // mean centre lies inside the view cone.
  DVec3 mean(0.0);
  for (uint32_t i = 0; i < s.primitive_count(); ++i) mean += DVec3(s.bounds_of(i).center());
  const Vec3 to_mean = Vec3(mean / double(s.primitive_count())) - s.camera.from;
  EXPECT_GT(glm::dot(glm::normalize(to_mean), glm::normalize(forward)),
            std::cos(glm::radians(s.camera.fov_deg * 0.5f)));
  for (uint32_t i = 0; i < s.primitive_count(); ++i) {
    ASSERT_LT(s.material_of(i), s.materials.size());
    const Material& m = s.materials[s.material_of(i)];
    // The NFF reader's rule: transmissive surfaces and patches are two-sided.
    const bool patch =
        s.prims[i].type == PrimType::triangle && s.triangles[s.prims[i].index].has_normals;
    ASSERT_EQ(s.side_of(i), m.kt > 0 || patch ? Side::both : Side::front) << "primitive " << i;
    const Box3 b = s.bounds_of(i);
    ASSERT_TRUE(is_finite(b.lo) && is_finite(b.hi)) << "primitive " << i;
  }
}

TEST(Generators, EveryGeneratorAndKindMakesAWellFormedScene) {
  for (const GeneratorInfo& g : generator_list())
    for (const std::string& kind : g.primitives) {
      SCOPED_TRACE(g.name + " " + kind);
      expect_well_formed(generate(g.name, {.size = small_size(g.name), .primitive = kind}), g.name);
    }
}

TEST(Generators, EmptyPrimitiveMeansTheFirstListed) {
  for (const GeneratorInfo& g : generator_list()) {
    const double size = small_size(g.name);
    EXPECT_EQ(
        test::Fingerprint(generate(g.name, {.size = size})).value(),
        test::Fingerprint(generate(g.name, {.size = size, .primitive = g.primitives[0]})).value())
        << g.name;
  }
}

TEST(Generators, SameOptionsSameSceneBitForBit) {
  for (const GeneratorInfo& g : generator_list()) {
    const GeneratorOptions o{.size = small_size(g.name), .seed = 77};
    EXPECT_EQ(test::Fingerprint(generate(g.name, o)).value(),
              test::Fingerprint(generate(g.name, o)).value())
        << g.name;
  }
}

// Fingerprints of the default scenes at small sizes, taken on x86-64 / GCC 12. The generators use
// only IEEE-exact arithmetic (no libm transcendental functions, no std:: distributions), so
// any platform must reproduce them; a deliberate change to a generator updates this table (the
// failure message prints the new value).
TEST(Generators, GoldenFingerprints) {
  const std::pair<const char*, uint64_t> golden[] = {
      {"balls", 0x161b46a78526fe9bull},     {"tetra", 0x29943daf101ce2c1ull},
      {"uniform", 0x877da379a36a2a98ull},   {"clustered", 0x7b8648035cf476e2ull},
      {"stadium", 0x3d9c1fadcdef19d7ull},   {"terrain", 0x17ac301caa2b4811ull},
      {"icosphere", 0x1b1834503bed09e6ull}, {"cube-mesh", 0xf1cebd31dfe15d05ull},
      {"tree", 0x2efb76221a8b0035ull},
  };
  for (const auto& [name, expected] : golden) {
    const uint64_t actual = test::Fingerprint(generate(name, {.size = small_size(name)})).value();
    EXPECT_EQ(actual, expected) << name << ": 0x" << std::hex << actual << "ull";
  }
}

// `cullbench gen -o x.json` must lose nothing: the native format carries every generated field.
TEST(Generators, EveryGeneratedSceneSurvivesTheJsonFormat) {
  for (const GeneratorInfo& g : generator_list())
    for (const std::string& kind : g.primitives) {
      const Scene s = generate(g.name, {.size = small_size(g.name), .primitive = kind});
      Scene back = parse_json_scene(write_json_scene(s), s.name + ".json");
      back.name = s.name;  // a loaded scene is named after its file, not by the file
      EXPECT_EQ(test::Fingerprint(back).value(), test::Fingerprint(s).value()) << s.name;
    }
}

TEST(Generators, UnknownNameListsTheKnownOnes) {
  const std::string e = error_of("ballz", {});
  EXPECT_NE(e.find("unknown generator 'ballz'"), std::string::npos) << e;
  EXPECT_NE(e.find("balls, tetra"), std::string::npos) << e;
}

TEST(Generators, UnknownPrimitiveListsTheOfferedOnes) {
  const std::string e = error_of("balls", {.size = 1, .primitive = "triangle"});
  EXPECT_EQ(e, "gen balls: unknown primitive kind 'triangle' (offers: sphere)");
  EXPECT_NE(error_of("uniform", {.size = 5, .primitive = "cone"}), "");
}

TEST(Generators, NonFiniteAndFractionalSizesAreRejectedEverywhere) {
  for (const GeneratorInfo& g : generator_list())
    for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity(), -1.0, 2.5, 1e12}) {
      const std::string e = error_of(g.name, {.size = bad});
      EXPECT_NE(e.find("gen " + g.name + ": size"), std::string::npos) << g.name << " " << bad;
      EXPECT_NE(e.find(" to "), std::string::npos) << e;  // names the range
    }
}

}  // namespace
}  // namespace cb
