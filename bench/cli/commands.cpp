// The dispatch table of subcommands: one line each.
#include "bench/cli/command.hpp"

namespace bathbench::cli {

int cmd_list(const Args& args);
int cmd_align(const Args& args);
int cmd_run(const Args& args);
int cmd_merge(const Args& args);
int cmd_generate(const Args& args);
int cmd_inspect(const Args& args);
int cmd_plan(const Args& args);
int cmd_compare(const Args& args);
int cmd_population(const Args& args);
int cmd_import(const Args& args);
int cmd_export(const Args& args);
int cmd_score(const Args& args);

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"list", "backends with their settings; scenarios and suites found", cmd_list},
      {"align", "one registration of two point cloud files", cmd_align},
      {"run", "the benchmark: a suite's runs, results.json and the tables", cmd_run},
      {"merge", "join the results.json of shards and rewrite the tables", cmd_merge},
      {"generate", "write a synthetic posture sequence (scenario + --set) to a folder",
       cmd_generate},
      {"import", "a RealSense .bag recording as a sequence folder (no ground truth)", cmd_import},
      {"inspect", "summary of a sequence folder: frames, points, labels, ground truth",
       cmd_inspect},
      {"plan", "the scene-to-path pipeline over a sequence: paths and their errors", cmd_plan},
      {"compare", "the regression gate: a current results.json against a baseline", cmd_compare},
      {"population",
       "write a suite of N seeded subjects (sex, age, stature, mass) over the postures",
       cmd_population},
      {"export", "write a suite's registration problems as files (ground truth apart)", cmd_export},
      {"score", "score a folder of answers to exported problems (pair protocol metrics)",
       cmd_score},
  };
  return table;
}

}  // namespace bathbench::cli
