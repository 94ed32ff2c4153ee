#pragma once
// Running a user's command for the `exec` backend (issue 18 item 3): the command string split
// into words without a shell, the child started in a process group of its own, timed with its
// own wall and CPU time, and the whole group killed when it outlasts its timeout.
#include <string>
#include <vector>

namespace bathbench {

/// Splits `command` into argv words the way a POSIX shell splits a simple command, without
/// running one: words are separated by blanks; '...' keeps everything literally; "..." keeps
/// blanks and takes \" and \\ as escapes; outside quotes a backslash keeps the next character.
/// No variables, globs, pipes or redirections. Throws std::invalid_argument on an unclosed quote
/// or a trailing backslash.
std::vector<std::string> split_command(const std::string& command);

struct ProcessRun {
  bool timed_out = false;  ///< the group was killed after the timeout
  int exit_code = -1;      ///< when it exited
  int signal = 0;          ///< when a signal ended it (SIGKILL after a timeout)
  double wall_s = 0.0;     ///< [s] from the spawn to the reaped exit
  double cpu_s = 0.0;      ///< [s] user + system CPU of the child and what it waited for
  std::string log_tail;    ///< the end of its stdout and stderr (at most 2,000 characters)
};

/// Runs argv[0] (looked up in PATH when it has no '/') with `argv`, stdin from /dev/null,
/// stdout and stderr into `log_path`, `env` (NAME=value) added to the environment. Waits at
/// most `timeout_s`, then kills the child's process group (SIGKILL) and reports timed_out;
/// whatever the command leaves running in its group is killed when it exits too. Throws
/// std::invalid_argument when the program is not found or not executable, std::runtime_error
/// when the system refuses to start it.
ProcessRun run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                       double timeout_s, const std::string& log_path);

}  // namespace bathbench
