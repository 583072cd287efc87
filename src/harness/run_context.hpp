// The facts that make a results file interpretable later (DESIGN.md rule 6): git revision,
// compiler, flags, CPU model, date, thread counts and the experiment file's hash, merged into
// Google Benchmark's own context block.
#pragma once

#include <nlohmann/json.hpp>

#include "harness/experiment.hpp"

namespace cb {

nlohmann::json run_context(const Experiment& e);

std::string git_revision();  // "<sha>[-dirty]" of the source tree, or "unknown"
std::string cpu_model();     // /proc/cpuinfo's model name, or "unknown"
std::string host_name();
std::string executable_hash();  // FNV-1a 64 of the running binary's bytes (/proc/self/exe), hex
std::string utc_now_iso();

}  // namespace cb
