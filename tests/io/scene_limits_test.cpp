// Scene limits: a file over --max-file-mb or a scene over --max-prims is refused with one line
// naming the file, the figure and the flag; at or under the limit it loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/scene_io.hpp"
#include "io/scene_limits.hpp"

namespace cb {
namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("cb_limits_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string error_of(const std::filesystem::path& p, const SceneLimits& limits) {
  try {
    load_scene(p, limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kThreeSpheres = "s 0 0 0 1\ns 3 0 0 1\ns 6 0 0 1\n";

TEST(SceneLimits, PrimitiveCountAboveTheLimitNamesCountAndFlag) {
  const auto p = write_temp("three.nff", kThreeSpheres);
  SceneLimits limits;
  limits.max_prims = 2;
  const std::string e = error_of(p, limits);
  EXPECT_NE(e.find(p.string()), std::string::npos) << e;
  EXPECT_NE(e.find("3 primitives"), std::string::npos) << e;
  EXPECT_NE(e.find("--max-prims"), std::string::npos) << e;
  limits.max_prims = 3;
  EXPECT_EQ(load_scene(p, limits).primitive_count(), 3u);
}

TEST(SceneLimits, FileAboveTheSizeLimitIsRefusedBeforeReading) {
  // 1.5 MB of comments and one sphere: valid NFF, but over a 1 MB limit.
  std::string text(1536 * 1024, ' ');
  text[0] = '#';
  text.back() = '\n';
  const auto p = write_temp("big.nff", text + kThreeSpheres);
  SceneLimits limits;
  limits.max_file_mb = 1;
  const std::string e = error_of(p, limits);
  EXPECT_NE(e.find(p.string()), std::string::npos) << e;
  EXPECT_NE(e.find("2 MB, more than the limit of 1 MB"), std::string::npos) << e;
  EXPECT_NE(e.find("--max-file-mb"), std::string::npos) << e;
  limits.max_file_mb = 2;
  EXPECT_EQ(load_scene(p, limits).primitive_count(), 3u);
}

TEST(SceneLimits, DefaultsAdmitTheGeneratorsLargestScenes) {
  const SceneLimits limits;
  EXPECT_EQ(limits.max_prims, 20'000'000u);
  EXPECT_EQ(limits.max_file_mb, 1024u);
}

}  // namespace
}  // namespace cb
