// cullbench command line: render, info, gen, accels (and later sweep, check, stability).
#include <CLI/CLI.hpp>

#include <iostream>

#include "core/error.hpp"
#include "registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cullbench: a testbed for ray-tracing acceleration structures"};
  app.require_subcommand(1);
  bool as_json = false;
  auto* accels = app.add_subcommand("accels", "list the strategies and their parameters");
  accels->add_flag("--json", as_json, "machine-readable output");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*accels) std::cout << cb::registry_json().dump(2) << "\n";
  } catch (const cb::UsageError& e) {
    std::cerr << "cullbench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cullbench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
