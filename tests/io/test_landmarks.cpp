// landmarks.json (issue 18): the reader's checks, one bad input at a time, mm converted, the
// file found beside sequence.json when a folder opens, and written back by write_sequence.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/sequence/landmarks.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "test_support.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// `frames` is the JSON text of the frames array.
std::string file_with(const std::string& frames, const std::string& unit = "m") {
  return R"({"format": "bathbench.landmarks/1", "unit": ")" + unit + R"(", "frames": )" + frames +
         "}";
}

// The message read_landmarks throws for `text` (4 frames), or "" when it reads.
std::string error_of(const std::string& text) {
  const fs::path path = test::scratch_dir() / "landmarks.json";
  write(path, text);
  try {
    read_landmarks(path.string(), 4);
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << "names the file: " << message;
    return message;
  }
  return "";
}

TEST(Landmarks, ReadsPointsPerFrameWithMissingNames) {
  const fs::path path = test::scratch_dir() / "landmarks.json";
  write(path,
        file_with(R"([{"frame": 0, "points": {"C7": [0.01, -0.2, 0.9], "T12": [0, 0.1, 0.95]}},
                            {"frame": 2, "points": {"C7": [0.02, -0.21, 0.91]}}])"));
  const Landmarks marks = read_landmarks(path.string(), 3);
  ASSERT_EQ(marks.frames.size(), 3u);
  EXPECT_EQ(marks.frames[0].size(), 2u);
  EXPECT_TRUE(marks.frames[1].empty());   // not listed: nothing seen there
  ASSERT_EQ(marks.frames[2].size(), 1u);  // T12 occluded in frame 2
  EXPECT_EQ(marks.frames[2].at("C7"), Eigen::Vector3d(0.02, -0.21, 0.91));
  EXPECT_EQ(marks.frames[0].at("T12"), Eigen::Vector3d(0, 0.1, 0.95));
}

TEST(Landmarks, MillimetresAreConvertedToMetres) {
  const fs::path path = test::scratch_dir() / "landmarks.json";
  write(path, file_with(R"([{"frame": 1, "points": {"a": [10, -200, 900]}}])", "mm"));
  const Landmarks marks = read_landmarks(path.string(), 2);
  EXPECT_NEAR((marks.frames[1].at("a") - Eigen::Vector3d(0.01, -0.2, 0.9)).norm(), 0.0, 1e-15);
}

TEST(Landmarks, WrittenTextReadsBackBitForBit) {
  Landmarks marks;
  marks.frames.resize(3);
  marks.frames[0]["spine_upper"] = Eigen::Vector3d(0.1 / 3.0, -0.123456789012345, 0.9876543210987);
  marks.frames[2]["spine_upper"] = Eigen::Vector3d(1e-9, 2.0 / 7.0, 19.5);
  marks.frames[2]["scapula_left"] = Eigen::Vector3d(-0.2, 0.0, 1.0);
  const fs::path path = test::scratch_dir() / "landmarks.json";
  write(path, landmarks_json(marks));
  const Landmarks back = read_landmarks(path.string(), 3);
  ASSERT_EQ(back.frames.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(back.frames[i], marks.frames[i]) << i;
  EXPECT_EQ(landmarks_json(back), landmarks_json(marks));
}

TEST(Landmarks, EveryBadInputIsRefusedWithWhatIsWrong) {
  const std::string ok_point = R"({"frame": 0, "points": {"a": [0, 0, 1]}})";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"{\"format\": ", "not valid JSON"},
      {file_with(R"([{"frame": 0, "points": {"a": [NaN, 0, 1]}}])"),
       "NaN and Infinity are not JSON"},
      {file_with(R"([{"frame": 0, "points": {"a": [Infinity, 0, 1]}}])"), "NaN and Infinity"},
      {file_with(R"([{"frame": 0, "points": {"a": [1e400, 0, 1]}}])"), "out of range"},
      {"[1, 2]", "(top level): expected an object"},
      {R"({"unit": "m", "frames": []})", "format: missing"},
      {R"({"format": "bathbench.landmarks/2", "unit": "m", "frames": []})",
       "format: expected \"bathbench.landmarks/1\""},
      {R"({"format": "bathbench.landmarks/1", "frames": []})", "unit: missing"},
      {file_with("[]", "cm"), "unit: expected \"m\" or \"mm\", got 'cm'"},
      {file_with("{}"), "frames: expected an array"},
      {R"({"format": "bathbench.landmarks/1", "unit": "m", "frames": [], "extra": 1})",
       "'extra': unknown key"},
      {file_with("[3]"), "frames[0]: expected an object"},
      {file_with(R"([{"points": {}}])"), "frames[0].frame: expected an integer"},
      {file_with(R"([{"frame": 1.5, "points": {}}])"), "frames[0].frame: expected an integer"},
      {file_with(R"([{"frame": -1, "points": {}}])"), "-1 is not a frame of the sequence (0..3)"},
      {file_with(R"([{"frame": 4, "points": {}}])"), "4 is not a frame of the sequence (0..3)"},
      {file_with("[" + ok_point + ", " + ok_point + "]"),
       "frames[1].frame: frame 0 is given twice"},
      {file_with(R"([{"frame": 0}])"), "frames[0].points: expected an object"},
      {file_with(R"([{"frame": 0, "points": {}, "t": 0}])"), "frames[0].'t': unknown key"},
      {file_with(R"([{"frame": 0, "points": {"a": [0, 1]}}])"),
       "frames[0].points.a: expected 3 numbers"},
      {file_with(R"([{"frame": 0, "points": {"a": [0, 1, 2, 3]}}])"), "expected 3 numbers"},
      {file_with(R"([{"frame": 0, "points": {"a": [0, "1", 2]}}])"), "expected 3 numbers"},
      {file_with(R"([{"frame": 0, "points": {"a": {"x": 0}}}])"), "expected 3 numbers"},
      {file_with(R"([{"frame": 0, "points": {"a": [120, -340, 910]}}])"),
       "frames[0].points.a: more than 20 m from the camera: wrong units?"},
      {file_with(R"([{"frame": 0, "points": {"a": [0, 0, 25000]}}])", "mm"), "more than 20 m"},
      {file_with(R"([{"frame": 0, "points": {"a": [0, 0, 1], "a": [0, 0, 2]}}])"),
       "'a': given twice in one object"},
      {file_with(R"([{"frame": 0, "points": {"C 7": [0, 0, 1]}}])"), "a name must be 1-64"},
      {file_with(R"([{"frame": 0, "points": {"": [0, 0, 1]}}])"), "a name must be 1-64"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "input: " << c.text << "\nmessage: " << message;
  }
  // The limit is inclusive at 20 m and the sequence's last frame is one.
  EXPECT_EQ(error_of(file_with(R"([{"frame": 3, "points": {"a": [-20, 20, 20]}}])")), "");
}

// A folder whose frames exist (they are read only when asked for) and whose manifest is valid.
fs::path sequence_folder(int frames) {
  const fs::path dir = test::scratch_dir() / "seq";
  fs::create_directories(dir / "frames");
  std::string list;
  for (int i = 0; i < frames; ++i) {
    write(dir / frame_file_name(i), "");
    list += std::string(i ? ", " : "") + R"({"index": )" + std::to_string(i) + R"(, "t": )" +
            std::to_string(i) + R"(, "cloud": ")" + frame_file_name(i) + "\"}";
  }
  write(dir / "sequence.json",
        R"({"format": "bathbench.sequence/1", "name": "x", "fps": 1, "camera": {"width": 4,
            "height": 3, "fx": 2, "fy": 2, "cx": 1.5, "cy": 1}, "T_chair_camera": [1, 0, 0, 0,
            0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "frames": [)" +
            list + "]}");
  return dir;
}

TEST(Landmarks, AFolderReadsItsLandmarksWhenItOpens) {
  const fs::path dir = sequence_folder(3);
  EXPECT_EQ(open_sequence_folder(dir.string())->landmarks(), nullptr);  // none: no landmarks
  write(dir / "landmarks.json", file_with(R"([{"frame": 2, "points": {"a": [0, 0, 1]}}])"));
  const auto seq = open_sequence_folder(dir.string());
  ASSERT_NE(seq->landmarks(), nullptr);
  ASSERT_EQ(seq->landmarks()->frames.size(), 3u);
  EXPECT_EQ(seq->landmarks()->frames[2].at("a"), Eigen::Vector3d(0, 0, 1));
  // A bad file stops the opening, naming it; so does a frame the sequence does not have.
  write(dir / "landmarks.json", file_with(R"([{"frame": 3, "points": {}}])"));
  try {
    open_sequence_folder(dir.string());
    ADD_FAILURE() << "frame 3 of 3 frames was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("landmarks.json: frames[0].frame: 3 is not a frame"),
              std::string::npos)
        << e.what();
  }
  // Data from elsewhere: a symlink out of the folder is refused like any other entry.
  fs::remove(dir / "landmarks.json");
  write(dir.parent_path() / "outside.json", file_with("[]"));
  fs::create_symlink(dir.parent_path() / "outside.json", dir / "landmarks.json");
  EXPECT_THROW(open_sequence_folder(dir.string()), std::runtime_error);
  fs::remove(dir / "landmarks.json");
  fs::create_directory(dir / "landmarks.json");
  EXPECT_THROW(open_sequence_folder(dir.string()), std::runtime_error);
}

// A tiny source of 4 x 3 frames, for write_sequence.
class Tiny final : public SequenceSource {
 public:
  Tiny() {
    info_.name = "tiny";
    info_.camera.width = 4;
    info_.camera.height = 3;
    info_.camera.fx = info_.camera.fy = 2;
    info_.frame_count = 2;
    info_.frame_times_s = {0.0, 0.5};
  }
  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int) const override { return test::make_cloud(4, 3, false); }
  Mesh mesh(int) const override { throw std::runtime_error("no meshes"); }
  std::optional<PointTable> background() const override { return std::nullopt; }

 private:
  SequenceInfo info_;
};

TEST(Landmarks, WriteSequenceWritesThemAndACopyKeepsThem) {
  const fs::path dir = test::scratch_dir();
  SequenceWriteOptions options;
  options.landmarks_at = [](int i) {
    LandmarkFrame f;
    f["m"] = Eigen::Vector3d(0.1 * i, 0.2, 1.0);
    if (i == 0) f["only_first"] = Eigen::Vector3d(0, 0, 1);
    return f;
  };
  ASSERT_TRUE(write_sequence(Tiny(), (dir / "a").string(), options));
  const auto a = open_sequence_folder((dir / "a").string());
  ASSERT_NE(a->landmarks(), nullptr);
  EXPECT_EQ(a->landmarks()->frames[1].at("m"), Eigen::Vector3d(0.1, 0.2, 1.0));
  EXPECT_EQ(a->landmarks()->frames[1].count("only_first"), 0u);
  ASSERT_TRUE(write_sequence(*a, (dir / "b").string()));  // the source's own landmarks
  EXPECT_EQ(read_file((dir / "b" / "landmarks.json").string()),
            read_file((dir / "a" / "landmarks.json").string()));
  ASSERT_TRUE(write_sequence(Tiny(), (dir / "c").string()));  // none: no file
  EXPECT_FALSE(fs::exists(dir / "c" / "landmarks.json"));
}

}  // namespace
}  // namespace bathbench
