// `bathbench merge A.json B.json ... --out DIR`: joins the results of a suite's shards and
// writes results.json, the tables and the report as `run` does. The images a shard drew while
// it ran (the scene protocol's) are copied from beside its results.json; the pair figures are
// drawn again from the merged runs. A missing or unfinished shard is an error naming it (exit
// 2) unless --partial.
#include <filesystem>
#include <iostream>

#include "bench/cli/arg_parser.hpp"
#include "bench/harness/merge.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/outputs.hpp"

namespace bathbench::cli {
namespace {

// Copies PART_DIR/images/* into STAGING/images/ (a file of the same name is replaced).
int copy_part_images(const std::string& part_file, const std::string& staging) {
  namespace fs = std::filesystem;
  const fs::path images = fs::path(part_file).parent_path() / "images";
  if (!fs::is_directory(images)) return 0;
  const fs::path to = fs::path(staging) / "images";
  fs::create_directories(to);
  int n = 0;
  for (const auto& e : fs::directory_iterator(images)) {
    if (!e.is_regular_file()) continue;
    fs::copy_file(e.path(), to / e.path().filename(), fs::copy_options::overwrite_existing);
    ++n;
  }
  return n;
}

}  // namespace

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
  parser.flag("partial",
              "merge even with shards missing or stopped early (listed in meta, complete: false)");
  if (!parser.parse(options)) return 0;
  if (files.empty()) throw std::invalid_argument("merge: give at least one results.json");
  const std::string out = *parser.get("out");
  harness::check_out_dir(out, "merge", {"images"});

  std::vector<nlohmann::json> parts;
  for (const auto& file : files) parts.push_back(harness::read_results(file));
  const nlohmann::json merged = harness::merge_results(parts, files, parser.has("partial"));
  harness::StagedOutput staged(out, harness::run_output_names());
  for (const auto& file : files) copy_part_images(file, staged.path());
  harness::write_run_outputs(staged.path(), merged);
  staged.publish();
  std::cerr << "merged " << merged.at("runs").size() << " runs from " << files.size()
            << " file(s) into " << out << "/results.json"
            << (merged.at("meta").value("complete", false) ? "" : " (incomplete: see meta)")
            << "\n";
  return 0;
}

}  // namespace bathbench::cli
