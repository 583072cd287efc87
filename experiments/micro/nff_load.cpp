// NFF reader throughput (issue 2 target: >= 200 MB/s) on the largest shared SPD files, text
// already in memory so that only parsing and scene building are timed. Reports bytes/s.
// Skips (exit 0 with a message) when ../shared/scenes/spd is absent.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "io/nff.hpp"
#include "io/scene_io.hpp"
#include "harness/experiment.hpp"

namespace {

void parse(benchmark::State& state, const std::string& text, const std::string& name) {
  std::size_t prims = 0;
  for (auto _ : state) {
    const cb::Scene s = cb::parse_nff(text, name);
    prims = s.primitive_count();
    benchmark::DoNotOptimize(prims);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
  state.counters["prims"] = double(prims);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = cb::spd_dir(CB_SOURCE_DIR);
  if (!std::filesystem::is_directory(dir)) {
    std::cout << "nff_load: " << dir << " not found, nothing to measure\n";
    return 0;
  }
  static std::vector<std::pair<std::string, std::string>> files;  // outlive the benchmarks
  for (const char* f : {"tetra-s8.nff", "gears-s6.nff", "teapot-s20.nff", "rings-s15.nff",
                        "balls-s5.nff", "mount-s7.nff"})
    if (std::filesystem::exists(dir / f)) files.emplace_back(f, cb::read_text_file(dir / f));
  for (const auto& [name, text] : files)
    benchmark::RegisterBenchmark(("parse_nff/" + name).c_str(), parse, text, name)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
