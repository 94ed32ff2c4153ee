// The recorded-data readers on tiny generated folders: plain PCD/PLY frames and TUM depth.
#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "datasets/io/cloud_io.hpp"
#include "datasets/io/untrusted_input.hpp"
#include "datasets/recorded/png16.hpp"
#include "datasets/recorded/recorded.hpp"
#include "tests/io/test_support.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;
using test::expect_same;
using test::make_cloud;
using test::error_of;
using test::scratch_dir;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

// ---- plain folders ----

TEST(PlainFolder, FramesSortedByNameWithBackground) {
  const fs::path dir = scratch_dir();
  const PointTable a = make_cloud(5, 4, false, 1), b = make_cloud(5, 4, false, 2),
                   c = make_cloud(30, 1, false, 3), bg = make_cloud(5, 4, false, 4);
  write_pcd((dir / "frame_002.pcd").string(), c, PcdEncoding::kBinary);
  write_ply((dir / "frame_000.ply").string(), a);
  write_pcd((dir / "frame_001.PCD").string(), b);
  write_pcd((dir / "background.pcd").string(), bg);
  write_text(dir / "notes.txt", "not a frame");
  fs::create_directories(dir / "sub.pcd");  // a folder, not a frame

  const auto seq = open_plain_folder(dir.string(), 10.0);
  const SequenceInfo& info = seq->info();
  EXPECT_EQ(info.frame_count, 3);
  EXPECT_EQ(info.name, dir.filename().string());
  EXPECT_EQ(info.fps, 10.0);
  ASSERT_EQ(info.frame_times_s.size(), 3u);
  EXPECT_DOUBLE_EQ(info.frame_times_s[2], 0.2);
  EXPECT_EQ(info.camera.width, 5);
  EXPECT_EQ(info.camera.height, 4);
  EXPECT_FALSE(info.has_meshes);
  EXPECT_TRUE(info.has_background);
  expect_same(seq->frame(0), a);
  expect_same(seq->frame(1), b);
  expect_same(seq->frame(2), c);
  expect_same(*seq->background(), bg);
  EXPECT_THROW(seq->frame(3), std::out_of_range);
  EXPECT_THROW(seq->frame(-1), std::out_of_range);
  EXPECT_THROW(seq->mesh(0), std::runtime_error);
}

TEST(PlainFolder, DefaultFpsAndNoBackground) {
  const fs::path dir = scratch_dir();
  write_pcd((dir / "a.pcd").string(), make_cloud(10, 1, false));
  const auto seq = open_plain_folder(dir.string());
  EXPECT_EQ(seq->info().fps, 30.0);
  EXPECT_EQ(seq->info().camera.width, 0);  // unorganized: no image size
  EXPECT_FALSE(seq->background().has_value());
}

TEST(PlainFolder, Errors) {
  const fs::path dir = scratch_dir();
  EXPECT_NE(error_of([&] { open_plain_folder(dir.string()); }).find("no .pcd or .ply frames"),
            std::string::npos);
  EXPECT_NE(error_of([&] { open_plain_folder((dir / "missing").string()); }).find("not a folder"),
            std::string::npos);
  write_pcd((dir / "a.pcd").string(), make_cloud(10, 1, false));
  EXPECT_THROW(open_plain_folder(dir.string(), 0.0), std::invalid_argument);
  EXPECT_THROW(open_plain_folder(dir.string(), -5.0), std::invalid_argument);
  write_text(dir / "b.pcd", "garbage");
  const auto seq = open_plain_folder(dir.string());
  const std::string e = error_of([&] { seq->frame(1); });
  EXPECT_NE(e.find((dir / "b.pcd").string() + ": "), std::string::npos) << e;
}

// ---- 16-bit PNG ----

/// Writes a 16-bit grayscale PNG with libpng's own simplified API (independent of png16.cpp).
void libpng_write16(const fs::path& path, int w, int h, const std::vector<uint16_t>& px) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = PNG_FORMAT_LINEAR_Y;
  ASSERT_NE(png_image_write_to_file(&image, path.c_str(), 0, px.data(), 0, nullptr), 0)
      << image.message;
}

TEST(Png16, ReadsWhatLibpngWritesAndRoundTrips) {
  const fs::path dir = scratch_dir();
  const int w = 7, h = 3;
  std::vector<uint16_t> px(w * h);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint16_t>(i * 3121 % 65536);
  px[0] = 0;
  px[1] = 65535;
  libpng_write16(dir / "ref.png", w, h, px);
  const DepthImage img = read_png16((dir / "ref.png").string());
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.pixels, px);

  write_png16((dir / "ours.png").string(), img);
  EXPECT_EQ(read_png16((dir / "ours.png").string()).pixels, px);
}

TEST(Png16, Errors) {
  const fs::path dir = scratch_dir();
  write_text(dir / "x.png", "not a png at all");
  EXPECT_NE(error_of([&] { read_png16((dir / "x.png").string()); }).find("not a PNG"),
            std::string::npos);
  DepthImage img{4, 4, std::vector<uint16_t>(16, 1000)};
  write_png16((dir / "t.png").string(), img);
  const std::string bytes = [&] {
    std::ifstream f(dir / "t.png", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  }();
  write_text(dir / "t.png", bytes.substr(0, bytes.size() / 2));
  const std::string e = error_of([&] { read_png16((dir / "t.png").string()); });
  EXPECT_EQ(e.rfind((dir / "t.png").string() + ": ", 0), 0u) << e;
  // An 8-bit image is not a depth map.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 2;
  image.height = 2;
  image.format = PNG_FORMAT_GRAY;
  const uint8_t px8[4] = {1, 2, 3, 4};
  ASSERT_NE(png_image_write_to_file(&image, (dir / "g8.png").c_str(), 0, px8, 0, nullptr), 0);
  EXPECT_NE(error_of([&] { read_png16((dir / "g8.png").string()); }).find("16-bit grayscale"),
            std::string::npos);
}

// ---- TUM depth ----

const char* kIntrinsics =
    R"({"width": 6, "height": 4, "fx": 500.0, "fy": 520.0, "cx": 2.5, "cy": 1.5, "model": "test"})";

/// A 6 x 4 slanted plane in units of 1/5000 m, with a hole at (1, 2).
std::vector<uint16_t> tum_pixels(int frame) {
  std::vector<uint16_t> px(24);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) px[y * 6 + x] = static_cast<uint16_t>(5000 + 100 * x + 37 * frame);
  }
  px[2 * 6 + 1] = 0;
  return px;
}

fs::path make_tum_folder() {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "depth");
  write_text(dir / "intrinsics.json", kIntrinsics);
  write_text(dir / "depth.txt",
             "# depth maps\n# file: 'rgbd_dataset_test.bag'\n# timestamp filename\n"
             "1305031102.160407 depth/1305031102.160407.png\n\n"
             "1305031102.260407 depth/1305031102.260407.png\n"
             "1305031102.360407 depth/1305031102.360407.png\n");
  const char* names[] = {"1305031102.160407", "1305031102.260407", "1305031102.360407"};
  for (int i = 0; i < 3; ++i) {
    libpng_write16(dir / "depth" / (std::string(names[i]) + ".png"), 6, 4, tum_pixels(i));
  }
  return dir;
}

TEST(TumDepth, BackProjectsEveryPixel) {
  const fs::path dir = make_tum_folder();
  const auto seq = open_tum_depth(dir.string());
  const SequenceInfo& info = seq->info();
  EXPECT_EQ(info.frame_count, 3);
  EXPECT_EQ(info.camera.model, "test");
  EXPECT_EQ(info.camera.fx, 500.0);
  ASSERT_EQ(info.frame_times_s.size(), 3u);
  EXPECT_NEAR(info.frame_times_s[2], 0.2, 1e-6);  // timestamps ~1.3e9 s: double keeps ~1e-7 s
  EXPECT_NEAR(info.fps, 10.0, 1e-4);
  EXPECT_FALSE(info.has_background);
  EXPECT_THROW(seq->mesh(0), std::runtime_error);

  const PointTable t = seq->frame(2);
  ASSERT_EQ(t.width, 6u);
  ASSERT_EQ(t.height, 4u);
  EXPECT_FALSE(t.has_ground_truth());
  const std::vector<uint16_t> px = tum_pixels(2);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      const Eigen::Vector3f& p = t.xyz[y * 6 + x];
      if (x == 1 && y == 2) {
        EXPECT_TRUE(p.array().isNaN().all());
        continue;
      }
      const double z = px[y * 6 + x] / 5000.0;  // metres
      EXPECT_NEAR(p.z(), z, 1e-6);
      EXPECT_NEAR(p.x(), (x - 2.5) * z / 500.0, 1e-7);
      EXPECT_NEAR(p.y(), (y - 1.5) * z / 520.0, 1e-7);
    }
  }
  EXPECT_THROW(seq->frame(3), std::out_of_range);
}

TEST(Recorded, OpenRecordedPicksTheReader) {
  const fs::path tum = make_tum_folder();
  EXPECT_EQ(open_recorded(tum.string())->info().camera.model, "test");
  const fs::path plain = tum / "depth";  // PNGs only: not a frame folder
  EXPECT_THROW(open_recorded(plain.string()), std::runtime_error);
  write_pcd((plain / "f.pcd").string(), make_cloud(3, 1, false));
  EXPECT_EQ(open_recorded(plain.string(), 15.0)->info().fps, 15.0);
}

TEST(TumDepth, DepthScaleOverride) {
  const fs::path dir = make_tum_folder();
  write_text(
      dir / "intrinsics.json",
      R"({"width": 6, "height": 4, "fx": 500, "fy": 520, "cx": 2.5, "cy": 1.5, "depth_scale": 1000})");
  const PointTable t = open_tum_depth(dir.string())->frame(0);
  EXPECT_NEAR(t.xyz[0].z(), 5.0, 1e-6);  // 5000 units of 1 mm
}

TEST(TumDepth, Errors) {
  const fs::path dir = make_tum_folder();
  const auto expect_error = [&](const char* needle) {
    const std::string e = error_of([&] { open_tum_depth(dir.string()); });
    EXPECT_NE(e.find(needle), std::string::npos) << "expected '" << needle << "', got: " << e;
  };
  write_text(dir / "intrinsics.json",
             R"({"width": 6, "height": 4, "fx": 500, "fy": 520, "cx": 2.5, "cy": 1.5, "fz": 1})");
  expect_error("unknown key 'fz'");
  write_text(dir / "intrinsics.json",
             R"({"width": 6, "height": 4, "fx": -1, "fy": 520, "cx": 2.5, "cy": 1.5})");
  expect_error("'fx' must be positive");
  write_text(dir / "intrinsics.json",
             R"({"width": 6, "height": 4, "fx": 500, "cx": 2.5, "cy": 1.5})");
  expect_error("missing key 'fy'");
  write_text(dir / "intrinsics.json", "{ width: 6");
  expect_error("not valid JSON");
  fs::remove(dir / "intrinsics.json");
  expect_error("'intrinsics.json' does not exist");

  write_text(dir / "intrinsics.json", kIntrinsics);
  write_text(dir / "depth.txt", "# nothing\n");
  expect_error("no frames listed");
  write_text(dir / "depth.txt", "1.0 depth/a.png extra\n");
  expect_error("line 1: expected 'timestamp filename'");
  write_text(dir / "depth.txt", "one depth/a.png\n");
  expect_error("depth.txt: line 1: the timestamp is not a number");

  // A frame whose size differs from the intrinsics fails when it is read, naming the file.
  write_text(dir / "depth.txt", "1.0 depth/small.png\n");
  libpng_write16(dir / "depth" / "small.png", 3, 2, std::vector<uint16_t>(6, 100));
  const auto seq = open_tum_depth(dir.string());
  const std::string e = error_of([&] { seq->frame(0); });
  EXPECT_NE(e.find("small.png: image is 3 x 2, intrinsics.json says 6 x 4"), std::string::npos)
      << e;
}

// ---- confinement (issue 16): a recorded folder is data from elsewhere ----

// A file in `base` (outside the folders read), with content a message must never show.
fs::path secret_file(const fs::path& base) {
  const fs::path p = base / "secret.txt";
  write_text(p, "root:x:0:0:root:/root:/bin/bash\n");
  return p;
}

TEST(Confinement, EveryWayOutIsRefusedBeforeOpen) {
  ::alarm(20);  // a hang in open() (the FIFO) ends the test instead of stalling ctest
  const fs::path base = scratch_dir(), dir = base / "folder";
  fs::create_directories(dir / "sub");
  write_text(dir / "sub" / "ok.pcd", "x");
  fs::create_symlink(secret_file(base), dir / "out.pcd");
  fs::create_symlink("sub/ok.pcd", dir / "in.pcd");
  ASSERT_EQ(::mkfifo((dir / "fifo.pcd").c_str(), 0600), 0);
  const std::string where = "M.json: frames[2].cloud";
  const std::pair<std::string, std::string> refused[] = {
      {"", "is empty"},
      {"/etc/passwd", "is absolute"},
      {"../../../../etc/passwd", "'..' component"},
      {"sub/../../x.pcd", "'..' component"},
      {"out.pcd", "leads outside the folder"},
      {"fifo.pcd", "is a FIFO"},
      {"sub", "is a directory"},
      {"none.pcd", "does not exist"},
  };
  for (const auto& [entry, why] : refused) {
    const std::string e =
        error_of([&, entry = entry] { confined_file(dir.string(), entry, where); });
    EXPECT_EQ(e.rfind(where + ": '" + entry + "' ", 0), 0u) << e;
    EXPECT_NE(e.find(why), std::string::npos) << "expected '" << why << "', got: " << e;
    EXPECT_EQ(e.find("root:x"), std::string::npos) << e;
  }
  EXPECT_EQ(confined_file(dir.string(), "sub/ok.pcd", where), (dir / "sub" / "ok.pcd").string());
  EXPECT_EQ(confined_file(dir.string(), "in.pcd", where), (dir / "in.pcd").string());
  ::alarm(0);
}

TEST(Confinement, TumListAndPlainFolderAreConfined) {
  ::alarm(20);
  const fs::path tum = make_tum_folder();
  const std::string list = (tum / "depth.txt").string();
  const std::pair<std::string, std::string> refused[] = {
      {"../secret.png", "'..' component"}, {secret_file(tum).string(), "is absolute"}};
  for (const auto& [name, why] : refused) {
    write_text(tum / "depth.txt", "1.0 " + name + "\n");
    const std::string e = error_of([&, name = name] { open_tum_depth(tum.string()); });
    EXPECT_EQ(e.rfind(list + ": line 1: '", 0), 0u) << e;
    EXPECT_NE(e.find(why), std::string::npos) << e;
  }
  ASSERT_EQ(::mkfifo((tum / "depth" / "f.png").c_str(), 0600), 0);
  write_text(tum / "depth.txt", "1.0 depth/f.png\n");
  EXPECT_NE(error_of([&] { open_tum_depth(tum.string()); }).find("is a FIFO"), std::string::npos);

  const fs::path plain = tum / "plain";  // the secret is outside it
  fs::create_directories(plain);
  write_pcd((plain / "a.pcd").string(), make_cloud(3, 1, false));
  fs::create_symlink(secret_file(tum), plain / "b.pcd");
  std::string e = error_of([&] { open_plain_folder(plain.string()); });
  EXPECT_NE(e.find("'b.pcd' is a symlink that leads outside the folder"), std::string::npos) << e;
  fs::remove(plain / "b.pcd");
  ASSERT_EQ(::mkfifo((plain / "c.pcd").c_str(), 0600), 0);
  e = error_of([&] { open_plain_folder(plain.string()); });
  EXPECT_NE(e.find("'c.pcd' is a FIFO"), std::string::npos) << e;
  ::alarm(0);
}

TEST(Confinement, ReadFileRefusesAFifoWithoutBlocking) {
  ::alarm(20);
  const fs::path fifo = scratch_dir() / "direct.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { read_pcd(fifo.string()); }).find("not a regular file"),
            std::string::npos);
  ::alarm(0);
}

TEST(Confinement, ReaderMessagesNeverEchoTheFile) {
  const fs::path secret = secret_file(scratch_dir());
  fs::path pcd = secret;
  pcd.replace_extension(".pcd");
  fs::copy_file(secret, pcd, fs::copy_options::overwrite_existing);
  const std::string e = error_of([&] { read_pcd(pcd.string()); });
  EXPECT_NE(e.find(pcd.string() + ": bad header line 1: unknown keyword"), std::string::npos) << e;
  EXPECT_EQ(e.find("root"), std::string::npos) << e;
  fs::path ply = pcd;
  ply.replace_extension(".ply");
  fs::copy_file(secret, ply, fs::copy_options::overwrite_existing);
  EXPECT_EQ(error_of([&] { read_ply(ply.string()); }).find("root"), std::string::npos);
  const fs::path tum = make_tum_folder();
  write_text(tum / "intrinsics.json", "root:x:0:0:root:/root:/bin/bash\n");
  const std::string j = error_of([&] { open_tum_depth(tum.string()); });
  EXPECT_NE(j.find("intrinsics.json: not valid JSON (syntax error at line 1, column 1)"),
            std::string::npos)
      << j;
  EXPECT_EQ(j.find("root"), std::string::npos) << j;
}

}  // namespace
}  // namespace bathbench
