#include "commands.hpp"

namespace cb {

const std::vector<CommandSpec>& command_list() {
  static const std::vector<CommandSpec> list = {
      {"gen", "write a generated scene (NFF or JSON)", setup_gen},
      {"accels", "list the strategies with their parameters and defaults", setup_accels},
  };
  return list;
}

}  // namespace cb
