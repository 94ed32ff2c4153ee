#include "algorithms/registration/exec_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace bathbench {
namespace {

std::string tail_of(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string all = text.str();
  if (all.size() > max_chars) all = "..." + all.substr(all.size() - max_chars);
  while (!all.empty() && (all.back() == '\n' || all.back() == ' ')) all.pop_back();
  return all;
}

// The environment with `extra` (NAME=value) set over it.
std::vector<std::string> environment_with(const std::vector<std::string>& extra) {
  std::vector<std::string> out;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& x : extra) replaced = replaced || x.substr(0, x.find('=')) == name;
    if (!replaced) out.push_back(entry);
  }
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

std::vector<char*> c_strings(std::vector<std::string>& words) {
  std::vector<char*> out;
  for (auto& w : words) out.push_back(w.data());
  out.push_back(nullptr);
  return out;
}

// Blocks until `pid` has exited or `timeout_s` passed; true when it has exited (not reaped).
// A pidfd (Linux 5.3) wakes on the exit itself; without one, polls every millisecond.
bool wait_for_exit(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
  for (;;) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    siginfo_t info{};
    if (::waitid(P_PID, pid, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid) {
      if (pidfd >= 0) ::close(pidfd);
      return true;
    }
    if (left <= 0) {
      if (pidfd >= 0) ::close(pidfd);
      return false;
    }
    if (pidfd >= 0) {
      pollfd p{pidfd, POLLIN, 0};
      ::poll(&p, 1, static_cast<int>(std::min(left * 1e3 + 1, 1e6)));
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
}

}  // namespace

std::vector<std::string> split_command(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t k = 0; k < command.size(); ++k) {
    const char c = command[k];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else if (c == '\'') {
      const auto close = command.find('\'', k + 1);
      if (close == std::string::npos) {
        throw std::invalid_argument("unclosed ' in the command '" + command + "'");
      }
      word += command.substr(k + 1, close - k - 1);
      k = close;
      in_word = true;
    } else if (c == '"') {
      for (++k;; ++k) {
        if (k >= command.size()) {
          throw std::invalid_argument("unclosed \" in the command '" + command + "'");
        }
        if (command[k] == '"') break;
        if (command[k] == '\\' && k + 1 < command.size() &&
            (command[k + 1] == '"' || command[k + 1] == '\\')) {
          ++k;
        }
        word += command[k];
      }
      in_word = true;
    } else if (c == '\\') {
      if (k + 1 >= command.size()) {
        throw std::invalid_argument("trailing \\ in the command '" + command + "'");
      }
      word += command[++k];
      in_word = true;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

ProcessRun run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                       double timeout_s, const std::string& log_path) {
  if (argv.empty()) throw std::invalid_argument("the command is empty");
  std::vector<std::string> args = argv;
  std::vector<std::string> envs = environment_with(env);
  std::vector<char*> c_args = c_strings(args);
  std::vector<char*> c_envs = c_strings(envs);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // A group of its own, so that a timeout kills what the command started too; default signal
  // handling and an empty mask, whatever the harness has set for itself.
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGALRM, SIGCHLD}) sigaddset(&defaults, s);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);

  ProcessRun run;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int error =
      ::posix_spawnp(&pid, args[0].c_str(), &files, &attr, c_args.data(), c_envs.data());
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (error == ENOENT) {
    throw std::invalid_argument("command '" + args[0] + "' not found" +
                                (args[0].find('/') == std::string::npos ? " in PATH" : ""));
  }
  if (error == EACCES || error == ENOEXEC || error == EISDIR) {
    throw std::invalid_argument("command '" + args[0] + "' is not executable (" +
                                std::strerror(error) + ")");
  }
  if (error != 0) {
    throw std::runtime_error("command '" + args[0] +
                             "' could not be started: " + std::strerror(error));
  }

  run.timed_out = !wait_for_exit(pid, timeout_s);
  if (run.timed_out) ::kill(-pid, SIGKILL);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The group id stays reserved while a member lives, so this reaches only the command's own
  // leftovers (a background child it did not wait for).
  ::kill(-pid, SIGKILL);
  run.cpu_s = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) +
              double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  run.log_tail = tail_of(log_path, 2000);
  return run;
}

}  // namespace bathbench
