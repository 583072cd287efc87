// The subcommands of `cullbench`: each lives in its own cmd_<name>.cpp and registers its
// options on a CLI11 subcommand, returning the function that runs it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace cb {

using CommandRunner = std::function<int()>;

struct CommandSpec {
  const char* name;
  const char* help;
  CommandRunner (*setup)(CLI::App& sub);
};

// Every subcommand, in the order `--help` lists them.
const std::vector<CommandSpec>& command_list();

CommandRunner setup_render(CLI::App& sub);
CommandRunner setup_info(CLI::App& sub);
CommandRunner setup_build(CLI::App& sub);
CommandRunner setup_gen(CLI::App& sub);
CommandRunner setup_accels(CLI::App& sub);
CommandRunner setup_sweep(CLI::App& sub);
CommandRunner setup_check(CLI::App& sub);
CommandRunner setup_radiosity(CLI::App& sub);

}  // namespace cb
