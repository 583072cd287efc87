// Runs the cullbench binary from a test and captures its exit code, stdout and stderr.
#pragma once

#include <string>

namespace cb::test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// `args` is appended to the binary's path as-is (shell syntax).
CliResult run_cli(const std::string& args);

}  // namespace cb::test
