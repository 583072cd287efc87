// The sweep's journal: one JSON line per finished (or skipped) cell, appended and fsync'ed the
// moment the cell finishes (an interleaved group's cells when its last round does), so a sweep
// killed at any instant loses at most the cell or group it was timing. `--resume` reads it back (a torn last line is dropped) and carries on.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/experiment.hpp"

namespace cb {

// A journal's finished cells (cell name -> record) and the bytes of its complete lines; a torn
// last line is not counted. InputError on a line that is not JSON; UsageError when the header
// names a different experiment file hash than `e`'s. A missing file reads as empty.
struct JournalContents {
  std::map<std::string, nlohmann::json> finished;
  std::size_t complete_bytes = 0;
};
JournalContents read_journal(const std::filesystem::path& path, const Experiment& e);

class Journal {
 public:
  // resume = false starts a new journal (header line: experiment name and file hash);
  // resume = true keeps the finished cells of an existing one, and fails (UsageError) when it
  // was written for a different experiment file.
  Journal(const std::filesystem::path& path, const Experiment& e, bool resume);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Cell name -> its record, for every cell already in the journal.
  const std::map<std::string, nlohmann::json>& finished() const { return finished_; }

  // Appends one line and waits until it is on disk.
  void append(const nlohmann::json& record);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::map<std::string, nlohmann::json> finished_;
};

}  // namespace cb
