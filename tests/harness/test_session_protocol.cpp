// The session protocol (issue 14) on a short session: one record per clock with every frame
// scored, the baselines beside the backend, the realtime clock missing frames while a backend is
// busy, the ideal clock deterministic, Table 4, and the suite's session options checked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>

#include "bench/gate/results_file.hpp"
#include "bench/harness/runner.hpp"
#include "bench/harness/sequences.hpp"
#include "bench/harness/session_protocol.hpp"
#include "bench/harness/tables.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"
#include "fake_sequence.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kSuiteFile = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/suites/test.json";

// A 0.4 s session at full resolution (segmentation needs the real pixel density): a 10-degree
// tilt over 0.3 s, 13 frames at 30 fps.
std::string session_file() {
  // One file per process: ctest runs this binary's tests in parallel processes, and a rewrite
  // (truncate, then write) under another test's reader made it see a truncated file.
  const fs::path path = fs::temp_directory_path() /
                        ("bathbench_test_session_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << R"({"format": "bathbench.session/1", "name": "short", "subject": "s1",
      "body": "procedural", "seed": 3, "fps": 30.0, "start_hold_s": 0.1,
      "segments": [{"posture": "tilt", "amplitude_deg": 10.0, "duration_s": 0.3}],
      "drift": {"trunk_sigma_deg": 0.3, "arm_sigma_deg": 1.0, "pelvis_sigma_mm": 1.0}})";
  return path.string();
}

Suite session_suite(const std::string& session, const std::string& variants,
                    const std::string& baselines) {
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "session_test", "repeats": 1, "warmup": 0,
          "protocols": ["session"], "variants": )" +
      variants + R"(, "baselines": )" + baselines + R"(, "session": )" + session +
      R"(, "sequences": [{"scenario": ")" + session_file() + R"("}]})";
  return parse_suite(json::parse(text), kSuiteFile, "out");
}

const json* find(const json& runs, const std::string& variant, const std::string& clock) {
  for (const json& r : runs) {
    if (r.at("variant") == variant && r.at("clock") == clock) return &r;
  }
  return nullptr;
}

void expect_consistent(const json& r) {
  SCOPED_TRACE(r.at("variant").get<std::string>() + " " + r.at("clock").get<std::string>());
  EXPECT_EQ(r.at("status"), "ok");
  const int scored = r.at("frames_scored");
  EXPECT_EQ(scored, r.at("frames").get<int>() - 1);
  EXPECT_EQ(r.at("frames_registered").get<int>() + r.at("frames_missed").get<int>(), scored);
  for (const char* key :
       {"frame_time_s", "frame_path_rmse_mm", "frame_within_tolerance", "frame_latency_s",
        "frame_gt_rmse_mm", "frame_floor_rmse_mm", "frame_estimate_of"}) {
    EXPECT_EQ(r.at(key).size(), static_cast<std::size_t>(scored)) << key;
  }
  const double within = r.at("within_tolerance");
  EXPECT_GE(within, 0.0);
  EXPECT_LE(within, 1.0);
  EXPECT_GE(r.at("worst_frame_path_rmse_mm").get<double>(),
            r.at("path_rmse_mm").get<double>() - 1e-9);  // the worst frame is no better than all
}

TEST(SessionProtocol, ScoresEveryFrameBesideTheBaselinesOnBothClocks) {
  const fs::path out =
      fs::temp_directory_path() / ("bathbench_test_session_protocol_" + std::to_string(::getpid()));
  fs::remove_all(out);
  RunOptions options;
  options.progress = false;
  options.out_dir = out.string();
  const Suite suite = session_suite(R"({"clocks": ["ideal", "realtime"]})", R"(["fast_track"])",
                                    R"(["identity", "rigid_oracle"])");
  const json results = run_suite(suite, options, open_sequence).results;
  const json& runs = results.at("runs");
  // fast_track and the oracle on both clocks; the static path once (it is clock-independent).
  ASSERT_EQ(runs.size(), 5u);
  for (const json& r : runs) expect_consistent(r);
  const json* still = find(runs, "identity", "ideal");
  const json* oracle = find(runs, "rigid_oracle", "ideal");
  const json* ideal = find(runs, "fast_track", "ideal");
  ASSERT_TRUE(still && oracle && ideal && find(runs, "fast_track", "realtime"));
  EXPECT_EQ(find(runs, "identity", "realtime"), nullptr);
  EXPECT_EQ(ideal->at("frames_missed"), 0);
  // The ideal clock uses each frame's own estimate; the realtime one an earlier frame's.
  const json& ideal_of = ideal->at("frame_estimate_of");
  const json& realtime_of = find(runs, "fast_track", "realtime")->at("frame_estimate_of");
  for (std::size_t k = 0; k < ideal_of.size(); ++k) {
    EXPECT_EQ(ideal_of[k], static_cast<int>(k) + 1);
    EXPECT_LT(realtime_of[k].get<int>(), static_cast<int>(k) + 1);
  }
  // The oracle stands on the rigid floor at every frame, so it ends with no drift and its path
  // is closer to the truth than a path that never moves, on the session and on its last frame.
  EXPECT_NEAR(oracle->at("drift_mm").get<double>(), 0.0, 1e-6);
  EXPECT_LT(oracle->at("path_rmse_mm").get<double>(), still->at("path_rmse_mm").get<double>());
  EXPECT_LT(oracle->at("frame_path_rmse_mm").back().get<double>(),
            still->at("frame_path_rmse_mm").back().get<double>());
  EXPECT_GT(still->at("drift_mm").get<double>(), 5.0);
  // Table 4: the static path heads both clocks' rows, and the gain over it is that difference.
  const Table t = session_table(results);
  std::size_t rows = 0;
  for (std::size_t at = t.markdown.find("| (any) |"); at != std::string::npos;
       at = t.markdown.find("| (any) |", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 2u);
  EXPECT_NE(t.csv.find(",ideal,fast_track,fast_track,false,"), std::string::npos);
  // Keyframe figures: a quarter, half, three quarters, the end and the worst, per clock.
  int figures = 0;
  for (const auto& e : fs::directory_iterator(out / "images"))
    figures += e.path().extension() == ".png" && e.path().filename().string().find(
                                                     "fast-track-ideal-chain") != std::string::npos
                   ? 1
                   : 0;
  EXPECT_EQ(figures, 5);
  fs::remove_all(out);
}

// Identity after spending `cpu_s` of CPU time: a registration that takes that long (and, with
// `refuse`, one the backend itself flags as failed).
class BusyBackend : public Backend {
 public:
  explicit BusyBackend(double cpu_s, bool refuse = false) : cpu_s_(cpu_s), refuse_(refuse) {}
  std::string name() const override { return "busy"; }
  std::string label() const override { return "busy"; }
  std::string description() const override { return "test"; }
  SettingsTable& settings() override { return settings_; }

 private:
  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    const double until = process_cpu_s() + cpu_s_;
    volatile double sink = 0.0;
    while (process_cpu_s() < until) sink = sink + 1.0;
    RegistrationResult r;
    r.T_target_source = T_guess;
    r.converged = !refuse_;
    r.status = refuse_ ? "refused" : "ok";
    r.n_source = static_cast<int>(source.points.size());
    r.n_target = static_cast<int>(target.points.size());
    return r;
  }
  bool keeps_guess_by_design() const override { return true; }
  double cpu_s_;
  bool refuse_;
  SettingsTable settings_;
};

json run_busy_on(const SequenceSource& sequence, const Suite& suite, double cpu_s,
                 bool refuse = false, const Overrides& pipeline = {}) {
  BusyBackend backend(cpu_s, refuse);
  const ProtocolContext c{sequence,
                          backend,
                          suite,
                          1,
                          0,
                          json{{"variant", "busy"}, {"backend", "busy"}, {"protocol", "session"}},
                          [] { return false; },
                          [](const std::string&) {},
                          "",
                          nullptr,
                          pipeline};
  const auto records = run_session(c);
  EXPECT_EQ(records.size(), suite.session.clocks.size());
  return records.empty() ? json() : json(records);
}

json run_busy(const Suite& suite, double cpu_s, bool refuse = false,
              const Overrides& pipeline = {}) {
  return run_busy_on(*make_synthetic_sequence(session_file()), suite, cpu_s, refuse, pipeline);
}

// Issue 15's failure awareness, on the ideal clock where every frame is scored with its own
// registration: the flagged frames (refused, or moved and path-flagged: never both) split into
// those out of tolerance and those within it.
void expect_flags_add_up(const json& r) {
  const int flagged = r.at("frames_flagged").get<int>() + r.at("frames_path_flagged").get<int>();
  EXPECT_EQ(r.at("path_flagged_frames").size(), r.at("frames_path_flagged").get<std::size_t>());
  EXPECT_EQ(r.at("frames_out_flagged").get<int>() + r.at("frames_within_flagged").get<int>(),
            flagged);
  const int out = r.at("frames_out_of_tolerance");
  const int within = r.at("frames_scored").get<int>() - out;
  if (out > 0) {
    EXPECT_DOUBLE_EQ(r.at("flag_recall").get<double>(),
                     r.at("frames_out_flagged").get<double>() / out);
  } else {
    EXPECT_TRUE(r.at("flag_recall").is_null());
  }
  if (within > 0) {
    EXPECT_DOUBLE_EQ(r.at("false_alarm_rate").get<double>(),
                     r.at("frames_within_flagged").get<double>() / within);
  }
}

TEST(SessionProtocol, AMethodThatRefusesEveryFrameFlagsThemAllAndNeverRecovers) {
  const json r = run_busy(session_suite(R"({"clocks": ["ideal"]})", R"(["icp"])", "[]"), 0.0, true);
  ASSERT_TRUE(r.is_array());
  expect_consistent(r[0]);
  expect_flags_add_up(r[0]);
  EXPECT_EQ(r[0].at("frames_flagged"), r[0].at("frames_scored"));
  EXPECT_EQ(r[0].at("flag_episodes"), 1);
  EXPECT_EQ(r[0].at("flags_unrecovered"), 1);
  EXPECT_TRUE(r[0].at("recovery_frames_max").is_null());
  // The static path it keeps is within tolerance on some frames: each of those a false alarm.
  if (r[0].at("frames_out_of_tolerance").get<int>() < r[0].at("frames_scored").get<int>()) {
    EXPECT_DOUBLE_EQ(r[0].at("false_alarm_rate").get<double>(), 1.0);
  }
}

TEST(SessionProtocol, AMethodThatAcceptsEveryFrameWithoutAPathCheckRaisesNoFlag) {
  const json r = run_busy(session_suite(R"({"clocks": ["ideal"]})", R"(["icp"])", "[]"), 0.0, false,
                          {{"dynamic.path_check", "false"}});
  ASSERT_TRUE(r.is_array());
  expect_flags_add_up(r[0]);
  EXPECT_EQ(r[0].at("path_check"), false);
  EXPECT_EQ(r[0].at("frames_flagged"), 0);
  EXPECT_EQ(r[0].at("frames_path_flagged"), 0);
  for (const json& v : r[0].at("frame_path_check_max_mm")) EXPECT_TRUE(v.is_null());
  EXPECT_EQ(r[0].at("flag_episodes"), 0);
  EXPECT_EQ(r[0].at("flags_unrecovered"), 0);
  EXPECT_EQ(r[0].at("false_alarm_rate").is_null(),
            r[0].at("frames_out_of_tolerance") == r[0].at("frames_scored"));
  if (!r[0].at("false_alarm_rate").is_null()) {
    EXPECT_EQ(r[0].at("false_alarm_rate").get<double>(), 0.0);
  }
}

// A session where the back bends away from a path that stays put (an identity "registration"
// the method accepts every time): 20 degrees of arch over 0.4 s.
std::string bending_session_file() {
  const fs::path path = fs::temp_directory_path() /
                        ("bathbench_test_session_arch_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << R"({"format": "bathbench.session/1", "name": "arch_short", "subject": "s1",
      "body": "procedural", "seed": 4, "fps": 30.0, "start_hold_s": 0.1,
      "segments": [{"posture": "arch", "amplitude_deg": 20.0, "duration_s": 0.4}]})";
  return path.string();
}

TEST(SessionProtocol, ThePathCheckFlagsTheFramesWhereTheBackBendsAwayFromThePath) {
  const json r = run_busy_on(*make_synthetic_sequence(bending_session_file()),
                             session_suite(R"({"clocks": ["ideal"]})", R"(["icp"])", "[]"), 0.0,
                             false, {{"dynamic.path_check", "true"}});
  ASSERT_TRUE(r.is_array());
  const json& s = r[0];
  expect_consistent(s);
  expect_flags_add_up(s);
  EXPECT_EQ(s.at("path_check"), true);
  EXPECT_EQ(s.at("frames_flagged"), 0);  // nothing refused: every flag is the path check's
  EXPECT_GT(s.at("frames_out_of_tolerance").get<int>(), 0);
  EXPECT_GT(s.at("frames_path_flagged").get<int>(), 0);
  // Frame by frame against the truth along the normal (frame_path_normal_max_mm): a frame
  // clearly out (beyond 12 mm by three times the D455's 1.4 mm depth noise there) is flagged,
  // one clearly in (below the 10.5 mm threshold by as much) is not. Frames in between may go
  // either way, the check's noise decides.
  std::set<int> flagged;
  for (const json& j : s.at("path_flagged_frames")) flagged.insert(j.get<int>());
  const json& truth = s.at("frame_path_normal_max_mm");
  const json& seen = s.at("frame_path_check_max_mm");
  int clear_out = 0, clear_in = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const int frame = static_cast<int>(k) + 1;
    const double normal_max = truth[k].get<double>();
    ASSERT_FALSE(seen[k].is_null());
    if (normal_max > 12.0 + 4.2) {
      ++clear_out;
      EXPECT_TRUE(flagged.count(frame)) << "frame " << frame << ": " << normal_max << " mm";
    } else if (normal_max < 10.5 - 4.2) {
      ++clear_in;
      EXPECT_FALSE(flagged.count(frame)) << "frame " << frame << ": " << normal_max << " mm";
    }
  }
  EXPECT_GT(clear_out, 0);
  EXPECT_GT(clear_in, 0);
}

TEST(SessionProtocol, ABusyBackendMissesTheFramesThatArriveMeanwhile) {
  // 0.1 s per registration: three frames arrive while it works, so at most every fourth frame is
  // registered; the path in use lags by at least the registration time.
  const json r = run_busy(session_suite(R"({"clocks": ["realtime"]})", R"(["icp"])", "[]"), 0.1);
  ASSERT_TRUE(r.is_array());
  expect_consistent(r[0]);
  const int scored = r[0].at("frames_scored");
  EXPECT_LE(r[0].at("frames_registered").get<int>(), (scored + 3) / 4);
  EXPECT_GT(r[0].at("frames_missed").get<int>(), 0);
  EXPECT_GE(r[0].at("latency_median_s").get<double>(), 0.1);
  EXPECT_GE(r[0].at("lag_max_s").get<double>(), 0.1);
}

TEST(SessionProtocol, TheIdealClockIgnoresTimeAndFollowsTheStride) {
  const json r = run_busy(
      session_suite(R"({"clocks": ["ideal"], "stride": {"busy": 3}})", R"(["icp"])", "[]"), 0.1);
  ASSERT_TRUE(r.is_array());
  expect_consistent(r[0]);
  // Frames 3, 6, 9 and the last (12) of 1..12.
  EXPECT_EQ(r[0].at("frames_registered"), 4);
  EXPECT_EQ(r[0].at("stride"), 3);
  EXPECT_EQ(r[0].at("frame_estimate_of")[2], 3);  // frame 3 registered as it arrives
  EXPECT_EQ(r[0].at("frame_estimate_of")[4], 3);  // frame 5 uses frame 3's estimate
}

TEST(SessionProtocol, ASessionThatCannotStartIsAFailedRunTheGateCanRead) {
  // A small sheet is no seated body: frame 0's segmentation finds no back.
  test::FakeMotion motion;
  motion.frames = 4;
  const json r = run_busy_on(test::FakeSequence(motion),
                             session_suite(R"({"clocks": ["ideal"]})", R"(["icp"])", "[]"), 0.0);
  ASSERT_TRUE(r.is_array());
  EXPECT_NE(r[0].at("status"), "ok");
  EXPECT_EQ(r[0].at("converged"), false);
  for (const char* key : {"runtime_s", "within_tolerance", "worst_frame_path_rmse_mm"})
    EXPECT_TRUE(r[0].at(key).is_null()) << key;
  json results = {{"format", "bathbench.results/1"}, {"meta", json::object()}, {"runs", r}};
  results["runs"][0]["cell"] = 0;
  results["runs"][0]["scenario"] = "fake";
  results["runs"][0]["subject"] = "s1";
  results["runs"][0]["posture"] = "tilt";
  EXPECT_NO_THROW(gate::check_results(results, "x.json"));
}

TEST(SessionProtocol, TheIdealClockGivesTheSameScoresEveryRun) {
  const Suite suite = session_suite(R"({"clocks": ["ideal"]})", R"(["fast_track"])", "[]");
  RunOptions options;
  options.progress = false;
  json a = run_suite(suite, options, open_sequence).results.at("runs").at(0);
  json b = run_suite(suite, options, open_sequence).results.at("runs").at(0);
  for (json* r : {&a, &b}) {
    for (const char* timing : {"runtime_s", "latency_median_s", "latency_p99_s", "latency_max_s",
                               "latency_wall_median_s", "frame_latency_s"}) {
      r->erase(timing);
    }
  }
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(SessionProtocol, SuiteOptionsAreChecked) {
  const auto parse = [](const std::string& session) {
    return session_suite(session, R"(["icp"])", "[]");
  };
  EXPECT_THROW(parse(R"({"clocks": ["wall"]})"), std::invalid_argument);
  EXPECT_THROW(parse(R"({"clocks": []})"), std::invalid_argument);
  EXPECT_THROW(parse(R"({"clocks": ["ideal", "ideal"]})"), std::invalid_argument);
  EXPECT_THROW(parse(R"({"stride": {"icp": 0}})"), std::invalid_argument);
  EXPECT_THROW(parse(R"({"budget": 1})"), std::invalid_argument);
  try {
    check_suite(parse(R"({"stride": {"no_such_backend": 2}})"));
    ADD_FAILURE() << "a stride for an unknown variant was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("session.stride.no_such_backend"), std::string::npos);
  }
  EXPECT_EQ(parse(R"({"stride": {"icp": 4}})").session.stride_for("icp", "icp"), 4);
  EXPECT_EQ(parse("{}").session.stride_for("other", "other"), 1);
}

}  // namespace
}  // namespace bathbench::harness
