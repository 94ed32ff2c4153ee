// bathbench: the command line. Exceptions become `error: ...` on stderr and exit code 2.
#include <cstdio>
#include <exception>
#include <iostream>

#include "bench/cli/command.hpp"

namespace {

void print_usage() {
  std::cout << "usage: bathbench <command> [options]   (bathbench <command> --help)\n\n"
               "commands:\n";
  for (const auto& command : bathbench::cli::commands()) {
    std::printf("  %-10s %s\n", command.name.c_str(), command.summary.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage();
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage();
    return 0;
  }
  for (const auto& command : bathbench::cli::commands()) {
    if (command.name != name) continue;
    try {
      return command.run(bathbench::cli::Args(argv + 2, argv + argc));
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  std::cerr << "error: unknown command '" << name << "' (see bathbench --help)\n";
  return 2;
}
