#include "harness/run_context.hpp"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>

#ifndef CB_CXX_FLAGS
#define CB_CXX_FLAGS "unknown"
#endif

namespace cb {
namespace {

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    std::array<char, 256> buf;
    while (std::fgets(buf.data(), int(buf.size()), p)) out += buf.data();
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string git_revision() {
  const std::string dir = CB_SOURCE_DIR;
  const std::string sha = command_output("git -C '" + dir + "' rev-parse HEAD 2>/dev/null");
  if (sha.empty()) return "unknown";
  const std::string dirty =
      command_output("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null");
  return sha + (dirty.empty() ? "" : "-dirty");
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

std::string host_name() {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  return host;
}

std::string executable_hash() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.empty() ? "unknown" : fnv1a_hex(bytes);
}

std::string utc_now_iso() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

nlohmann::json run_context(const Experiment& e) {
  const benchmark::CPUInfo& cpu = benchmark::CPUInfo::Get();
  nlohmann::json caches = nlohmann::json::array();
  for (const auto& c : cpu.caches)
    caches.push_back({{"type", c.type}, {"level", c.level}, {"size", c.size}, {"num_sharing", c.num_sharing}});
  nlohmann::json threads = e.threads;
  return {
      {"date", utc_now_iso()},
      {"host_name", host_name()},
      {"executable", "cullbench sweep"},
      {"num_cpus", cpu.num_cpus},
      {"mhz_per_cpu", int(cpu.cycles_per_second / 1e6)},
      {"cpu_scaling_enabled", cpu.scaling == benchmark::CPUInfo::ENABLED},
      {"caches", caches},
      {"git_revision", git_revision()},
      {"compiler", std::string("g++ ") + __VERSION__},
      {"flags", CB_CXX_FLAGS},
      {"cpu_model", cpu_model()},
      {"threads", threads},
      {"experiment", e.name},
      {"experiment_file", e.file.string()},
      {"experiment_hash", e.hash},
      {"mode", mode_name(e.mode)},
      {"repetitions", e.repetitions},
      {"build_repetitions", e.build_repetitions},
      {"build_warmup_ms", e.build_warmup_ms},
      {"interleave", e.interleave},
      {"quality", e.quality},
      {"min_time_s", e.min_time},
  };
}

}  // namespace cb
