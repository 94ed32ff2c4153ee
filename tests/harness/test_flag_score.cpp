// Issue 15's failure awareness score on hand-made frame sequences: which flags caught a frame out
// of tolerance, which were false alarms, and how long the path took to come back.
#include <gtest/gtest.h>

#include "bench/harness/flag_score.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

json score(const std::vector<std::pair<bool, bool>>& frames) {  // (out of tolerance, flagged)
  FlagScore s;
  for (const auto& [out, flagged] : frames) s.add(out, flagged);
  json r;
  s.write(r);
  return r;
}

TEST(FlagScore, CountsCaughtFramesFalseAlarmsAndRecovery) {
  // Frames 0-9: out at 2, 3, 4, 7; flagged at 3, 4 (caught) and 8 (a false alarm).
  const json r = score({{false, false},
                        {false, false},
                        {true, false},
                        {true, true},
                        {true, true},
                        {false, false},  // back within tolerance unflagged: 2 frames after 3
                        {false, false},
                        {true, false},
                        {false, true},
                        {false, false}});  // recovered 1 frame after 8
  EXPECT_EQ(r.at("frames_out_flagged"), 2);
  EXPECT_EQ(r.at("frames_within_flagged"), 1);
  EXPECT_DOUBLE_EQ(r.at("flag_recall").get<double>(), 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(r.at("false_alarm_rate").get<double>(), 1.0 / 6.0);
  EXPECT_EQ(r.at("flag_episodes"), 2);
  EXPECT_EQ(r.at("recovery_frames_max"), 2);
  EXPECT_EQ(r.at("flags_unrecovered"), 0);
}

TEST(FlagScore, AnEpisodeStaysOpenUntilAnUnflaggedFrameWithinTolerance) {
  // A flag, then a frame out of tolerance unflagged, then flagged again: one episode that is
  // still open at the end.
  const json r = score({{false, false}, {true, true}, {true, false}, {false, true}});
  EXPECT_EQ(r.at("flag_episodes"), 1);
  EXPECT_EQ(r.at("flags_unrecovered"), 1);
  EXPECT_TRUE(r.at("recovery_frames_max").is_null());
  EXPECT_DOUBLE_EQ(r.at("flag_recall").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r.at("false_alarm_rate").get<double>(), 0.5);
}

TEST(FlagScore, WithoutFramesOfAKindItsShareIsNull) {
  const json none_out = score({{false, false}, {false, true}});
  EXPECT_TRUE(none_out.at("flag_recall").is_null());
  EXPECT_DOUBLE_EQ(none_out.at("false_alarm_rate").get<double>(), 0.5);
  const json all_out = score({{true, false}, {true, false}});
  EXPECT_TRUE(all_out.at("false_alarm_rate").is_null());
  EXPECT_DOUBLE_EQ(all_out.at("flag_recall").get<double>(), 0.0);
  EXPECT_EQ(all_out.at("flag_episodes"), 0);
}

}  // namespace
}  // namespace bathbench::harness
