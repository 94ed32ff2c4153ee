// The harness end to end on a small fake sequence with the `icp` backend: every record field,
// determinism apart from timings, shards that merge into the whole run, failures recorded as
// failed runs, Ctrl-C between runs, and the files written.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "bench/harness/merge.hpp"
#include "bench/harness/meta.hpp"
#include "bench/harness/outputs.hpp"
#include "bench/harness/runner.hpp"
#include "bench/harness/tables.hpp"
#include "datasets/io/atomic_file.hpp"
#include "fake_sequence.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

// A sequence as recorded data is (issue 18): the frames' points only, no labels, no meshes.
class WithoutTruth final : public SequenceSource {
 public:
  explicit WithoutTruth(std::unique_ptr<SequenceSource> inner) : inner_(std::move(inner)) {
    info_ = inner_->info();
    info_.has_meshes = false;
    info_.generator.clear();
  }
  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int index) const override {
    PointTable t = inner_->frame(index);
    t.label.clear();
    t.face.clear();
    t.u.clear();
    t.v.clear();
    return t;
  }
  Mesh mesh(int) const override { throw std::runtime_error("no meshes"); }
  std::optional<PointTable> background() const override { return std::nullopt; }

 private:
  std::unique_ptr<SequenceSource> inner_;
  SequenceInfo info_;
};

// A sequence with the robot in the view (issue 17 item 3): its manifest says so and frame i has
// (i + 1) / 10 of its back hidden (a made-up share the records must carry as given).
class WithOccluder final : public SequenceSource {
 public:
  explicit WithOccluder(std::unique_ptr<SequenceSource> inner) : inner_(std::move(inner)) {
    info_ = inner_->info();
    info_.generator["occluder"] = "{}";
  }
  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int index) const override { return inner_->frame(index); }
  Mesh mesh(int index) const override { return inner_->mesh(index); }
  std::optional<PointTable> background() const override { return inner_->background(); }
  std::optional<double> occluded_back_share(int index) const override { return (index + 1) / 10.0; }

 private:
  std::unique_ptr<SequenceSource> inner_;
  SequenceInfo info_;
};

// "scenario": "fake" with set keys frames, bend_mm, samples (per triangle), no_truth (any value:
// the sequence as recorded data, WithoutTruth), occluded (any value: WithOccluder).
std::unique_ptr<SequenceSource> open_fake(const SequenceSpec& spec) {
  test::FakeMotion motion;
  motion.total_angle_deg = 3.0;
  motion.total_translation_m = Eigen::Vector3d(0.008, -0.004, 0.006);
  if (spec.set.count("frames")) motion.frames = std::stoi(spec.set.at("frames"));
  if (spec.set.count("bend_mm")) motion.bend_m = std::stod(spec.set.at("bend_mm")) / 1000.0;
  if (spec.set.count("samples")) motion.samples_per_triangle = std::stoi(spec.set.at("samples"));
  auto fake = std::make_unique<test::FakeSequence>(motion);
  if (spec.set.count("no_truth")) return std::make_unique<WithoutTruth>(std::move(fake));
  if (spec.set.count("occluded")) return std::make_unique<WithOccluder>(std::move(fake));
  return fake;
}

// Without the baselines unless asked for (`baselines`: a JSON array).
Suite fake_suite(const std::string& sequences_json, const std::string& protocols = R"(["pair"])",
                 int warmup = 0, const std::string& baselines = "[]") {
  const std::string text = R"({"format": "bathbench.suite/1", "name": "fake", "repeats": 2, )"
                           R"("baselines": )" +
                           baselines + R"(, "variants": ["icp"], "warmup": )" +
                           std::to_string(warmup) + R"(, "protocols": )" + protocols +
                           R"(, "sequences": )" + sequences_json + "}";
  return parse_suite(json::parse(text), "fake_suite.json", "out");
}

RunOptions quiet() {
  RunOptions options;
  options.progress = false;
  options.command_line = "test";
  return options;
}

// A copy without the fields that hold times.
json without_times(const json& j) {
  if (j.is_object()) {
    json out = json::object();
    for (const auto& item : j.items()) {
      if (!is_time_field(item.key())) out[item.key()] = without_times(item.value());
    }
    return out;
  }
  if (j.is_array()) {
    json out = json::array();
    for (const auto& v : j) out.push_back(without_times(v));
    return out;
  }
  return j;
}

TEST(Run, PairAndTrackRecordsCarryEveryField) {
  const Suite suite =
      fake_suite(R"([{"scenario": "fake", "set": {"frames": 4}}])", R"(["pair", "track"])", 1);
  const RunOutcome outcome = run_suite(suite, quiet(), open_fake);
  EXPECT_FALSE(outcome.interrupted);
  const json& results = outcome.results;
  EXPECT_EQ(results.at("format"), "bathbench.results/1");
  const json& meta = results.at("meta");
  for (const char* key : {"git_revision", "compiler", "cxx_flags", "build_type", "threads",
                          "cpu_model", "date", "suite", "command_line"}) {
    EXPECT_TRUE(meta.contains(key)) << key;
  }
  EXPECT_EQ(meta.at("threads"), 1);
  EXPECT_EQ(meta.at("complete"), true);
  const json& runs = results.at("runs");
  ASSERT_EQ(runs.size(), 4u);  // (pair, track) x 2 repeats

  // The ground-truth correspondences: back points of frame 0 with a face.
  const PointTable frame0 = open_fake({"fake", {{"frames", "4"}}, ""})->frame(0);
  int n_truth = 0;
  for (std::size_t k = 0; k < frame0.size(); ++k) {
    n_truth += frame0.label[k] == kLabelBack && frame0.face[k] >= 0 ? 1 : 0;
  }
  for (const json& run : runs) {
    SCOPED_TRACE(run.dump());
    for (const char* key :
         {"backend",       "variant",      "scenario",     "subject",         "posture",
          "protocol",      "source_frame", "target_frame", "repeat",          "seed",
          "sequence",      "status",       "converged",    "T_target_source", "runtime_s",
          "stages_s",      "rmse_mm",      "rmse_x_mm",    "rmse_y_mm",       "rmse_z_mm",
          "floor_rmse_mm", "rot_err_deg",  "trans_err_mm", "nn_rmse_mm",      "n_points"}) {
      EXPECT_TRUE(run.contains(key)) << key;
    }
    EXPECT_EQ(run.at("backend"), "icp");
    EXPECT_EQ(run.at("subject"), "s1");
    EXPECT_EQ(run.at("posture"), "tilt");
    EXPECT_EQ(run.at("seed"), 7);
    EXPECT_EQ(run.at("sequence"), json::parse(R"({"scenario": "fake", "set": {"frames": "4"}})"));
    EXPECT_EQ(run.at("status"), "ok");
    EXPECT_EQ(run.at("T_target_source").size(), 16u);
    EXPECT_EQ(run.at("source_frame"), 0);
    EXPECT_EQ(run.at("target_frame"), 3);
    EXPECT_EQ(run.at("n_points"), n_truth);
    // A rigid motion: the floor is 0 up to float rounding of the mesh; ICP lands within 2 mm.
    EXPECT_LT(run.at("floor_rmse_mm").get<double>(), 0.01);
    EXPECT_LT(run.at("rmse_mm").get<double>(), 2.0);
    EXPECT_LT(run.at("nn_rmse_mm").get<double>(), 3.0);
    // The named stages are measured inside align() and never exceed the whole call; other_s
    // is what is left (by definition), so only the named ones are checked.
    double named = 0.0;
    for (const auto& item : run.at("stages_s").items()) {
      if (item.key() == "other_s") continue;
      EXPECT_GE(item.value().get<double>(), 0.0) << item.key();
      named += item.value().get<double>();
    }
    EXPECT_GT(run.at("stages_s").at("fine_s").get<double>(), 0.0);  // icp's one stage ran
    EXPECT_LE(named, run.at("runtime_s").get<double>());
    const json& T = run.at("T_target_source");
    EXPECT_EQ(T[12], 0.0);  // row-major: the last row is 0 0 0 1
    EXPECT_EQ(T[15], 1.0);
  }
  const json& track = runs[2];
  EXPECT_EQ(track.at("protocol"), "track");
  EXPECT_EQ(track.at("frame_latency_s").size(), 3u);  // frames 1..3
  EXPECT_EQ(track.at("frame_rmse_mm").size(), 3u);
  EXPECT_EQ(track.at("frame_index"), json::parse("[1, 2, 3]"));
  EXPECT_TRUE(track.contains("latency_median_s"));
  EXPECT_TRUE(track.contains("latency_p95_s"));
  EXPECT_NEAR(track.at("frame_rmse_mm").back().get<double>(), track.at("rmse_mm").get<double>(),
              1e-9);
}

TEST(Run, RecordsSayHowMuchOfTheBackTheOccluderHid) {
  const Suite suite = fake_suite(
      R"([{"scenario": "fake", "set": {"frames": 4, "occluded": 1}},
          {"scenario": "fake", "set": {"frames": 4}}])",
      R"(["pair", "track"])");
  const RunOutcome outcome = run_suite(suite, quiet(), open_fake);
  const json& runs = outcome.results.at("runs");
  ASSERT_EQ(runs.size(), 8u);  // 2 sequences x (pair, track) x 2 repeats
  int with = 0;
  for (const json& run : runs) {
    SCOPED_TRACE(run.dump());
    if (!run.at("sequence").at("set").contains("occluded")) {
      // Without the robot the records are as they were: no occlusion fields at all.
      for (const auto& item : run.items())
        EXPECT_EQ(item.key().find("occluded"), std::string::npos);
      continue;
    }
    ++with;
    EXPECT_DOUBLE_EQ(run.at("occluded_back_share_source").get<double>(), 0.1);  // frame 0
    EXPECT_DOUBLE_EQ(run.at("occluded_back_share_target").get<double>(), 0.4);  // frame 3
    if (run.at("protocol") == "track") {
      const json& per_frame = run.at("frame_occluded_back_share");  // frames 1, 2, 3
      ASSERT_EQ(per_frame.size(), 3u);
      EXPECT_DOUBLE_EQ(per_frame[0].get<double>(), 0.2);
      EXPECT_DOUBLE_EQ(per_frame[2].get<double>(), 0.4);
    } else {
      EXPECT_FALSE(run.contains("frame_occluded_back_share"));
    }
  }
  EXPECT_EQ(with, 4);
}

// The baselines (baselines.hpp) run like variants after the grid: identity leaves the transform
// at the identity, rigid_oracle lands on the floor in the pair and along the track; the
// variants' records do not change.
TEST(Run, BaselinesRunInEveryProtocolAndLandOnTheirDefinitions) {
  const std::string sequences = R"([{"scenario": "fake", "set": {"frames": 4, "bend_mm": 4}}])";
  const Suite with =
      fake_suite(sequences, R"(["pair", "track"])", 0, R"(["identity", "rigid_oracle"])");
  const Suite without = fake_suite(sequences, R"(["pair", "track"])");
  const json runs = run_suite(with, quiet(), open_fake).results.at("runs");
  const json plain = run_suite(without, quiet(), open_fake).results.at("runs");
  ASSERT_EQ(runs.size(), 12u);  // (pair, track) x (icp, identity, rigid_oracle) x 2 repeats
  ASSERT_EQ(plain.size(), 4u);
  for (std::size_t k = 0; k < plain.size(); ++k) {  // the variant's cells come first, unchanged
    EXPECT_EQ(without_times(runs[k]).dump(), without_times(plain[k]).dump());
  }
  int identities = 0, oracles = 0;
  for (const json& r : runs) {
    const std::string variant = r.at("variant");
    if (variant == "icp") {
      EXPECT_FALSE(r.contains("baseline"));
      continue;
    }
    EXPECT_EQ(r.at("baseline"), true);
    EXPECT_GE(r.at("cell").get<int>(), 2);  // 1 sequence x 2 protocols x 1 variant before them
    EXPECT_EQ(r.at("status"), "ok");
    const double floor_mm = r.at("floor_rmse_mm").get<double>();
    EXPECT_GT(floor_mm, 0.5);  // the sheet bends
    if (variant == "identity") {
      ++identities;
      const json I = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
      EXPECT_EQ(r.at("T_target_source"), I);
      EXPECT_GT(r.at("rmse_mm").get<double>(), floor_mm + 1.0);  // the sheet also moved
    } else {
      ++oracles;
      EXPECT_EQ(variant, "rigid_oracle");
      EXPECT_NEAR(r.at("rmse_mm").get<double>(), floor_mm, 1e-6);
      EXPECT_NEAR(r.at("trans_err_mm").get<double>(), 0.0, 1e-6);
      if (r.at("protocol") == "track") {  // every chained frame on its own floor
        for (const json& e : r.at("frame_rmse_mm")) EXPECT_TRUE(e.is_number());
      }
    }
  }
  EXPECT_EQ(identities, 4);
  EXPECT_EQ(oracles, 4);
}

// Issue 18: a sequence without ground truth runs in pair, track and session; the surface
// metrics, fitness and timing are there, the ground-truth fields null, the tables say "n/a (no
// ground truth)", and the session protocol says it needs ground truth.
TEST(Run, WithoutGroundTruthTheSurfaceMetricsRemain) {
  const std::string sequences = R"([{"scenario": "fake", "set": {"frames": 4, "no_truth": 1}}])";
  const Suite suite = fake_suite(sequences, R"(["pair", "track", "session"])", 0,
                                 R"(["identity", "rigid_oracle"])");
  const json results = run_suite(suite, quiet(), open_fake).results;
  std::map<std::string, double> nn;  // protocol/variant -> nn_rmse_mm (last repeat)
  int sessions = 0;
  for (const json& r : results.at("runs")) {
    const std::string protocol = r.at("protocol"), variant = r.at("variant");
    if (protocol == "session") {
      ++sessions;
      EXPECT_EQ(r.at("status").get<std::string>().rfind("session protocol: needs ground truth", 0),
                0u)
          << r.at("status");
      continue;
    }
    EXPECT_EQ(r.at("n_points"), 0) << r.dump();
    for (const char* key : {"rmse_mm", "floor_rmse_mm", "rmse_normal_mm", "rot_err_deg"}) {
      EXPECT_TRUE(r.at(key).is_null()) << key;
    }
    if (variant == "rigid_oracle") {
      EXPECT_NE(r.at("status").get<std::string>().find("no ground truth"), std::string::npos);
      continue;
    }
    EXPECT_EQ(r.at("status"), "ok") << r.dump();
    EXPECT_EQ(r.at("inputs"), "all_points");
    for (const char* key : {"nn_rmse_mm", "nn_rmse_x_mm", "nn_rmse_y_mm", "nn_rmse_z_mm",
                            "nn_voxel_rmse_mm", "nn_voxel_rmse_z_mm", "runtime_s"}) {
      EXPECT_TRUE(r.at(key).is_number()) << key << " " << r.dump();
    }
    nn[protocol + "/" + variant] = r.at("nn_rmse_mm").get<double>();
    if (protocol == "pair" && variant == "icp") {
      EXPECT_GT(r.at("fitness_mm").get<double>(), 0.0);
    }
    if (protocol == "track") {
      ASSERT_EQ(r.at("frame_nn_rmse_mm").size(), 3u);
      for (const json& e : r.at("frame_nn_rmse_mm")) EXPECT_TRUE(e.is_number());
      for (const json& e : r.at("frame_rmse_mm")) EXPECT_TRUE(e.is_null());
    }
  }
  EXPECT_EQ(sessions, 3);  // icp, identity, rigid_oracle
  // Registration pulls the sheet's surfaces together, measured without ground truth.
  EXPECT_LT(nn.at("pair/icp"), 0.5 * nn.at("pair/identity"));
  EXPECT_LT(nn.at("track/icp"), 0.5 * nn.at("track/identity"));

  const std::string table2 = rmse_table(results).markdown, track = track_table(results).markdown;
  EXPECT_NE(table2.find("| n/a (no ground truth) | n/a (no ground truth) |"), std::string::npos)
      << table2;
  EXPECT_NE(track.find("n/a (no ground truth)"), std::string::npos) << track;
  // The synthetic run keeps its numbers where the columns had them.
  const json synthetic =
      run_suite(fake_suite(R"([{"scenario": "fake", "set": {"frames": 4}}])"), quiet(), open_fake)
          .results;
  EXPECT_EQ(rmse_table(synthetic).markdown.find("n/a"), std::string::npos);
}

TEST(Run, SameInputsGiveTheSameBytesApartFromTimes) {
  const Suite suite =
      fake_suite(R"([{"scenario": "fake", "set": {"frames": 3}}])", R"(["pair", "track"])");
  const json a = run_suite(suite, quiet(), open_fake).results;
  const json b = run_suite(suite, quiet(), open_fake).results;
  EXPECT_EQ(without_times(a).dump(), without_times(b).dump());
  EXPECT_NE(a.at("runs")[0].at("runtime_s"), nullptr);
}

TEST(Run, TwoShardsMergeIntoTheWholeRun) {
  const Suite suite = fake_suite(
      R"([{"scenario": "fake", "set": {"frames": 3}},
          {"scenario": "fake", "set": {"frames": 3, "bend_mm": 4}}])",
      R"(["pair", "track"])");
  const json whole = run_suite(suite, quiet(), open_fake).results;
  RunOptions first = quiet(), second = quiet();
  first.shard = {1, 2};
  second.shard = {2, 2};
  const json a = run_suite(suite, first, open_fake).results;
  const json b = run_suite(suite, second, open_fake).results;
  EXPECT_EQ(a.at("runs").size() + b.at("runs").size(), whole.at("runs").size());
  const json merged = merge_results({b, a}, {"b.json", "a.json"});  // any order
  EXPECT_EQ(without_times(merged.at("runs")).dump(), without_times(whole.at("runs")).dump());
  EXPECT_EQ(merged.at("meta").at("complete"), true);
  EXPECT_EQ(merged.at("meta").at("parts").size(), 2u);
  EXPECT_EQ(merged.at("meta").at("parts")[0].at("host"), a.at("meta").at("host"));
  EXPECT_THROW(merge_results({a, a}, {"a.json", "a.json"}), std::invalid_argument);
  json other = b;
  other["meta"]["suite"]["content"]["repeats"] = 3;
  EXPECT_THROW(merge_results({a, other}, {"a.json", "other.json"}), std::invalid_argument);
}

// The message merge_results throws, "" when it does not.
std::string merge_error(const std::vector<json>& parts, const std::vector<std::string>& names) {
  try {
    merge_results(parts, names);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Run, MergeNamesMissingAndUnfinishedShards) {
  const Suite suite = fake_suite(
      R"([{"scenario": "fake", "set": {"frames": 3}},
          {"scenario": "fake", "set": {"frames": 3, "bend_mm": 4}}])",
      R"(["pair", "track"])");
  std::vector<json> shard(3);
  for (int k = 1; k <= 3; ++k) {
    RunOptions options = quiet();
    options.shard = {k, 3};
    shard[k - 1] = run_suite(suite, options, open_fake).results;
  }
  EXPECT_EQ(merge_error(shard, {"1.json", "2.json", "3.json"}), "");
  // Shard 2 of 3 absent: named, whatever the order of the others.
  const std::string missing = merge_error({shard[2], shard[0]}, {"3.json", "1.json"});
  EXPECT_NE(missing.find("shards missing: 2/3"), std::string::npos) << missing;
  // Shard 3 stopped by a signal (meta.complete false, its last cell's records gone).
  json stopped = shard[2];
  stopped["meta"]["complete"] = false;
  stopped["runs"].erase(stopped["runs"].end() - 1);
  const std::string unfinished = merge_error({shard[0], shard[1], stopped}, {"1", "2", "3.json"});
  EXPECT_NE(unfinished.find("3/3 (3.json)"), std::string::npos) << unfinished;
  EXPECT_EQ(unfinished.find("missing"), std::string::npos) << unfinished;
  // --partial merges what is there and lists what is not.
  const json some = merge_results({shard[0], stopped}, {"1.json", "3.json"}, true);
  EXPECT_EQ(some.at("meta").at("complete"), false);
  EXPECT_EQ(some.at("meta").at("missing_shards"), json::array({"2/3"}));
  EXPECT_EQ(some.at("meta").at("incomplete_shards"), json::array({"3/3 (3.json)"}));
  EXPECT_EQ(some.at("runs").size(), shard[0].at("runs").size() + stopped.at("runs").size());
  // Another split, or the same shard twice, is refused.
  json other_split = shard[1];
  other_split["meta"]["shard"] = "2/4";
  EXPECT_NE(merge_error({shard[0], other_split}, {"1.json", "x.json"}).find("another split"),
            std::string::npos);
  EXPECT_NE(merge_error({shard[0], shard[0]}, {"1.json", "1b.json"}).find("in two parts"),
            std::string::npos);
  // A merged file merges again (its meta.shards count), alone or not at all with a shard of it.
  const json whole = merge_results(shard, {"1.json", "2.json", "3.json"});
  EXPECT_EQ(merge_error({whole}, {"merged.json"}), "");
  EXPECT_NE(merge_error({whole, shard[1]}, {"merged.json", "2.json"}).find("in two parts"),
            std::string::npos);
}

TEST(Run, ABackendThatThrowsIsAFailedRunAndTheSuiteGoesOn) {
  const Suite suite =
      fake_suite(R"([{"scenario": "fake", "set": {"samples": 0}}, {"scenario": "fake"}])");
  const json runs = run_suite(suite, quiet(), open_fake).results.at("runs");
  ASSERT_EQ(runs.size(), 4u);
  for (int r = 0; r < 2; ++r) {
    const std::string status = runs[r].at("status");
    EXPECT_EQ(status.rfind("error: ", 0), 0u) << status;
    EXPECT_EQ(runs[r].at("converged"), false);
    EXPECT_TRUE(runs[r].at("rmse_mm").is_null());
    EXPECT_TRUE(runs[r].at("T_target_source").is_null());
  }
  EXPECT_EQ(runs[2].at("status"), "ok");
  EXPECT_EQ(runs[3].at("status"), "ok");
}

TEST(Run, NoRigidEstimateBeatsTheFloorOfABendingSheet) {
  const Suite suite = fake_suite(R"([{"scenario": "fake", "set": {"bend_mm": 6}}])");
  const json runs = run_suite(suite, quiet(), open_fake).results.at("runs");
  for (const json& run : runs) {
    EXPECT_GT(run.at("floor_rmse_mm").get<double>(), 0.5);
    EXPECT_GE(run.at("rmse_mm").get<double>(), run.at("floor_rmse_mm").get<double>() - 1e-9);
  }
}

TEST(Run, StopRequestStopsBetweenRunsAndMarksResultsIncomplete) {
  const Suite suite = fake_suite(R"([{"scenario": "fake"}, {"scenario": "fake"}])");
  RunOptions options = quiet();
  int calls = 0;
  options.stop_requested = [&] { return ++calls > 3; };  // after the first cell's runs
  const RunOutcome outcome = run_suite(suite, options, open_fake);
  EXPECT_TRUE(outcome.interrupted);
  EXPECT_EQ(outcome.results.at("meta").at("complete"), false);
  EXPECT_LT(outcome.results.at("runs").size(), 4u);
}

TEST(Run, OutputsAreWrittenWholeAndReadBack) {
  const Suite suite = fake_suite(R"([{"scenario": "fake"}])", R"(["pair", "track"])");
  const json results = run_suite(suite, quiet(), open_fake).results;
  const std::string dir = std::string(BATHBENCH_BINARY_DIR) + "/test_harness_outputs";
  std::filesystem::remove_all(dir);
  write_run_outputs(dir, results);
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    files.insert(entry.path().filename().string());
  }
  const std::set<std::string> expected = {
      "results.json",    "table1_runtime.md", "table1_runtime.csv", "table2_rmse.md",
      "table2_rmse.csv", "table_track.md",    "table_track.csv"};
  for (const auto& name : expected) EXPECT_TRUE(files.count(name)) << name;
  for (const auto& name : files) {
    EXPECT_TRUE(expected.count(name) || name == "images" || name == "report.html")
        << "unexpected file " << name;  // no temporary left behind
  }
  EXPECT_EQ(read_results(dir + "/results.json"), results);
  EXPECT_NE(read_file(dir + "/table2_rmse.md").find("| tilting | ICP |"), std::string::npos);
}

}  // namespace
}  // namespace bathbench::harness
