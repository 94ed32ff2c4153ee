// `bathbench score --problems DIR --answers DIR2 [--out DIR3]`: answers to exported problems
// scored with the pair protocol's metrics (bench/harness/README.md, "export, score").
#include <iostream>

#include "bench/cli/arg_parser.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/problems.hpp"
#include "datasets/io/atomic_file.hpp"

namespace bathbench::cli {

int cmd_score(const Args& args) {
  ArgParser parser("score", "--problems DIR --answers DIR2 [--out DIR3]");
  parser.option("problems", "a folder `bathbench export` wrote", true);
  parser.option("answers", "a folder of <problem id>.json answers (the exec OUT.json format)",
                true);
  parser.option("out", "write scores.json and scores.md here");
  if (!parser.parse(args)) return 0;
  const auto out_dir = parser.get("out");
  if (out_dir) harness::check_out_dir(*out_dir, "score");
  const auto scores = harness::score_answers(*parser.get("problems"), *parser.get("answers"));
  const std::string table = harness::scores_table(scores);
  if (out_dir) {
    harness::StagedOutput staged(*out_dir, {"scores.json", "scores.md"});
    write_file_atomically(staged.path() + "/scores.json", scores.dump(2) + "\n");
    write_file_atomically(staged.path() + "/scores.md", table);
    staged.publish();
  }
  std::cout << table;
  for (const auto& id : scores.at("summary").at("missing")) {
    std::cerr << "score: no answer for problem " << id.get<std::string>() << " (counted failed)\n";
  }
  return 0;  // failed or missing answers are results, not usage errors
}

}  // namespace bathbench::cli
