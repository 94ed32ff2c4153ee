#pragma once
// The bathbench subcommands. Each is `int cmd_<name>(const Args&)`; it returns an exit code
// (0 done, 1 a gate failed, 2 bad usage) and may throw: main() prints `error: <what>` and exits 2.
#include <string>
#include <vector>

namespace bathbench::cli {

using Args = std::vector<std::string>;  ///< the arguments after the subcommand's name

struct Command {
  std::string name;
  std::string summary;  ///< one line for `bathbench --help`
  int (*run)(const Args& args);
};

const std::vector<Command>& commands();

}  // namespace bathbench::cli
