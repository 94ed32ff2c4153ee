// `bathbench export --suite FILE --out DIR`: the suite's registration problems as files
// (bench/harness/README.md, "export, score"), for a method run outside bathbench.
#include <iostream>

#include "bench/cli/arg_parser.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/problems.hpp"
#include "bench/harness/sequences.hpp"

namespace bathbench::cli {

int cmd_export(const Args& args) {
  ArgParser parser("export", "--suite FILE --out DIR");
  parser.option("suite", "suite file (scenarios/suites/*.json)", true);
  parser.option("out", "output folder: index.json, problems/, truth/", true);
  if (!parser.parse(args)) return 0;
  const std::string out_dir = *parser.get("out");
  harness::check_out_dir(out_dir, "export", {"problems", "truth"});
  const harness::Suite suite = harness::load_suite(*parser.get("suite"), out_dir);
  // Written whole into a staging folder, then moved in: a failure leaves DIR as it was.
  harness::StagedOutput staged(out_dir, {"index.json", "problems", "truth"});
  const auto index = harness::export_problems(suite, harness::open_sequence, staged.path());
  staged.publish();
  std::cerr << "wrote " << index.at("problems").size() << " problem(s) of suite " << suite.name
            << " to " << out_dir << "/problems (ground truth apart in " << out_dir << "/truth)\n";
  return 0;
}

}  // namespace bathbench::cli
