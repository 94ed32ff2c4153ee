#pragma once
// The progress line on stderr (what runs, how far, elapsed, remaining) and the SIGINT/SIGTERM
// flag that lets a run stop cleanly between two registrations.
#include <chrono>
#include <string>

namespace bathbench::harness {

class Progress {
 public:
  /// `total` runs (warm-up and timed); nothing is printed when `enabled` is false.
  Progress(int total, bool enabled);
  void set_task(const std::string& task);  ///< e.g. "paper | tilt s1 | pair"
  void tick(const std::string& detail);    ///< one run done
  void finish(const std::string& message);

 private:
  void draw(const std::string& detail);

  int total_;
  int done_ = 0;
  bool enabled_;
  bool tty_;
  std::string task_;
  std::chrono::steady_clock::time_point start_;
};

/// While alive, the first SIGINT or SIGTERM (what Slurm and CI time limits send) only sets a
/// flag: the command stops at its next check, writes what finished and exits with exit_code().
/// A second signal ends the process as usual. A signal ignored at start (nohup) stays ignored.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool requested();
  static int exit_code();  ///< 128 + the signal, the shell's convention: 130 SIGINT, 143 SIGTERM
};

std::string format_duration(double seconds);  ///< "1:05", "1:02:03"

}  // namespace bathbench::harness
