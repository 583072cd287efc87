#include "test_support.hpp"

#include <cstdlib>

namespace cb::test {

std::optional<std::filesystem::path> spd_dir() {
  if (const char* env = std::getenv("CB_SHARED_DIR")) {
    const auto p = std::filesystem::path(env) / "scenes" / "spd";
    if (std::filesystem::is_directory(p)) return p;
  }
  const auto p = std::filesystem::path(CB_SOURCE_DIR).parent_path() / "shared" / "scenes" / "spd";
  if (std::filesystem::is_directory(p)) return p;
  return std::nullopt;
}

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(CB_SOURCE_DIR) / relative;
}

}  // namespace cb::test
