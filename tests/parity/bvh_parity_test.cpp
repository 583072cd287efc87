// BVH parity with brute force: every builder × bound kind × width × leaf size, on random mixed
// scenes with random rays (inside, outside, axis-parallel with ±0 components, on the boundary,
// finite segments) and eye rays.
#include <gtest/gtest.h>

#include "parity.hpp"

namespace cb::test {
namespace {

const char* kBuilders[] = {"median", "sah-binned", "sah-sweep", "goldsmith-salmon", "lbvh"};

struct Config {
  std::string strategy;
  nlohmann::json params;
};

std::vector<Config> configs() {
  std::vector<Config> out;
  for (const char* b : kBuilders)
    for (int leaf : {1, 4, 8}) {
      for (int width : {2, 4, 8})
        out.push_back({"bvh", {{"builder", b}, {"leaf_size", leaf}, {"width", width}}});
      out.push_back({"bvh-sphere", {{"builder", b}, {"leaf_size", leaf}}});
    }
  out.push_back({"bvh", {{"builder", "goldsmith-salmon"}, {"insertion_order", "shuffled"},
                         {"seed", 7}}});
  out.push_back({"bvh", {{"builder", "sah-binned"}, {"bins", 4}, {"width", 8}}});
  return out;
}

void PrintTo(const Config& c, std::ostream* os) { *os << c.strategy << " " << c.params.dump(); }

class BvhParity : public ::testing::TestWithParam<Config> {};

TEST_P(BvhParity, RandomScenes) {
  const Config& c = GetParam();
  for (uint32_t seed : {11u, 12u}) {
    const Scene s = random_scene(seed, 300);
    CB_EXPECT_PARITY(s, random_rays(s, seed * 3, 1500), c.strategy, c.params);
    CB_EXPECT_PARITY(s, camera_rays(s, 24, 24), c.strategy, c.params);
  }
}

TEST_P(BvhParity, TinyAndEmptyScenes) {
  const Config& c = GetParam();
  for (uint32_t n : {0u, 1u, 2u, 5u}) {
    Scene s = random_scene(99, n);
    if (n == 0) s.camera = Camera{};
    CB_EXPECT_PARITY(s, random_rays(n ? s : random_scene(99, 3), 5, 300), c.strategy, c.params);
  }
}

INSTANTIATE_TEST_SUITE_P(All, BvhParity, ::testing::ValuesIn(configs()),
                         [](const ::testing::TestParamInfo<Config>& info) {
                           std::string name = info.param.strategy;
                           for (auto& [k, v] : info.param.params.items())
                             name += "_" + k + "_" + (v.is_string() ? v.get<std::string>() : v.dump());
                           for (char& ch : name)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace cb::test
