// Tests of the terminal progress bar: the line it draws, rate limiting, thread safety, and
// silence without a terminal.
#include "core/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace cb {
namespace {

std::string read_all(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

TEST(Progress, LineShowsDoneTotalPercentAndEta) {
  const std::string half = progress_line("render", 50, 100, 2.0);
  EXPECT_NE(half.find("render"), std::string::npos);
  EXPECT_NE(half.find("50/100"), std::string::npos) << half;
  EXPECT_NE(half.find("50.0%"), std::string::npos) << half;
  EXPECT_NE(half.find("ETA 2.0 s"), std::string::npos) << half;  // as long again
  const std::string start = progress_line("render", 0, 100, 0.0);
  EXPECT_NE(start.find("ETA ?"), std::string::npos) << start;
  const std::string done = progress_line("render", 100, 100, 75.0);
  EXPECT_NE(done.find("100.0%"), std::string::npos) << done;
  EXPECT_EQ(done.find("ETA"), std::string::npos) << done;  // elapsed instead
  EXPECT_NE(done.find("1m15s"), std::string::npos) << done;
}

TEST(Progress, SilentWithoutASink) {
  Progress p("quiet", 10, nullptr);
  p.advance(4);
  p.advance(6);
  p.finish();
  EXPECT_EQ(p.done(), 10u);
  EXPECT_EQ(p.draws(), 0u);
}

TEST(Progress, ThreadSafeAndRateLimited) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("work", 4 * 20000, f);
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t)
      workers.emplace_back([&p] {
        for (int i = 0; i < 20000; ++i) p.advance(1);
      });
    for (auto& w : workers) w.join();
    EXPECT_EQ(p.done(), 80000u);
    p.finish();
    // 80000 advances in far less than a second: a handful of draws, not thousands.
    EXPECT_GE(p.draws(), 1u);
    EXPECT_LE(p.draws(), 12u);
  }
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_NE(out.find("80000/80000"), std::string::npos) << out;
  EXPECT_EQ(out.back(), '\n');  // the final draw ends the line
}

TEST(Progress, DestructorFinishesOnce) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  { Progress p("once", 3, f); p.advance(3); }
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
  EXPECT_NE(out.find("3/3"), std::string::npos) << out;
}

}  // namespace
}  // namespace cb
