// load_scene / save_scene: dispatch on the extension, errors for unknown formats and bad
// paths, Scene::name from the stem, and saved scenes that reload identically.
#include "io/scene_io.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "io/nff.hpp"
#include "scene_compare.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("cb_scene_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

const char* kNff = "v\nfrom 0 -5 0\nat 0 0 0\nup 0 0 1\nangle 45\nhither 1\nresolution 8 8\n"
                   "l 0 -5 5\nf 1 0 0 1 0 1 0 0\ns 0 0 0 1\np 3\n0 0 2\n1 0 2\n0 1 2\n";

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SceneIo, DispatchesOnTheExtensionAndNamesTheScene) {
  TempDir dir;
  write(dir.path / "ball.NFF", kNff);
  const Scene s = load_scene(dir.path / "ball.NFF");
  EXPECT_EQ(s.name, "ball");
  EXPECT_EQ(s.spheres.size(), 1u);
  EXPECT_EQ(s.polygons.size(), 1u);
}

TEST(SceneIo, SavedScenesReloadIdentically) {
  TempDir dir;
  write(dir.path / "in.nff", kNff);
  const Scene a = load_scene(dir.path / "in.nff");
  save_scene(a, dir.path / "out.json");
  save_scene(a, dir.path / "out.nff");
  test::expect_same_scene(a, load_scene(dir.path / "out.json"), test::Fields::all);
  test::expect_same_scene(a, load_scene(dir.path / "out.nff"), test::Fields::nff);
  EXPECT_EQ(load_scene(dir.path / "out.json").name, "out");
  // Overwriting keeps exactly the target files: no temporary is left behind.
  save_scene(a, dir.path / "out.json");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) files += e.is_regular_file();
  EXPECT_EQ(files, 3u);
}

TEST(SceneIo, UnknownExtensionIsAUsageError) {
  TempDir dir;
  write(dir.path / "scene.ply", "ply\n");
  EXPECT_THROW(load_scene(dir.path / "scene.ply"), UsageError);
  EXPECT_THROW(load_scene(dir.path / "noextension"), UsageError);
  EXPECT_THROW(save_scene(Scene{}, dir.path / "scene.obj"), UsageError);  // OBJ is read-only
  try {
    load_scene(dir.path / "scene.ply");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.ply"), std::string::npos) << e.what();
  }
}

TEST(SceneIo, MissingOrUnreadablePathsNameThePath) {
  TempDir dir;
  for (const fs::path& p : {dir.path / "absent.nff", dir.path / "absent.json", dir.path / "absent.obj"}) {
    try {
      load_scene(p);
      ADD_FAILURE() << "no error for " << p;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(p.string() + ": cannot open", 0), 0u) << msg;
    }
  }
  fs::create_directories(dir.path / "dir.nff");
  EXPECT_THROW(load_scene(dir.path / "dir.nff"), InputError);
  // Parse errors name the path as given.
  write(dir.path / "bad.nff", "s 0 0 0\n");
  try {
    load_scene(dir.path / "bad.nff");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir.path / "bad.nff").string() + ":1: ", 0), 0u) << e.what();
  }
  // Saving into a directory that does not exist.
  EXPECT_THROW(save_scene(parse_nff(kNff, "k.nff"), dir.path / "no" / "such" / "dir.nff"), InputError);
}

}  // namespace
}  // namespace cb
