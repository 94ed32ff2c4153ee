// The landmark error (issue 18): its formula by hand, records and tables of a run with
// landmarks against the same run without (which must not change), and a generated folder's skin
// markers against the ground truth: identity, the rigid oracle and a known wrong transform.
#include <gtest/gtest.h>

#include <filesystem>

#include "algorithms/registration/registry.hpp"
#include "bench/harness/landmark_error.hpp"
#include "bench/harness/meta.hpp"
#include "bench/harness/runner.hpp"
#include "bench/harness/sequences.hpp"
#include "bench/harness/tables.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"
#include "fake_sequence.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

TEST(LandmarkError, RmsMaxAndCountOverTheSharedNames) {
  LandmarkFrame moved, target;
  moved["a"] = Eigen::Vector3d(0.0, 0.0, 1.0);
  moved["b"] = Eigen::Vector3d(0.003, 0.004, 1.0);  // 5 mm off
  moved["only_source"] = Eigen::Vector3d(9, 9, 9);
  target["a"] = Eigen::Vector3d(0.0, 0.0, 1.0);
  target["b"] = Eigen::Vector3d(0.0, 0.0, 1.0);
  target["only_target"] = Eigen::Vector3d(-9, -9, -9);
  const LandmarkError e = landmark_error(moved, target);
  EXPECT_EQ(e.count, 2);
  EXPECT_NEAR(e.rmse_mm, std::sqrt(25.0 / 2.0), 1e-9);  // sqrt((0^2 + 5^2) / 2)
  EXPECT_NEAR(e.max_mm, 5.0, 1e-9);
  const LandmarkError none = landmark_error({{"x", Eigen::Vector3d::Zero()}}, target);
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.rmse_mm) && std::isnan(none.max_mm));
  json record;
  put_landmark_error(record, none);
  EXPECT_TRUE(record.at("landmark_rmse_mm").is_null());
  EXPECT_EQ(record.at("landmarks"), 0);
  // move_landmarks applies the motion to every point, keeping the names.
  const LandmarkFrame shifted = move_landmarks(
      moved,
      [](const Eigen::Vector3d& p) -> Eigen::Vector3d { return p + Eigen::Vector3d(1, 0, 0); });
  EXPECT_EQ(shifted.at("b"), Eigen::Vector3d(1.003, 0.004, 1.0));
  EXPECT_EQ(shifted.size(), 3u);
}

// A registration that is wrong by a known amount: always 10 mm along the camera's x.
const Eigen::Vector3d kOffset(0.010, 0.0, 0.0);
class FixedOffset final : public Backend {
 public:
  std::string name() const override { return "fixed_offset_for_test"; }
  std::string label() const override { return "fixed 10 mm offset (test only)"; }
  std::string description() const override { return "answers a 10 mm shift along x"; }
  SettingsTable& settings() override { return settings_; }
  RegistrationResult align_impl(const Cloud&, const Cloud&, const Eigen::Isometry3d&) override {
    RegistrationResult r;
    r.T_target_source.translation() = kOffset;
    r.converged = true;
    r.status = "ok";
    return r;
  }

 private:
  SettingsTable settings_;
};

void register_once() {
  static const bool done = [] {
    register_backend({"fixed_offset_for_test", [] { return std::make_unique<FixedOffset>(); }});
    return true;
  }();
  (void)done;
}

// The fake sheet with four of its mesh vertices as named landmarks, moved with it; "d" is not
// seen in the last frame (occluded).
class WithLandmarks final : public SequenceSource {
 public:
  explicit WithLandmarks(std::unique_ptr<SequenceSource> inner) : inner_(std::move(inner)) {
    const int n = inner_->info().frame_count;
    marks_.frames.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const Mesh m = inner_->mesh(i);
      const std::pair<const char*, int> names[] = {{"a", 0}, {"b", 27}, {"c", 60}, {"d", 98}};
      for (const auto& [name, vertex] : names) {
        if (i == n - 1 && std::string(name) == "d") continue;
        marks_.frames[static_cast<std::size_t>(i)][name] = m.vertices[vertex].cast<double>();
      }
    }
  }
  const SequenceInfo& info() const override { return inner_->info(); }
  PointTable frame(int index) const override { return inner_->frame(index); }
  Mesh mesh(int index) const override { return inner_->mesh(index); }
  std::optional<PointTable> background() const override { return inner_->background(); }
  const Landmarks* landmarks() const override { return &marks_; }

 private:
  std::unique_ptr<SequenceSource> inner_;
  Landmarks marks_;
};

std::unique_ptr<SequenceSource> open_fake(const SequenceSpec& spec) {
  test::FakeMotion motion;
  motion.frames = 4;
  motion.total_angle_deg = 3.0;
  motion.total_translation_m = Eigen::Vector3d(0.008, -0.004, 0.006);
  auto fake = std::make_unique<test::FakeSequence>(motion);
  if (spec.set.count("landmarks")) return std::make_unique<WithLandmarks>(std::move(fake));
  return fake;
}

// The results of pair and track over `sequences` with `variants` and both baselines.
json run(const std::string& sequences, const std::string& variants, const SequenceOpener& open) {
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "landmarks", "repeats": 1, "warmup": 0,
          "protocols": ["pair", "track"], "baselines": ["identity", "rigid_oracle"],
          "variants": )" +
      variants + R"(, "sequences": )" + sequences + "}";
  RunOptions quiet;
  quiet.progress = false;
  quiet.command_line = "test";
  return run_suite(parse_suite(json::parse(text), "landmarks.json", "out"), quiet, open).results;
}

// A record without its time fields and the landmark keys.
json comparable(const json& record) {
  json out = record;
  for (const char* key :
       {"landmark_rmse_mm", "landmark_max_mm", "landmarks", "frame_landmark_rmse_mm", "sequence"}) {
    out.erase(key);
  }
  for (auto it = out.begin(); it != out.end();) {
    it = is_time_field(it.key()) ? out.erase(it) : std::next(it);
  }
  return out;
}

// By hand: sqrt(mean |p_0 + offset - p_last|^2) over the names in both.
double by_hand_mm(const LandmarkFrame& first, const LandmarkFrame& last,
                  const Eigen::Vector3d& offset, int* count = nullptr) {
  double sum = 0.0;
  int n = 0;
  for (const auto& [name, p] : first) {
    if (!last.count(name)) continue;
    sum += (p + offset - last.at(name)).squaredNorm();
    ++n;
  }
  if (count) *count = n;
  return 1000.0 * std::sqrt(sum / n);
}

TEST(LandmarkRun, RecordsGainTheKeysOnlyWithLandmarksAndNothingElseChanges) {
  register_once();
  const std::string variants = R"(["icp", "fixed_offset_for_test"])";
  const json with = run(R"([{"scenario": "fake", "set": {"landmarks": 1}}])", variants, open_fake);
  const json without = run(R"([{"scenario": "fake"}])", variants, open_fake);
  ASSERT_EQ(with.at("runs").size(), 8u);  // 2 protocols x (2 variants + 2 baselines)
  ASSERT_EQ(without.at("runs").size(), 8u);

  SequenceSpec plain;
  plain.scenario = "fake";
  const WithLandmarks marks(open_fake(plain));
  const LandmarkFrame& first = marks.landmarks()->frames.front();
  const LandmarkFrame& last = marks.landmarks()->frames.back();
  int shared = 0;
  const double own_motion_mm = by_hand_mm(first, last, Eigen::Vector3d::Zero(), &shared);
  ASSERT_EQ(shared, 3);  // "d" occluded in the last frame
  EXPECT_GT(own_motion_mm, 5.0);
  for (std::size_t k = 0; k < 8; ++k) {
    const json& r = with.at("runs")[k];
    const json& o = without.at("runs")[k];
    for (const char* key : {"landmark_rmse_mm", "landmark_max_mm", "landmarks"}) {
      EXPECT_FALSE(o.contains(key)) << key;
    }
    EXPECT_FALSE(o.contains("frame_landmark_rmse_mm"));
    // The landmarks add their keys and change nothing else.
    EXPECT_EQ(comparable(r), comparable(o)) << r.at("variant") << " " << r.at("protocol");
    const std::string variant = r.at("variant"), protocol = r.at("protocol");
    ASSERT_EQ(r.at("status"), "ok") << variant;
    EXPECT_EQ(r.at("landmarks"), 3) << variant;
    const double rmse = r.at("landmark_rmse_mm").get<double>();
    if (protocol == "track") {
      ASSERT_EQ(r.at("frame_landmark_rmse_mm").size(), 3u);
      EXPECT_DOUBLE_EQ(r.at("frame_landmark_rmse_mm").back().get<double>(), rmse);
    }
    if (variant == "identity") {
      EXPECT_NEAR(rmse, own_motion_mm, 1e-9) << protocol;  // the markers' own motion
    } else if (variant == "fixed_offset_for_test") {
      // Track chains the offset once per step: 3 steps.
      const double steps = protocol == "track" ? 3.0 : 1.0;
      EXPECT_NEAR(rmse, by_hand_mm(first, last, steps * kOffset), 1e-9) << protocol;
    } else if (variant == "rigid_oracle") {
      // The sheet moves rigidly, so the best rigid transform of its skin puts every landmark
      // home up to the float rounding of the mesh (well under 1 um).
      EXPECT_LT(rmse, 1e-3) << protocol;
      EXPECT_LT(r.at("landmark_max_mm").get<double>(), 1e-3) << protocol;
    } else {
      EXPECT_LT(rmse, 0.5 * own_motion_mm) << protocol;  // icp moves the markers most of the way
    }
  }
  // A landmark column only where some record has one.
  EXPECT_NE(rmse_table(with).markdown.find("landmark RMSE (mm)"), std::string::npos);
  EXPECT_NE(track_table(with).markdown.find("final landmark RMSE (mm)"), std::string::npos);
  EXPECT_NE(rmse_table(with).csv.find(",landmark_rmse_mm,landmark_max_mm\n"), std::string::npos);
  EXPECT_EQ(rmse_table(without).markdown.find("landmark RMSE"), std::string::npos);
  EXPECT_EQ(track_table(without).markdown.find("landmark RMSE"), std::string::npos);
  EXPECT_EQ(rmse_table(without).csv.find("landmark_"), std::string::npos);
  EXPECT_EQ(track_table(without).csv.find("landmark_"), std::string::npos);
}

// A folder written by generate's path (write_sequence with the synthetic skin markers) and run
// as a recorded sequence: the markers against the ground truth.
TEST(LandmarkRun, GeneratedSkinMarkersAgainstGroundTruth) {
  register_once();
  const fs::path dir =
      fs::temp_directory_path() / ("bathbench_landmarks_" + std::to_string(::getpid())) / "arch_s1";
  fs::remove_all(dir.parent_path());
  const auto synthetic =
      make_synthetic_sequence(std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/arch.json",
                              {"frames=3", "camera.width=212", "camera.height=120"});
  SequenceWriteOptions options;
  options.landmarks_at = [&](int i) { return synthetic->skin_landmarks(i); };
  ASSERT_TRUE(write_sequence(*synthetic, dir.string(), options));
  const auto folder = open_sequence_folder(dir.string());
  ASSERT_NE(folder->landmarks(), nullptr);
  const LandmarkFrame& first = folder->landmarks()->frames.front();
  const LandmarkFrame& last = folder->landmarks()->frames.back();
  ASSERT_EQ(first.size(), 5u);  // three on the spine, one on each scapula
  ASSERT_EQ(last.size(), 5u);
  // Where the names say, in the camera frame (x right, y down): the spine from top to bottom,
  // the scapulae either side of it and above the middle of the spine.
  const auto at = [&](const char* name) { return first.at(name); };
  EXPECT_LT(at("spine_upper").y(), at("spine_middle").y());
  EXPECT_LT(at("spine_middle").y(), at("spine_lower").y());
  EXPECT_LT(at("scapula_left").x(), at("spine_middle").x());
  EXPECT_GT(at("scapula_right").x(), at("spine_middle").x());
  EXPECT_LT(at("scapula_left").y(), at("spine_middle").y());
  EXPECT_NEAR(at("scapula_left").y(), at("scapula_right").y(), 0.03);
  const double own_motion_mm = by_hand_mm(first, last, Eigen::Vector3d::Zero());

  const json results = run(R"([{"folder": ")" + dir.string() + R"("}])",
                           R"(["fixed_offset_for_test"])", open_sequence);
  ASSERT_EQ(results.at("runs").size(), 6u);
  for (const json& r : results.at("runs")) {
    const std::string variant = r.at("variant"), protocol = r.at("protocol");
    ASSERT_EQ(r.at("status"), "ok") << variant << " " << protocol;
    EXPECT_EQ(r.at("landmarks"), 5);
    const double rmse = r.at("landmark_rmse_mm").get<double>();
    const double floor = r.at("floor_rmse_mm").get<double>();
    std::cout << variant << " " << protocol << ": landmark RMSE " << rmse << " mm, max "
              << r.at("landmark_max_mm") << " mm; GT RMSE " << r.at("rmse_mm") << ", floor "
              << floor << "; markers' own motion " << own_motion_mm << " mm\n";
    if (variant == "identity") {
      EXPECT_NEAR(rmse, own_motion_mm, 1e-9);
    } else if (variant == "fixed_offset_for_test") {
      const double steps = protocol == "track" ? 2.0 : 1.0;
      EXPECT_NEAR(rmse, by_hand_mm(first, last, steps * kOffset), 1e-9);
    } else {
      // The oracle is the best rigid fit of the whole back's skin; each marker keeps its own
      // share of the bending a rigid T cannot follow, so its error is of the floor's size.
      EXPECT_LT(rmse, 2.0 * floor);
      EXPECT_LT(rmse, 0.25 * own_motion_mm);
    }
  }
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace bathbench::harness
