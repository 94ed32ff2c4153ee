// `bathbench merge A.json B.json ... --out DIR`: joins the results of a suite's shards and
// writes results.json, the tables and the report as `run` does.
#include <iostream>

#include "bench/cli/arg_parser.hpp"
#include "bench/harness/merge.hpp"
#include "bench/harness/outputs.hpp"

namespace bathbench::cli {

int cmd_merge(const Args& args) {
  Args files, options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) == 0 || args[i] == "-h") {
      options.push_back(args[i]);
      // An option's value follows it unless it is a flag or written as --name=value.
      if (args[i] == "--out" && i + 1 < args.size()) options.push_back(args[++i]);
    } else {
      files.push_back(args[i]);
    }
  }
  ArgParser parser("merge", "A.json B.json ... --out DIR");
  parser.option("out", "output folder: results.json, tables, report", true);
  if (!parser.parse(options)) return 0;
  if (files.empty()) throw std::invalid_argument("merge: give at least one results.json");

  std::vector<nlohmann::json> parts;
  for (const auto& file : files) parts.push_back(harness::read_results(file));
  const nlohmann::json merged = harness::merge_results(parts, files);
  harness::write_run_outputs(*parser.get("out"), merged);
  std::cerr << "merged " << merged.at("runs").size() << " runs from " << files.size()
            << " file(s) into " << *parser.get("out") << "/results.json"
            << (merged.at("meta").value("complete", false) ? "" : " (incomplete: shards missing)")
            << "\n";
  return 0;
}

}  // namespace bathbench::cli
