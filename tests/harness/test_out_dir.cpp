// The --out folder (issue 16): checked before any work, filled in one step, earlier outputs the
// command owns replaced or removed, other files kept; the git probe writes nothing; SIGTERM is
// handled like SIGINT.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "bench/harness/meta.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/progress.hpp"
#include "datasets/io/atomic_file.hpp"

namespace bathbench::harness {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("bathbench_out_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(OutDir, CheckedBeforeAnyWork) {
  const fs::path root = scratch("check");
  write_file_atomically((root / "file").string(), "x");
  EXPECT_EQ(error_of([&] { check_out_dir((root / "file").string(), "run"); }),
            "run: --out " + (root / "file").string() + ": exists and is not a folder");
  EXPECT_NE(error_of([&] {
              check_out_dir((root / "file" / "sub").string(), "plan");
            }).find("cannot be created: " + (root / "file").string() + " is not a folder"),
            std::string::npos);
  fs::create_directories(root / "used");
  write_file_atomically((root / "used" / "images").string(), "not a folder");
  EXPECT_NE(error_of([&] {
              check_out_dir((root / "used").string(), "run", {"images"});
            }).find("images exists and is not a folder"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { check_out_dir((root / "new" / "deeper").string(), "run"); }), "");
  EXPECT_FALSE(fs::exists(root / "new"));  // checking creates nothing
  EXPECT_EQ(error_of([&] { check_out_dir(root.string(), "merge", {"images"}); }), "");
  EXPECT_EQ(entries(root), 2u);
}

TEST(OutDir, PublishReplacesOwnedOutputsAndKeepsTheRest) {
  const fs::path out = scratch("publish");
  // An earlier run: a table this run does not write, old figures, and a file of the user's.
  write_file_atomically((out / "results.json").string(), "old");
  write_file_atomically((out / "table3_path.md").string(), "old");
  fs::create_directories(out / "images");
  write_file_atomically((out / "images" / "old.png").string(), "old");
  write_file_atomically((out / "notes.txt").string(), "mine");
  {
    StagedOutput staged(out.string(),
                        {"results.json", "table1_runtime.md", "table3_path.md", "images"});
    const fs::path stage = staged.path();
    EXPECT_EQ(stage.parent_path(), out);
    write_file_atomically((stage / "results.json").string(), "new");
    write_file_atomically((stage / "table1_runtime.md").string(), "new");
    fs::create_directories(stage / "images");
    write_file_atomically((stage / "images" / "new.png").string(), "new");
    // Until publish(), the folder holds what it had.
    EXPECT_EQ(read_file((out / "results.json").string()), "old");
    staged.publish();
  }
  EXPECT_EQ(read_file((out / "results.json").string()), "new");
  EXPECT_EQ(read_file((out / "table1_runtime.md").string()), "new");
  EXPECT_FALSE(fs::exists(out / "table3_path.md"));
  EXPECT_TRUE(fs::exists(out / "images" / "new.png"));
  EXPECT_FALSE(fs::exists(out / "images" / "old.png"));
  EXPECT_EQ(read_file((out / "notes.txt").string()), "mine");
  EXPECT_EQ(entries(out), 4u);  // results, table1, images, notes: no staging folder left
}

TEST(OutDir, FailureBeforePublishChangesNothing) {
  const fs::path root = scratch("fail");
  write_file_atomically((root / "results.json").string(), "old");
  try {
    StagedOutput staged(root.string(), {"results.json"});
    write_file_atomically((fs::path(staged.path()) / "results.json").string(), "half");
    throw std::runtime_error("a cell failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file((root / "results.json").string()), "old");
  EXPECT_EQ(entries(root), 1u);
  // A folder the command created for nothing is removed again.
  try {
    StagedOutput staged((root / "fresh").string(), {"results.json"});
    throw std::runtime_error("a cell failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(root / "fresh"));
}

TEST(OutDir, StagingOfAKilledRunIsSwept) {
  const fs::path out = scratch("stale");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // `child` now names no process
  const fs::path stale = out / (".bathbench-staging." + std::to_string(child));
  fs::create_directories(stale / "images");
  const fs::path live = out / (".bathbench-staging." + std::to_string(::getppid()));
  fs::create_directories(live);
  StagedOutput staged(out.string(), {"results.json"});
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

// `git status` writes .git/index back (under index.lock) when a file's stat data changed; the
// probe must not. The plain command is run too, so the test shows it can tell the difference.
TEST(GitProbe, ReadOnlyInTheSourceTree) {
  const fs::path repo = scratch("git");
  const std::string git = "git -C '" + repo.string() + "' ";
  ASSERT_EQ(std::system((git + "init -q && " + git +
                         "-c user.email=t@t -c user.name=t commit -q "
                         "--allow-empty -m 0")
                            .c_str()),
            0);
  write_file_atomically((repo / "f.txt").string(), "x\n");
  ASSERT_EQ(
      std::system((git + "add f.txt && " + git + "-c user.email=t@t -c user.name=t commit -q -m 1")
                      .c_str()),
      0);
  const auto index_id = [&] {
    struct stat st {};
    ::stat((repo / ".git" / "index").c_str(), &st);
    return std::make_pair(st.st_ino, st.st_mtim.tv_nsec + 1000000000LL * st.st_mtim.tv_sec);
  };
  const auto touch = [&] {  // same bytes, new mtime: only the index's stat cache is stale
    fs::last_write_time(repo / "f.txt",
                        fs::last_write_time(repo / "f.txt") + std::chrono::hours(1));
  };
  touch();
  const auto before = index_id();
  const GitState state = probe_git(repo.string());
  EXPECT_EQ(state.revision.size(), 40u);
  EXPECT_FALSE(state.dirty);
  EXPECT_EQ(index_id(), before);
  EXPECT_FALSE(fs::exists(repo / ".git" / "index.lock"));
  ASSERT_EQ(std::system((git + "status --porcelain > /dev/null").c_str()), 0);
  EXPECT_NE(index_id(), before) << "plain git status no longer rewrites the index here";
  write_file_atomically((repo / "f.txt").string(), "changed\n");
  EXPECT_TRUE(probe_git(repo.string()).dirty);
  EXPECT_TRUE(probe_git((repo / "none").string()).revision.empty());
}

// SIGTERM (Slurm, CI time limits) sets the same flag as SIGINT; the exit code tells them apart.
TEST(InterruptGuard, SigtermAndSigintAreHandled) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const pid_t child = ::fork();
    if (child == 0) {
      InterruptGuard guard;
      ::raise(sig);  // handled: the process goes on
      ::_exit(InterruptGuard::requested() ? InterruptGuard::exit_code() : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "signal " << sig << " killed the process";
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  }
}

}  // namespace
}  // namespace bathbench::harness
