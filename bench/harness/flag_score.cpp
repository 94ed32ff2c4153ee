#include "bench/harness/flag_score.hpp"

#include <algorithm>

namespace bathbench::harness {

void FlagScore::add(bool out_of_tolerance, bool flagged) {
  if (out_of_tolerance) {
    ++out_;
    out_flagged_ += flagged ? 1 : 0;
  } else {
    ++within_;
    within_flagged_ += flagged ? 1 : 0;
  }
  if (flagged && open_since_ < 0) {
    open_since_ = frame_;
    ++episodes_;
  }
  // Recovered: back within tolerance on an estimate the method trusts again.
  if (!flagged && !out_of_tolerance && open_since_ >= 0) {
    recovery_max_ = std::max(recovery_max_, frame_ - open_since_);
    open_since_ = -1;
  }
  ++frame_;
}

void FlagScore::write(nlohmann::json& record) const {
  using nlohmann::json;
  record["frames_out_flagged"] = out_flagged_;
  record["frames_within_flagged"] = within_flagged_;
  record["flag_recall"] = out_ > 0 ? json(double(out_flagged_) / out_) : json();
  record["false_alarm_rate"] = within_ > 0 ? json(double(within_flagged_) / within_) : json();
  record["flag_episodes"] = episodes_;
  record["recovery_frames_max"] = recovery_max_ >= 0 ? json(recovery_max_) : json();
  record["flags_unrecovered"] = open_since_ >= 0 ? 1 : 0;
}

}  // namespace bathbench::harness
