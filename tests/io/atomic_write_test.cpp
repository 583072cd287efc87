// write_file_atomically: contents land complete, replace the old file, leave no temporary,
// are readable by others, and a failure names the path.
#include "io/atomic_write.hpp"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace cb {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicWrite, WritesReplacesAndCleansUp) {
  const fs::path dir = fs::temp_directory_path() / "cb_atomic_write_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path p = dir / "out.txt";
  std::string big(3 << 20, 'x');
  big[12345] = '\0';  // binary-safe
  write_file_atomically(p, big);
  EXPECT_EQ(slurp(p), big);
  write_file_atomically(p, "short");
  EXPECT_EQ(slurp(p), "short");
  write_file_atomically(p, "");
  EXPECT_EQ(slurp(p), "");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  fs::remove_all(dir);
}

TEST(AtomicWrite, RelativePathInTheWorkingDirectory) {
  const fs::path old = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / "cb_atomic_write_rel";
  fs::create_directories(dir);
  fs::current_path(dir);
  write_file_atomically("rel.txt", "hello");
  EXPECT_EQ(slurp(dir / "rel.txt"), "hello");
  fs::current_path(old);
  fs::remove_all(dir);
}

TEST(AtomicWrite, FailureNamesThePath) {
  const fs::path p = fs::temp_directory_path() / "cb_no_such_dir" / "out.txt";
  try {
    write_file_atomically(p, "x");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
  }
  // A directory in the way of the rename.
  const fs::path d = fs::temp_directory_path() / "cb_atomic_dir_target";
  fs::create_directories(d / "sub");
  EXPECT_THROW(write_file_atomically(d, "x"), InputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace cb
