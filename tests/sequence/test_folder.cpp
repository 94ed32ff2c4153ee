// The bathbench.sequence/1 folder: round trip, byte-identical output, failures leave nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "datasets/io/atomic_file.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "sequence_test_support.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

std::string rigid_path() {
  return test::source_path("tests/sequence/data/rigid.json");
}

TEST(SequenceFolder, RoundTripKeepsInfoFramesMeshesAndBackground) {
  const auto seq = test::ellipsoid_sequence(rigid_path(), {"frames=3"});
  const fs::path dir = test::scratch_dir("roundtrip") / "seq";
  write_sequence(*seq, dir.string());
  for (const char* f : {"sequence.json", "frames/000000.pcd", "frames/000002.pcd",
                        "meshes/000001.ply", "background.pcd"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const auto back = open_sequence_folder(dir.string());
  const SequenceInfo& a = seq->info();
  const SequenceInfo& b = back->info();
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.posture, a.posture);
  EXPECT_EQ(b.frame_count, 3);
  EXPECT_DOUBLE_EQ(b.fps, a.fps);
  EXPECT_EQ(b.frame_times_s, a.frame_times_s);
  EXPECT_EQ(b.camera.width, a.camera.width);
  EXPECT_DOUBLE_EQ(b.camera.fx, a.camera.fx);
  EXPECT_DOUBLE_EQ(b.camera.cy, a.camera.cy);
  EXPECT_EQ(b.camera.model, "d455");
  EXPECT_TRUE(b.T_chair_camera.isApprox(a.T_chair_camera, 1e-15));
  EXPECT_TRUE(b.has_meshes);
  EXPECT_TRUE(b.has_background);
  EXPECT_EQ(b.generator.at("seed"), "11");
  EXPECT_EQ(b.generator.at("subject"), "s1");
  EXPECT_EQ(nlohmann::json::parse(b.generator.at("set")).at("frames"), "3");
  EXPECT_EQ(nlohmann::json::parse(b.generator.at("motion")).at("rigid").at("angle_deg"), 8.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(test::same_cloud(back->frame(i), seq->frame(i))) << i;
    const Mesh m = back->mesh(i), n = seq->mesh(i);
    EXPECT_TRUE(test::same_bytes(m.triangles, n.triangles));
    EXPECT_TRUE(test::same_bytes(m.vertices, n.vertices));
  }
  EXPECT_TRUE(test::same_cloud(*back->background(), *seq->background()));
  // Writing the folder read back gives the same manifest.
  const fs::path again = test::scratch_dir("roundtrip2") / "seq";
  write_sequence(*back, again.string());
  EXPECT_EQ(test::file_bytes(again / "sequence.json"), test::file_bytes(dir / "sequence.json"));
}

TEST(SequenceFolder, SameScenarioAndSeedGiveByteIdenticalFiles) {
  const fs::path root = test::scratch_dir("determinism");
  write_sequence(*test::ellipsoid_sequence(rigid_path(), {"frames=3"}), (root / "a").string());
  write_sequence(*test::ellipsoid_sequence(rigid_path(), {"frames=3"}), (root / "b").string());
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(root / "a")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), root / "a");
    EXPECT_EQ(test::file_bytes(e.path()), test::file_bytes(root / "b" / rel)) << rel;
    ++files;
  }
  EXPECT_EQ(files, 1 + 3 + 3 + 1);
}

// A source whose third frame fails.
class FailingSource final : public SequenceSource {
 public:
  explicit FailingSource(const SequenceSource& inner) : inner_(inner) {}
  const SequenceInfo& info() const override { return inner_.info(); }
  PointTable frame(int i) const override {
    if (i == 2) throw std::runtime_error("frame 2 broke");
    return inner_.frame(i);
  }
  Mesh mesh(int i) const override { return inner_.mesh(i); }
  std::optional<PointTable> background() const override { return inner_.background(); }

 private:
  const SequenceSource& inner_;
};

TEST(SequenceFolder, FailedWriteLeavesNothingAndKeepsTheOldFolder) {
  const auto seq = test::ellipsoid_sequence(rigid_path(), {"frames=3"});
  const fs::path root = test::scratch_dir("failing");
  EXPECT_THROW(write_sequence(FailingSource(*seq), (root / "seq").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(root));
  // An existing sequence survives a failed rewrite.
  write_sequence(*seq, (root / "seq").string());
  const std::string manifest = test::file_bytes(root / "seq" / "sequence.json");
  EXPECT_THROW(write_sequence(FailingSource(*seq), (root / "seq").string()), std::runtime_error);
  EXPECT_EQ(test::file_bytes(root / "seq" / "sequence.json"), manifest);
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  // A folder that is not a sequence is never replaced.
  fs::create_directories(root / "other");
  write_file_atomically((root / "other" / "notes.txt").string(), "mine");
  EXPECT_THROW(write_sequence(*seq, (root / "other").string()), std::runtime_error);
  EXPECT_TRUE(fs::exists(root / "other" / "notes.txt"));
  // "DIR/" names DIR, not a folder inside it.
  write_sequence(*seq, (root / "slash").string() + "/");
  EXPECT_TRUE(fs::exists(root / "slash" / "sequence.json"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 3);
  EXPECT_EQ(std::distance(fs::directory_iterator(root / "slash"), fs::directory_iterator()), 4);
}

std::string open_error(const fs::path& dir) {
  try {
    open_sequence_folder(dir.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SequenceFolder, BadManifestsNameTheFileAndTheField) {
  const auto seq = test::ellipsoid_sequence(rigid_path(), {"frames=2"});
  const fs::path dir = test::scratch_dir("badmanifest") / "seq";
  write_sequence(*seq, dir.string());
  const std::string manifest_path = (dir / "sequence.json").string();
  const nlohmann::json good = nlohmann::json::parse(test::file_bytes(manifest_path));
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string field;
  };
  const Case cases[] = {
      {[](nlohmann::json& j) { j["format"] = "other/2"; }, "format"},
      {[](nlohmann::json& j) { j.erase("camera"); }, "camera: missing"},
      {[](nlohmann::json& j) { j["camera"]["fx"] = "x"; }, "camera.fx"},
      {[](nlohmann::json& j) { j["T_chair_camera"][0] = 2.0; }, "T_chair_camera"},
      {[](nlohmann::json& j) { j["T_chair_camera"].erase(0); }, "T_chair_camera"},
      {[](nlohmann::json& j) { j["frames"][1]["index"] = 5; }, "frames[1].index"},
      {[](nlohmann::json& j) { j["frames"][0]["cloud"] = "frames/none.pcd"; }, "frames[0].cloud"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    c.edit(j);
    write_file_atomically(manifest_path, j.dump());
    const std::string msg = open_error(dir);
    EXPECT_NE(msg.find(manifest_path + ": " + c.field), std::string::npos) << msg;
  }
  write_file_atomically(manifest_path, "{ nope");
  EXPECT_NE(open_error(dir).find(manifest_path), std::string::npos);
  EXPECT_NE(open_error(dir / "missing").find("sequence.json"), std::string::npos);
}

// Issue 16: every path sequence.json names stays inside the folder, is a regular file, and is
// checked when the folder is opened (so `inspect` never blocks in open() on a FIFO).
TEST(SequenceFolder, PathsInTheManifestAreConfinedToTheFolder) {
  ::alarm(30);  // a hang in open() ends the test instead of stalling ctest
  const auto seq = test::ellipsoid_sequence(rigid_path(), {"frames=2"});
  const fs::path root = test::scratch_dir("confined");
  const fs::path dir = root / "seq";
  write_sequence(*seq, dir.string());
  write_file_atomically((root / "secret.txt").string(), "root:x:0:0:root:/root:/bin/bash\n");
  fs::create_symlink(root / "secret.txt", dir / "frames" / "out.pcd");
  fs::create_symlink("000000.pcd", dir / "frames" / "alias.pcd");  // inside: allowed
  ASSERT_EQ(::mkfifo((dir / "frames" / "fifo.pcd").c_str(), 0600), 0);
  const std::string manifest_path = (dir / "sequence.json").string();
  const std::string original = test::file_bytes(manifest_path);
  const nlohmann::json good = nlohmann::json::parse(original);
  struct Case {
    const char* field;
    std::string value;
    const char* why;
  };
  const Case cases[] = {
      {"cloud", "../../../../etc/passwd", "'..' component"},
      {"cloud", "/etc/passwd", "is absolute"},
      {"cloud", (root / "secret.txt").string(), "is absolute"},
      {"cloud", "frames/out.pcd", "leads outside the folder"},
      {"cloud", "frames/fifo.pcd", "is a FIFO"},
      {"cloud", "frames", "is a directory"},
      {"cloud", "/dev/zero", "is absolute"},
      {"mesh", "../secret.txt", "'..' component"},
      {"background", "frames/out.pcd", "leads outside the folder"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    const std::string field =
        std::string(c.field) == "background" ? "background" : "frames[1]." + std::string(c.field);
    if (field == "background") {
      j["background"] = c.value;
    } else {
      j["frames"][1][c.field] = c.value;
    }
    write_file_atomically(manifest_path, j.dump());
    const std::string msg = open_error(dir);
    EXPECT_EQ(msg.rfind(manifest_path + ": " + field + ": '", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.why), std::string::npos) << c.why << " / " << msg;
    EXPECT_EQ(msg.find("root:"), std::string::npos) << msg;
  }
  nlohmann::json j = good;
  j["frames"][1]["cloud"] = "frames/alias.pcd";
  write_file_atomically(manifest_path, j.dump());
  EXPECT_EQ(open_sequence_folder(dir.string())->frame(1).size(), seq->frame(0).size());

  // sequence.json itself: a symlink out of the folder is refused; a broken file is named by its
  // position, never by what it holds.
  fs::remove(manifest_path);
  fs::create_symlink(root / "secret.txt", manifest_path);
  EXPECT_NE(open_error(dir).find("'sequence.json' is a symlink that leads outside the folder"),
            std::string::npos)
      << open_error(dir);
  fs::remove(manifest_path);
  write_file_atomically(manifest_path, "{\n  \"format\": root:x:0:0\n}");
  const std::string msg = open_error(dir);
  EXPECT_NE(msg.find(manifest_path + ": not valid JSON (syntax error at line 2, column 13)"),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.find("root"), std::string::npos) << msg;
  // A frame whose bytes are not a PCD: the reader names the file and the line, not the bytes.
  write_file_atomically(manifest_path, original);
  fs::copy_file(root / "secret.txt", dir / "frames" / "000001.pcd",
                fs::copy_options::overwrite_existing);
  try {
    open_sequence_folder(dir.string())->frame(1);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("000001.pcd: bad header line 1"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("root"), std::string::npos) << e.what();
  }
  ::alarm(0);
}

// The id of a process that has exited (a child reaped at once).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(SequenceFolder, StopLeavesNothingAndStaleTemporariesAreSwept) {
  const auto seq = test::ellipsoid_sequence(rigid_path(), {"frames=3"});
  const fs::path root = test::scratch_dir("stop");
  write_sequence(*seq, (root / "seq").string());
  const std::string manifest = test::file_bytes(root / "seq" / "sequence.json");
  // Stopped after the first frame (a SIGTERM flag): the temporary is gone, the old folder kept.
  SequenceWriteOptions options;
  int asked = 0;
  options.stop_requested = [&] { return ++asked > 1; };
  EXPECT_FALSE(write_sequence(*seq, (root / "seq").string(), options));
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(test::file_bytes(root / "seq" / "sequence.json"), manifest);
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);

  // What a SIGKILLed writer left (its folder and a frame's own temporary) is swept by the next
  // write; a live writer's temporary is not.
  const std::string dead = std::to_string(dead_pid());
  fs::create_directories(root / ("seq.tmp." + dead) / "frames");
  write_file_atomically(
      (root / ("seq.tmp." + dead) / "frames" / ("000000.pcd.tmp." + dead + ".0")).string(), "half");
  fs::create_directories(root / ("seq.old." + dead));
  const fs::path live = root / ("seq.tmp." + std::to_string(::getppid()));
  fs::create_directories(live);
  fs::create_directories(root / ("other.tmp." + dead));  // not this folder's
  EXPECT_TRUE(write_sequence(*seq, (root / "seq").string()));
  EXPECT_FALSE(fs::exists(root / ("seq.tmp." + dead)));
  EXPECT_FALSE(fs::exists(root / ("seq.old." + dead)));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(root / ("other.tmp." + dead)));
}

}  // namespace
}  // namespace bathbench
