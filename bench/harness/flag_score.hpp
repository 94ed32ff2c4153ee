#pragma once
// Failure awareness (issue 15): does a method's own flag mark the frames whose path is out of the
// brush tolerance, and does the path come back after it? A frame is flagged when the estimate in
// use there came from a registration the method itself refused (its status was not ok, so the
// dynamic path stayed where it was) or whose moved path its path check found off the observed
// back (algorithms/pipeline/path_check.hpp). Counted per scored frame of a session; the memory
// does not grow with the session.
#include <nlohmann/json.hpp>

namespace bathbench::harness {

class FlagScore {
 public:
  /// The next scored frame: is any path point out of tolerance, and is its estimate flagged?
  void add(bool out_of_tolerance, bool flagged);

  /// Writes `frames_out_flagged`, `frames_within_flagged`, `flag_recall` (the share of the
  /// out-of-tolerance frames that were flagged; null without any), `false_alarm_rate` (the share
  /// of the frames within tolerance that were flagged; null without any), `flag_episodes` (an
  /// episode opens at a flagged frame and closes at the first later frame within tolerance and
  /// not flagged), `recovery_frames_max` (the most frames an episode stayed open; null when none
  /// closed) and `flags_unrecovered` (1 when an episode is still open at the session's end).
  void write(nlohmann::json& record) const;

 private:
  int frame_ = 0;
  int out_ = 0, out_flagged_ = 0, within_ = 0, within_flagged_ = 0;
  int episodes_ = 0, recovery_max_ = -1;
  int open_since_ = -1;  ///< the first flagged frame of the open episode, -1 when none is open
};

}  // namespace bathbench::harness
