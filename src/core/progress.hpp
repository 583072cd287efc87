// A terminal progress bar for long renders and benchmark runs: thread-safe `advance`, redrawn
// on stderr at most ten times a second, and silent when stderr is not a terminal (piped output
// and log files stay clean).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace cb {

class Progress {
 public:
  // Draws to stderr when it is a terminal, otherwise nothing.
  Progress(std::string label, uint64_t total);
  // Draws to `sink` (nullptr = silent); for tests and for callers that own the terminal.
  Progress(std::string label, uint64_t total, std::FILE* sink);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(uint64_t n = 1);
  // Draws the final state and ends the line; called by the destructor if not before.
  void finish();

  uint64_t done() const { return done_.load(std::memory_order_relaxed); }
  uint64_t total() const { return total_; }
  uint64_t draws() const { return draws_; }  // how often the line was drawn

 private:
  using Clock = std::chrono::steady_clock;
  void draw(uint64_t done, bool final);

  std::string label_;
  uint64_t total_;
  std::FILE* sink_;
  Clock::time_point start_;
  std::atomic<uint64_t> done_{0};
  std::atomic<int64_t> next_draw_ns_{0};  // since start_
  std::mutex draw_mutex_;
  uint64_t draws_ = 0;
  bool finished_ = false;
};

// "label  [#####.....]  1234/5000  24.7%  ETA 3.2 s": the line Progress draws (no newline).
std::string progress_line(const std::string& label, uint64_t done, uint64_t total,
                          double elapsed_s);

}  // namespace cb
