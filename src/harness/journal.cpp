#include "harness/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

nlohmann::json header(const Experiment& e) {
  return {{"journal", "cullbench sweep"}, {"experiment", e.name}, {"experiment_hash", e.hash}};
}

}  // namespace

JournalContents read_journal(const std::filesystem::path& path, const Experiment& e) {
  JournalContents out;
  if (!std::filesystem::exists(path)) return out;
  const std::string text = read_text_file(path);
  std::size_t pos = 0;
  bool first = true;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // torn last line: the cell it held is redone
    const nlohmann::json line = nlohmann::json::parse(text.substr(pos, nl - pos), nullptr, false);
    if (line.is_discarded())
      throw InputError(path.string() + ": line " + std::to_string(std::count(text.begin(), text.begin() + pos, '\n') + 1) +
                       ": not a JSON record (delete the journal or run without --resume)");
    if (first) {
      if (line.value("experiment_hash", "") != e.hash)
        throw UsageError(path.string() + ": written for a different version of " + e.file.string() +
                         " (hash " + line.value("experiment_hash", "?") + ", now " + e.hash +
                         "); run without --resume to start again");
      first = false;
    } else {
      out.finished[line.at("cell").get<std::string>()] = line;
    }
    pos = out.complete_bytes = nl + 1;
  }
  return out;
}

Journal::Journal(const std::filesystem::path& path, const Experiment& e, bool resume) : path_(path) {
  std::size_t keep = 0;  // bytes of complete lines to keep
  if (resume) {
    JournalContents kept = read_journal(path, e);
    finished_ = std::move(kept.finished);
    keep = kept.complete_bytes;
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT, 0644);
  if (fd_ < 0) throw InputError(path.string() + ": cannot open journal: " + std::strerror(errno));
  if (::ftruncate(fd_, off_t(keep)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0)
    throw InputError(path.string() + ": cannot truncate journal: " + std::strerror(errno));
  if (keep == 0) append(header(e));
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const nlohmann::json& record) {
  const std::string line = record.dump() + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path_.string() + ": cannot write journal: " + std::strerror(errno));
    }
    done += std::size_t(n);
  }
  if (::fsync(fd_) != 0) throw InputError(path_.string() + ": fsync failed: " + std::strerror(errno));
  if (record.contains("cell")) finished_[record["cell"].get<std::string>()] = record;
}

}  // namespace cb
