// Tests of the effects plan: each effect derived from the scene alone, with its reason, and the
// JSON form `cullbench info` prints. (That the integrator obeys the plan is whitted_test.)
#include "render/effects_plan.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "test_scenes.hpp"

namespace cb {
namespace {

using test::add_sphere;

Scene spheres_with(std::initializer_list<Material> materials) {
  Scene s;
  float x = 0.0f;
  for (const Material& m : materials) add_sphere(s, {x += 3.0f, 0, 0}, 1.0f, s.add_material(m));
  return s;
}

TEST(EffectsPlan, EmptySceneNeedsNothing) {
  const EffectsPlan p = plan_effects(Scene{}, false);
  EXPECT_FALSE(p.shadow || p.reflection || p.refraction || p.transmissive_shadows);
  EXPECT_EQ(p.reason("shadow"), "no lights");
  EXPECT_EQ(p.reason("refraction"), "no material has kt > 0");
}

TEST(EffectsPlan, ShadowIffLights) {
  Scene s = spheres_with({test::diffuse(Vec3(1.0f))});
  EXPECT_FALSE(plan_effects(s, false).shadow);
  s.lights.resize(3);
  const EffectsPlan p = plan_effects(s, false);
  EXPECT_TRUE(p.shadow);
  EXPECT_EQ(p.reason("shadow"), "3 lights");
  s.lights.resize(1);
  EXPECT_EQ(plan_effects(s, false).reason("shadow"), "1 light");
}

TEST(EffectsPlan, ReflectionCountsMaterialsWithKs) {
  const Material d = test::diffuse(Vec3(1.0f));
  Scene s = spheres_with({d, test::mirror(0.5f), d, test::mirror(0.9f), d, d, d});
  const EffectsPlan p = plan_effects(s, false);
  EXPECT_TRUE(p.reflection);
  EXPECT_EQ(p.reason("reflection"), "2 of 7 materials have ks > 0");
  EXPECT_FALSE(p.refraction);
  EXPECT_FALSE(plan_effects(spheres_with({d, d}), false).reflection);
}

TEST(EffectsPlan, TransmissionImpliesRefractionAndReflection) {
  // ks = 0 glass (SPD's clear gears): refraction, and reflection through total internal
  // reflection (or, in SPD mode, on every hit).
  Scene s = spheres_with({test::diffuse(Vec3(1.0f)), test::glass(0.8f, 1.1f)});
  for (const bool spd : {false, true}) {
    const EffectsPlan p = plan_effects(s, spd);
    EXPECT_TRUE(p.refraction);
    EXPECT_TRUE(p.reflection) << p.reason("reflection");
    EXPECT_EQ(p.reason("refraction"), "1 of 2 materials has kt > 0");
    EXPECT_NE(p.reason("reflection").find("1 more with kt > 0"), std::string::npos);
    EXPECT_FALSE(p.transmissive_shadows);  // no lights
  }
  s.lights.resize(1);
  EXPECT_TRUE(plan_effects(s, false).transmissive_shadows);
}

TEST(EffectsPlan, RaytraceOffMaterialsSpawnNothing) {
  Material m = test::glass(0.5f, 1.5f, 0.5f);
  m.raytrace = false;
  Scene s = spheres_with({m});
  s.lights.resize(1);
  const EffectsPlan p = plan_effects(s, true);
  EXPECT_FALSE(p.reflection);
  EXPECT_FALSE(p.refraction);
  EXPECT_NE(p.reason("refraction").find("1 more with raytrace off"), std::string::npos);
  // It still attenuates light passing through it.
  EXPECT_TRUE(p.transmissive_shadows);
}

TEST(EffectsPlan, ListsLocalOnlyMaterials) {
  Material lamp = test::mirror(0.5f);
  lamp.name = "lamp";
  lamp.raytrace = false;
  Material unused = lamp;
  unused.name = "unused";
  Scene s = spheres_with({test::mirror(0.5f), lamp, lamp});
  s.add_material(unused);  // used by nothing: not listed
  const EffectsPlan p = plan_effects(s, false);
  ASSERT_EQ(p.local_only.size(), 2u);
  EXPECT_EQ(p.local_only[0].material, 1u);
  EXPECT_EQ(p.local_only[0].name, "lamp");
  EXPECT_EQ(p.local_only[0].primitives, 1u);
  EXPECT_EQ(p.local_only[1].material, 2u);
  EXPECT_TRUE(p.reflection);  // the first mirror still traces
  const nlohmann::json j = to_json(p);
  EXPECT_EQ(j["local_only"][0], (nlohmann::json{{"material", 1}, {"name", "lamp"}, {"primitives", 1}}));
  EXPECT_TRUE(to_json(plan_effects(spheres_with({lamp}), false))["local_only"].size() == 1);
  EXPECT_TRUE(to_json(plan_effects(spheres_with({test::mirror(0.5f)}), false))["local_only"].empty());
}

TEST(EffectsPlan, UnusedMaterialsDoNotCount) {
  Scene s = spheres_with({test::diffuse(Vec3(1.0f))});
  s.add_material(test::glass(0.9f, 1.5f, 0.5f));  // no primitive uses it
  const EffectsPlan p = plan_effects(s, false);
  EXPECT_FALSE(p.refraction);
  EXPECT_FALSE(p.reflection);
  EXPECT_EQ(p.reason("refraction"), "no material has kt > 0 (1 unused material ignored)");
}

TEST(EffectsPlan, MonteCarloEffectsFollowTheScene) {
  Scene s = spheres_with({test::diffuse(Vec3(1.0f))});
  EXPECT_FALSE(plan_effects(s, false).area_light || plan_effects(s, false).glossy);
  EXPECT_EQ(plan_effects(s, false).reason("area_light"), "scene has no area lights");
  EXPECT_EQ(plan_effects(s, false).reason("depth_of_field"), "pinhole camera (aperture 0)");
  s.area_lights.resize(2);
  s.camera.aperture = 0.1f;
  s.environment_map = "sky.exr";
  s.motions.push_back({0, Vec3(1, 0, 0)});
  const EffectsPlan p = plan_effects(s, false);
  EXPECT_TRUE(p.area_light && p.depth_of_field && p.environment_map && p.diffuse);
  EXPECT_FALSE(p.motion_blur);
  EXPECT_EQ(p.reason("area_light"), "2 area lights");
  EXPECT_EQ(p.reason("motion_blur"), "not rendered yet (scene has 1 moving primitive)");
  EXPECT_EQ(p.reason("depth_of_field"), "camera aperture > 0");
  EXPECT_EQ(p.reason("environment_map"), "scene has one: sky.exr");
}

TEST(EffectsPlan, GlossyAndReflectionMapsOnlyWhereTheirRayIsTraced) {
  Material brushed = test::mirror(0.5f);
  brushed.glossy_exponent = 20.0f;
  Material frosted = test::glass(0.8f, 1.5f);
  frosted.translucency_exponent = 50.0f;
  Material mapped = test::mirror(0.5f);
  mapped.reflection_map = "baked";
  Material lobe_without_ks = test::diffuse(Vec3(1.0f));
  lobe_without_ks.glossy_exponent = 20.0f;  // no reflection to make glossy
  const EffectsPlan p =
      plan_effects(spheres_with({brushed, frosted, mapped, lobe_without_ks}), false);
  EXPECT_TRUE(p.glossy && p.reflection_map);
  EXPECT_NE(p.reason("glossy").find("2 of 4 materials"), std::string::npos) << p.reason("glossy");
  EXPECT_NE(p.reason("reflection_map").find("1 of 4"), std::string::npos);
  brushed.raytrace = false;
  const EffectsPlan q = plan_effects(spheres_with({brushed}), false);
  EXPECT_FALSE(q.glossy);
  EXPECT_NE(q.reason("glossy").find("1 more with raytrace off"), std::string::npos);
}

TEST(EffectsPlan, DisablingSaysSoAndRejectsUnknownNames) {
  Scene s = spheres_with({test::diffuse(Vec3(1.0f))});
  s.area_lights.resize(1);
  EffectsPlan p = plan_effects(s, false);
  disable_effects(p, {"area_light", "glossy"});
  EXPECT_FALSE(p.area_light);
  EXPECT_EQ(p.reason("area_light"), "switched off (1 area light)");
  EXPECT_THROW(disable_effects(p, {"shadow"}), UsageError);
  EXPECT_THROW(disable_effects(p, {"sparkle"}), UsageError);
}

TEST(EffectsPlan, JsonHoldsEveryEffectWithReason) {
  Scene s = spheres_with({test::mirror(0.5f)});
  s.lights.resize(2);
  const nlohmann::json j = to_json(plan_effects(s, false));
  for (const char* name :
       {"shadow", "reflection", "refraction", "transmissive_shadows", "area_light", "glossy",
        "depth_of_field", "motion_blur", "environment_map", "reflection_map", "diffuse"}) {
    ASSERT_TRUE(j.contains(name)) << name;
    EXPECT_TRUE(j[name]["enabled"].is_boolean());
    EXPECT_FALSE(j[name]["reason"].get<std::string>().empty()) << name;
  }
  EXPECT_EQ(j["shadow"]["enabled"], true);
  EXPECT_EQ(j["shadow"]["reason"], "2 lights");
  EXPECT_EQ(j["refraction"]["enabled"], false);
}

}  // namespace
}  // namespace cb
