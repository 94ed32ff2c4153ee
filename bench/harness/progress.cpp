#include "bench/harness/progress.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>

namespace bathbench::harness {
namespace {

volatile std::sig_atomic_t g_signal = 0;  // the first SIGINT or SIGTERM, 0 for none

extern "C" void on_stop_signal(int signal_number) {
  g_signal = signal_number;
  std::signal(SIGINT, SIG_DFL);  // a second signal ends the process at once
  std::signal(SIGTERM, SIG_DFL);
  const char message[] = "\ninterrupted: stopping after the current step (again to kill)\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof(message) - 1);
}

}  // namespace

std::string format_duration(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

Progress::Progress(int total, bool enabled)
    : total_(total),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::set_task(const std::string& task) {
  task_ = task;
  if (tty_) draw("");
}

void Progress::tick(const std::string& detail) {
  ++done_;
  draw(detail);
}

void Progress::draw(const std::string& detail) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string remaining =
      done_ > 0 ? "~" + format_duration(elapsed / done_ * (total_ - done_)) : "?";
  const int width = 20;
  const int filled = total_ > 0 ? width * done_ / total_ : width;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  char head[64];
  std::snprintf(head, sizeof head, "[%s] %d/%d", bar.c_str(), done_, total_);
  std::string line = std::string(head) + "  " + task_ + (detail.empty() ? "" : " | " + detail) +
                     "  elapsed " + format_duration(elapsed) + "  remaining " + remaining;
  if (tty_) {
    std::cerr << "\r\033[K" << line << std::flush;
  } else {
    std::cerr << line << "\n";
  }
}

void Progress::finish(const std::string& message) {
  if (!enabled_) return;
  if (tty_) std::cerr << "\n";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::cerr << message << " (" << done_ << " runs in " << format_duration(elapsed) << ")\n";
}

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  for (const int s : {SIGINT, SIGTERM}) {
    // A signal ignored when we started (nohup, a shell's background job) stays ignored.
    if (std::signal(s, on_stop_signal) == SIG_IGN) std::signal(s, SIG_IGN);
  }
}

InterruptGuard::~InterruptGuard() {
  for (const int s : {SIGINT, SIGTERM}) {
    if (std::signal(s, SIG_DFL) == SIG_IGN) std::signal(s, SIG_IGN);
  }
}

bool InterruptGuard::requested() {
  return g_signal != 0;
}

int InterruptGuard::exit_code() {
  return g_signal != 0 ? 128 + g_signal : 0;
}

}  // namespace bathbench::harness
