#pragma once
// The progress line on stderr (what runs, how far, elapsed, remaining) and the Ctrl-C flag that
// lets a run stop cleanly between two registrations.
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

/// While alive, the first SIGINT only sets a flag (the runner stops between runs); a second
/// one ends the process as usual.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool requested();
};

std::string format_duration(double seconds);  ///< "1:05", "1:02:03"

}  // namespace bathbench::harness
