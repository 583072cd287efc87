#include "core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace cb {

namespace {
constexpr int64_t kRedrawNs = 100'000'000;  // ten redraws a second at most
constexpr int kBarWidth = 30;

std::string seconds_text(double s) {
  char buf[32];
  if (s < 60.0) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600.0) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) / 60) % 60);
  return buf;
}
}  // namespace

std::string progress_line(const std::string& label, uint64_t done, uint64_t total,
                          double elapsed_s) {
  const double frac = total > 0 ? std::min(1.0, double(done) / double(total)) : 1.0;
  const int filled = int(frac * kBarWidth);
  std::string bar(std::size_t(filled), '#');
  bar.append(std::size_t(kBarWidth - filled), '.');
  char buf[96];
  std::snprintf(buf, sizeof buf, "  %llu/%llu  %5.1f%%", static_cast<unsigned long long>(done),
                static_cast<unsigned long long>(total), frac * 100.0);
  std::string eta;
  if (done >= total) eta = "  " + seconds_text(elapsed_s);
  else if (done > 0) eta = "  ETA " + seconds_text(elapsed_s * (1.0 - frac) / frac);
  else eta = "  ETA ?";
  return label + "  [" + bar + "]" + buf + eta;
}

Progress::Progress(std::string label, uint64_t total)
    : Progress(std::move(label), total, isatty(fileno(stderr)) ? stderr : nullptr) {}

Progress::Progress(std::string label, uint64_t total, std::FILE* sink)
    : label_(std::move(label)), total_(total), sink_(sink), start_(Clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::advance(uint64_t n) {
  const uint64_t now_done = done_.fetch_add(n, std::memory_order_relaxed) + n;
  if (!sink_) return;
  const int64_t now_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start_).count();
  int64_t due = next_draw_ns_.load(std::memory_order_relaxed);
  // One thread wins the right to draw this period; the others return at once.
  if (now_ns < due ||
      !next_draw_ns_.compare_exchange_strong(due, now_ns + kRedrawNs, std::memory_order_relaxed))
    return;
  std::unique_lock lock(draw_mutex_, std::try_to_lock);
  if (lock.owns_lock() && !finished_) draw(now_done, false);
}

void Progress::finish() {
  std::lock_guard lock(draw_mutex_);
  if (finished_) return;
  finished_ = true;
  if (sink_) draw(done(), true);
}

void Progress::draw(uint64_t done, bool final) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  // \r and erase-to-end redraw the one line in place.
  std::fprintf(sink_, "\r%s\033[K%s", progress_line(label_, done, total_, elapsed).c_str(),
               final ? "\n" : "");
  std::fflush(sink_);
  ++draws_;
}

}  // namespace cb
