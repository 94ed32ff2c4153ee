#pragma once
// The --out folder of run, merge and plan (issue 16): checked before any work, and filled in one
// step at the end, so a failure or a signal never leaves half the outputs or an earlier run's
// figures beside new results (bench/harness/README.md, on bad input and on a signal).
#include <string>
#include <vector>

namespace bathbench::harness {

/// Throws std::invalid_argument "COMMAND: --out DIR: why" unless `dir` is a writable folder, or
/// does not exist and its nearest existing ancestor is a writable folder. Each name in
/// `owned_folders` (e.g. "images") that exists in `dir` must be a folder too.
void check_out_dir(const std::string& dir, const std::string& command,
                   const std::vector<std::string>& owned_folders = {});

/// Outputs written into DIR/.bathbench-staging.PID/ and moved into DIR by publish(). Until then
/// DIR keeps what it had; the destructor removes an unpublished staging folder. The names in
/// `owned` are the command's outputs: publish() moves each one the staging folder holds over the
/// old one (a folder such as images/ is replaced whole) and removes from DIR those it does not
/// hold (a table or figure of an earlier run). Other files in DIR are never touched. Staging
/// folders of processes that no longer exist (killed) are removed when the next one is made.
class StagedOutput {
 public:
  StagedOutput(const std::string& dir, std::vector<std::string> owned);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::string& path() const { return staging_; }  ///< where to write the outputs
  void publish();

 private:
  std::string dir_, staging_;
  std::vector<std::string> owned_;
  bool created_ = false;  ///< DIR did not exist: removed again (if empty) when not published
  bool published_ = false;
};

/// The outputs `run` and `merge` own in their --out folder: results.json, the tables,
/// report.html and images/.
std::vector<std::string> run_output_names();

}  // namespace bathbench::harness
