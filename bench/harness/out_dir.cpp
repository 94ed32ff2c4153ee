#include "bench/harness/out_dir.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "bench/harness/tables.hpp"
#include "datasets/io/atomic_file.hpp"

namespace bathbench::harness {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStagingPrefix = ".bathbench-staging.";

bool writable_folder(const fs::path& p) {
  return ::access(p.c_str(), W_OK | X_OK) == 0;
}

}  // namespace

void check_out_dir(const std::string& dir, const std::string& command,
                   const std::vector<std::string>& owned_folders) {
  const std::string what = command + ": --out " + dir + ": ";
  if (dir.empty()) throw std::invalid_argument(command + ": --out is empty");
  std::error_code ec;
  const fs::path out(dir);
  const fs::file_status status = fs::status(out, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) {
      throw std::invalid_argument(what + "exists and is not a folder");
    }
    if (!writable_folder(out)) throw std::invalid_argument(what + "the folder is not writable");
    for (const std::string& name : owned_folders) {
      const fs::file_status s = fs::symlink_status(out / name, ec);
      if (fs::exists(s) && !fs::is_directory(s)) {
        throw std::invalid_argument(what + (out / name).string() +
                                    " exists and is not a folder (this command writes one there)");
      }
    }
    return;
  }
  // Not there yet: the nearest existing ancestor must be a folder we may create it in.
  fs::path ancestor = fs::absolute(out, ec).parent_path();
  while (!ancestor.empty() && !fs::exists(ancestor, ec) && ancestor != ancestor.root_path()) {
    ancestor = ancestor.parent_path();
  }
  if (!fs::is_directory(ancestor, ec)) {
    throw std::invalid_argument(what + "cannot be created: " + ancestor.string() +
                                " is not a folder");
  }
  if (!writable_folder(ancestor)) {
    throw std::invalid_argument(what + "cannot be created: " + ancestor.string() +
                                " is not writable");
  }
}

StagedOutput::StagedOutput(const std::string& dir, std::vector<std::string> owned)
    : dir_(dir), owned_(std::move(owned)) {
  created_ = fs::create_directories(dir_);
  remove_stale_temporaries(dir_, kStagingPrefix);
  staging_ = (fs::path(dir_) / (kStagingPrefix + std::to_string(::getpid()))).string();
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_);
}

StagedOutput::~StagedOutput() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (created_) fs::remove(dir_, ec);  // only if empty: nothing else was put there
}

void StagedOutput::publish() {
  // Each step is a rename inside one folder (one file system): a file is the old one or the
  // new one, never half of either. A folder is moved aside first, then removed.
  const fs::path out(dir_), staging(staging_);
  const fs::path aside = staging / ".replaced";
  fs::create_directory(aside);
  // First every old output that is not simply overwritten by a file of the same name goes
  // aside (a folder cannot be renamed over, and one not written this time must go), then the
  // new ones are renamed in.
  for (const std::string& name : owned_) {
    std::error_code ec;
    const fs::file_status fresh = fs::symlink_status(staging / name, ec);
    const fs::file_status old = fs::symlink_status(out / name, ec);
    if (!fs::exists(old)) continue;
    if (fs::is_regular_file(fresh) && fs::is_regular_file(old)) continue;
    fs::rename(out / name, aside / name);
  }
  for (const std::string& name : owned_) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(staging / name, ec))) fs::rename(staging / name, out / name);
  }
  published_ = true;
  std::error_code ec;
  fs::remove_all(staging, ec);  // the moved-aside folders and anything not owned
}

std::vector<std::string> run_output_names() {
  std::vector<std::string> names = {"results.json", "report.html", "images"};
  for (const std::string& table : table_file_names()) names.push_back(table);
  return names;
}

}  // namespace bathbench::harness
