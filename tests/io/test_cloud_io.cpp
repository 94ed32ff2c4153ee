// Round trips of PCD and PLY in every encoding, and every kind of bad file.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"
#include "tests/io/test_support.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;
using test::expect_same;
using test::make_cloud;
using test::scratch_dir;

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

/// The message of the runtime_error that reading `path` throws ("" when it does not throw).
std::string read_error(const std::string& path) {
  try {
    read_cloud(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// ---- round trips ----

enum class Format { kPcdAscii, kPcdBinary, kPcdCompressed, kPlyAscii, kPlyBinary };

const char* format_name(Format f) {
  switch (f) {
    case Format::kPcdAscii:
      return "PcdAscii";
    case Format::kPcdBinary:
      return "PcdBinary";
    case Format::kPcdCompressed:
      return "PcdCompressed";
    case Format::kPlyAscii:
      return "PlyAscii";
    default:
      return "PlyBinary";
  }
}

std::string write_as(const fs::path& dir, Format f, const PointTable& t) {
  const bool pcd = f == Format::kPcdAscii || f == Format::kPcdBinary || f == Format::kPcdCompressed;
  const std::string path = (dir / (pcd ? "cloud.pcd" : "cloud.ply")).string();
  switch (f) {
    case Format::kPcdAscii:
      write_pcd(path, t, PcdEncoding::kAscii);
      break;
    case Format::kPcdBinary:
      write_pcd(path, t, PcdEncoding::kBinary);
      break;
    case Format::kPcdCompressed:
      write_pcd(path, t, PcdEncoding::kBinaryCompressed);
      break;
    case Format::kPlyAscii:
      write_ply(path, t, PlyEncoding::kAscii);
      break;
    case Format::kPlyBinary:
      write_ply(path, t, PlyEncoding::kBinaryLittleEndian);
      break;
  }
  return path;
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<Format, bool, bool>> {};

TEST_P(RoundTrip, KeepsEveryValueAndNaN) {
  const auto [format, truth, organized] = GetParam();
  const PointTable in = organized ? make_cloud(16, 9, truth) : make_cloud(150, 1, truth);
  const std::string path = write_as(scratch_dir(), format, in);
  const PointTable out = read_cloud(path);
  expect_same(in, out);
  EXPECT_EQ(out.organized(), organized);
  EXPECT_TRUE(out.sensor_origin.isApprox(in.sensor_origin, 0.0f));
  EXPECT_TRUE(out.sensor_orientation.coeffs().isApprox(in.sensor_orientation.coeffs(), 0.0f));
}

TEST_P(RoundTrip, AllNaNReadsFine) {
  const auto [format, truth, organized] = GetParam();
  PointTable in = make_cloud(8, organized ? 4 : 1, truth);
  for (auto& p : in.xyz) p.setConstant(std::numeric_limits<float>::quiet_NaN());
  const PointTable out = read_cloud(write_as(scratch_dir(), format, in));
  ASSERT_EQ(out.size(), in.size());
  for (const auto& p : out.xyz) EXPECT_TRUE(p.array().isNaN().all());
}

std::string round_trip_name(const ::testing::TestParamInfo<RoundTrip::ParamType>& info) {
  return std::string(format_name(std::get<0>(info.param))) +
         (std::get<1>(info.param) ? "_Truth" : "_Xyz") +
         (std::get<2>(info.param) ? "_Organized" : "_Unorganized");
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, RoundTrip,
                         ::testing::Combine(::testing::Values(Format::kPcdAscii, Format::kPcdBinary,
                                                              Format::kPcdCompressed,
                                                              Format::kPlyAscii,
                                                              Format::kPlyBinary),
                                            ::testing::Bool(), ::testing::Bool()),
                         round_trip_name);

TEST(CloudIo, ZeroPointsInEveryEncoding) {
  const fs::path dir = scratch_dir();
  for (const Format f : {Format::kPcdAscii, Format::kPcdBinary, Format::kPcdCompressed,
                         Format::kPlyAscii, Format::kPlyBinary}) {
    for (const bool truth : {false, true}) {
      const PointTable out = read_cloud(write_as(dir, f, make_cloud(0, 1, truth)));
      EXPECT_EQ(out.size(), 0u) << format_name(f);
      EXPECT_EQ(out.width, 0u) << format_name(f);
      EXPECT_EQ(out.height, 1u) << format_name(f);
    }
  }
}

TEST(CloudIo, SameCloudGivesSameBytes) {
  const fs::path dir = scratch_dir();
  const PointTable t = make_cloud(40, 30, true);
  write_pcd((dir / "a.pcd").string(), t);
  write_pcd((dir / "b.pcd").string(), t);
  EXPECT_EQ(read_file((dir / "a.pcd").string()), read_file((dir / "b.pcd").string()));
}

TEST(CloudIo, CompressedIsSmallerOnOrganizedFrames) {
  const fs::path dir = scratch_dir();
  PointTable t = make_cloud(64, 48, true);
  for (std::size_t i = 0; i < t.size(); ++i) {  // a smooth surface with a NaN border
    const float x = static_cast<float>(i % 64), y = static_cast<float>(i / 64);
    t.xyz[i] = (x < 4 || y < 4) ? Eigen::Vector3f::Constant(std::nanf(""))
                                : Eigen::Vector3f(x * 0.002f, y * 0.002f, 0.9f);
    t.label[i] = x < 32 ? kLabelBack : kLabelSeat;
    t.face[i] = static_cast<int32_t>(i / 2);
  }
  write_pcd((dir / "c.pcd").string(), t, PcdEncoding::kBinaryCompressed);
  write_pcd((dir / "b.pcd").string(), t, PcdEncoding::kBinary);
  EXPECT_LT(fs::file_size(dir / "c.pcd"), fs::file_size(dir / "b.pcd") * 3 / 4);
  expect_same(t, read_pcd((dir / "c.pcd").string()));
}

TEST(CloudIo, MeshRoundTripAsciiAndBinary) {
  const fs::path dir = scratch_dir();
  Mesh m;
  m.vertices = {{0, 0, 1}, {0.1f, 0, 1}, {0, 0.1f, 1.25f}, {0.1f, 0.1f, 1.5f}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  for (const auto enc : {PlyEncoding::kAscii, PlyEncoding::kBinaryLittleEndian}) {
    const std::string path = (dir / "m.ply").string();
    write_ply_mesh(path, m, enc);
    const Mesh back = read_ply_mesh(path);
    EXPECT_EQ(back.vertices, m.vertices);
    EXPECT_EQ(back.triangles, m.triangles);
  }
}

TEST(CloudIo, MeshQuadsAreFanTriangulated) {
  const fs::path path = scratch_dir() / "quad.ply";
  write_bytes(path,
              "ply\nformat ascii 1.0\ncomment a quad\nelement vertex 5\nproperty double x\n"
              "property double y\nproperty double z\nproperty uchar red\nelement face 2\n"
              "property list int uint vertex_index\nproperty float quality\nend_header\n"
              "0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n2 2 2 5\n4 0 1 2 3 0.5\n3 1 4 2 1\n");
  const Mesh m = read_ply_mesh(path.string());
  ASSERT_EQ(m.vertices.size(), 5u);
  EXPECT_EQ(m.vertices[4], Eigen::Vector3f(2, 2, 2));
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(1, 4, 2));
}

TEST(CloudIo, MeshIndexOutOfRangeIsAnError) {
  const fs::path path = scratch_dir() / "bad.ply";
  write_bytes(path,
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
              "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_THROW(read_ply_mesh(path.string()), std::runtime_error);
}

TEST(CloudIo, WriterRejectsInconsistentTables) {
  const fs::path dir = scratch_dir();
  PointTable t = make_cloud(4, 3, true);
  t.face.pop_back();
  EXPECT_THROW(write_pcd((dir / "a.pcd").string(), t), std::invalid_argument);
  t = make_cloud(4, 3, false);
  t.width = 5;
  EXPECT_THROW(write_ply((dir / "a.ply").string(), t), std::invalid_argument);
  t = make_cloud(4, 1, true);
  t.label[2] = -1;
  EXPECT_THROW(write_pcd((dir / "a.pcd").string(), t), std::invalid_argument);
  EXPECT_THROW(write_ply((dir / "a.ply").string(), t), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "a.pcd"));
  EXPECT_FALSE(fs::exists(dir / "a.ply"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

// ---- foreign layouts: extra fields, other types, COUNT > 1 ----

TEST(CloudIo, PcdAsciiWithExtraFieldsAndTypes) {
  const fs::path path = scratch_dir() / "extra.pcd";
  write_bytes(path,
              "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
              "FIELDS x y z rgb normal_x curvature intensity hist label\n"
              "SIZE 8 8 8 4 4 4 2 1 2\nTYPE F F F F F F U I U\nCOUNT 1 1 1 1 1 1 1 3 1\n"
              "WIDTH 3\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS 3\nDATA ascii\n"
              "0.5 -1.25 2 4.2108e+06 0.1 0.01 7 1 2 3 2\n"
              "nan -nan NaN 0 0 0 0 -1 -2 -3 1\n"
              "+1e400 -inf 1e-400 0 0 0 0 -1 -2 -3 1\n");
  const PointTable t = read_pcd(path.string());
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.xyz[0], Eigen::Vector3f(0.5f, -1.25f, 2.0f));
  EXPECT_TRUE(t.xyz[1].array().isNaN().all());
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(t.xyz[2], Eigen::Vector3f(inf, -inf, 0.0f));  // out of range: as strtod reads it
  EXPECT_EQ(t.sensor_origin, Eigen::Vector3f(1, 2, 3));
  ASSERT_TRUE(t.has_ground_truth());  // label alone: the other columns get their defaults
  EXPECT_EQ(t.label, (std::vector<int32_t>{2, 1, 1}));
  EXPECT_EQ(t.face, (std::vector<int32_t>{-1, -1, -1}));
}

/// A binary record of the layout below: x F8, pad "_" 2 bytes, normal U1 x3, z F4, y I2, face I4.
std::string foreign_binary_record(double x, int16_t y, float z, int32_t face) {
  std::string r(8 + 2 + 3 + 4 + 2 + 4, '\0');
  std::memcpy(&r[0], &x, 8);
  r[10] = 'a';
  std::memcpy(&r[13], &z, 4);
  std::memcpy(&r[17], &y, 2);
  std::memcpy(&r[19], &face, 4);
  return r;
}

TEST(CloudIo, PcdBinaryWithPaddingCountAndMixedTypes) {
  const fs::path path = scratch_dir() / "mixed.pcd";
  std::string bytes =
      "VERSION .7\nFIELDS x _ normal z y face\nSIZE 8 1 1 4 2 4\nTYPE F U U F I I\n"
      "COUNT 1 2 3 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
  bytes += foreign_binary_record(1.5, -3, 0.25f, 17);
  bytes += foreign_binary_record(-2.0, 4, 8.0f, -1);
  write_bytes(path, bytes);
  const PointTable t = read_pcd(path.string());
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.xyz[0], Eigen::Vector3f(1.5f, -3.0f, 0.25f));
  EXPECT_EQ(t.xyz[1], Eigen::Vector3f(-2.0f, 4.0f, 8.0f));
  EXPECT_EQ(t.face, (std::vector<int32_t>{17, -1}));
}

TEST(CloudIo, PlyBigEndianDoublesAndExtraProperties) {
  const fs::path path = scratch_dir() / "be.ply";
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nobj_info scanner\nelement camera 1\n"
      "property list uchar float params\nelement vertex 2\nproperty double x\n"
      "property double y\nproperty double z\nproperty uchar red\nproperty short face\n"
      "end_header\n";
  const auto put_be = [&bytes](const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(c[n - 1 - i]);
  };
  bytes.push_back(1);  // camera: one float
  const float param = 3.0f;
  put_be(&param, 4);
  const double xs[2][3] = {{0.125, -4.5, 1e-3}, {7, 8, 9}};
  const int16_t faces[2] = {300, -1};
  for (int i = 0; i < 2; ++i) {
    for (double c : xs[i]) put_be(&c, 8);
    bytes.push_back(static_cast<char>(200));
    put_be(&faces[i], 2);
  }
  write_bytes(path, bytes);
  const PointTable t = read_ply(path.string());
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.xyz[0], Eigen::Vector3d(0.125, -4.5, 1e-3).cast<float>());
  EXPECT_EQ(t.xyz[1], Eigen::Vector3f(7, 8, 9));
  EXPECT_EQ(t.face, (std::vector<int32_t>{300, -1}));
}

// ---- bad files ----

TEST(CloudIo, MissingFileNamesThePath) {
  const std::string path = (scratch_dir() / "nope.pcd").string();
  const std::string e = read_error(path);
  EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
}

TEST(CloudIo, EmptyFiles) {
  const fs::path dir = scratch_dir();
  for (const char* name : {"e.pcd", "e.ply"}) {
    write_bytes(dir / name, "");
    const std::string e = read_error((dir / name).string());
    EXPECT_NE(e.find("empty file"), std::string::npos) << e;
  }
}

TEST(CloudIo, UnknownExtension) {
  EXPECT_NE(read_error((scratch_dir() / "x.xyz").string()).find("extension"), std::string::npos);
}

TEST(CloudIo, EveryTruncationIsAnError) {
  const fs::path dir = scratch_dir();
  const PointTable t = make_cloud(3, 2, true);
  for (const Format f : {Format::kPcdAscii, Format::kPcdBinary, Format::kPcdCompressed,
                         Format::kPlyAscii, Format::kPlyBinary}) {
    const std::string path = write_as(dir, f, t);
    const std::string full = read_file(path);
    // An ascii file cut inside its last number still reads (as a shorter number); a cut at or
    // before the last separator must fail. Binary: every cut must fail. Files are slow to
    // write here (about 1 ms each), so the header is sampled every 5th byte.
    const bool ascii = f == Format::kPcdAscii || f == Format::kPlyAscii;
    const std::size_t end = ascii ? full.find_last_of(' ') + 1 : full.size();
    const std::size_t body = full.size() > 96 ? full.size() - 96 : 0;
    for (std::size_t len = 0; len < end; len += len < body ? 5 : 1) {
      write_bytes(path, full.substr(0, len));
      EXPECT_NE(read_error(path), "")
          << format_name(f) << " cut at " << len << " of " << full.size();
    }
  }
}

TEST(CloudIo, TruncationSaysTruncated) {
  const fs::path dir = scratch_dir();
  const PointTable t = make_cloud(6, 5, false);
  for (const Format f :
       {Format::kPcdAscii, Format::kPcdBinary, Format::kPcdCompressed, Format::kPlyBinary}) {
    const std::string path = write_as(dir, f, t);
    const std::string full = read_file(path);
    write_bytes(path, full.substr(0, full.size() - 30));
    const std::string e = read_error(path);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << format_name(f) << ": " << e;
  }
}

/// A PCD whose header lines are given; the body is 64 bytes of zeros.
std::string pcd_with(const std::string& header) {
  return header + std::string(64, '\0');
}

struct BadHeader {
  const char* name;
  std::string bytes;
  const char* message;  ///< expected in the error text
};

void PrintTo(const BadHeader& b, std::ostream* os) {
  *os << b.name;
}

class BadPcd : public ::testing::TestWithParam<BadHeader> {};

TEST_P(BadPcd, IsAClearError) {
  const fs::path path = scratch_dir() / "bad.pcd";
  write_bytes(path, GetParam().bytes);
  const std::string e = read_error(path.string());
  EXPECT_EQ(e.rfind(path.string() + ": ", 0), 0u) << e;
  EXPECT_NE(e.find(GetParam().message), std::string::npos) << e;
}

const std::string kHead = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

INSTANTIATE_TEST_SUITE_P(
    Headers, BadPcd,
    ::testing::Values(
        BadHeader{"Garbage", "\x89PNG\r\n\x1a\n garbage", "unknown keyword"},
        BadHeader{"NoData", kHead + "WIDTH 1\nHEIGHT 1\nPOINTS 1\n", "no DATA"},
        BadHeader{"SizeCount",
                  pcd_with("FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary\n"),
                  "SIZE has 2 entries but FIELDS has 3"},
        BadHeader{
            "TypeCount",
            pcd_with("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F F\nWIDTH 1\nPOINTS 1\nDATA binary\n"),
            "TYPE has 4"},
        BadHeader{
            "CountCount",
            pcd_with(
                "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1\nWIDTH 1\nPOINTS 1\nDATA binary\n"),
            "COUNT has 1"},
        BadHeader{"PointsNotWH", pcd_with(kHead + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA binary\n"),
                  "POINTS 3 != WIDTH * HEIGHT"},
        BadHeader{"Sparse", pcd_with(kHead + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_sparse\n"),
                  "unsupported DATA"},
        BadHeader{
            "BadType",
            pcd_with("FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary\n"),
            "TYPE 'F' SIZE 2"},
        BadHeader{"NoZ",
                  pcd_with("FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA binary\n"),
                  "no x, y and z"},
        BadHeader{"NegativeWidth", pcd_with(kHead + "WIDTH -4\nPOINTS 1\nDATA binary\n"),
                  "WIDTH value '-4'"},
        BadHeader{
            "HugeBinary",
            pcd_with(kHead + "WIDTH 1000000\nHEIGHT 1000000\nPOINTS 1000000000000\nDATA binary\n"),
            "truncated"},
        BadHeader{
            "HugeAscii",
            kHead + "WIDTH 1000000\nHEIGHT 1000000\nPOINTS 1000000000000\nDATA ascii\n1 2 3\n",
            "truncated"},
        BadHeader{
            "HugeCompressed",
            pcd_with(
                kHead +
                "WIDTH 1000000\nHEIGHT 1000000\nPOINTS 1000000000000\nDATA binary_compressed\n"),
            "binary_compressed"},
        BadHeader{
            "HugeOverflow",
            pcd_with(kHead +
                     "WIDTH 18446744073709551615\nHEIGHT 18446744073709551615\nDATA binary\n"),
            "overflows"},
        BadHeader{"CompressedSizeTooBig",
                  kHead + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n" +
                      std::string("\xff\xff\x00\x00\x0c\x00\x00\x00", 8) + "abc",
                  "truncated"},
        BadHeader{"CorruptLzf",
                  kHead + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n" +
                      std::string("\x03\x00\x00\x00\x0c\x00\x00\x00\xe0\x05\x01", 11),
                  "corrupt LZF"},
        BadHeader{"LzfRatioImpossible",
                  kHead + "WIDTH 100000000\nHEIGHT 1\nPOINTS 100000000\nDATA binary_compressed\n" +
                      std::string("\x03\x00\x00\x00\x00\x8c\x86\x47\xe0\x05\x01", 11),
                  "cannot expand"}),
    [](const ::testing::TestParamInfo<BadHeader>& p) { return std::string(p.param.name); });

TEST(CloudIo, BadPlyHeaders) {
  const fs::path path = scratch_dir() / "bad.ply";
  const std::pair<std::string, const char*> cases[] = {
      {"plx\nformat ascii 1.0\nend_header\n", "not a PLY file"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "no end_header"},
      {"ply\nformat binary_middle_endian 1.0\nend_header\n", "unsupported format"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 "
       "2\n",
       "no x, y and z"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", "property type"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n" +
           std::string(500, '\0'),
       "truncated"},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int "
       "vertex_indices\nend_header\n3 0 1 2\n",
       "no vertex element"},
      {"ply\nformat ascii 1.0\nobj_info num_cols 3\nobj_info num_rows 2\nelement vertex "
       "2\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n",
       "obj_info num_cols * num_rows"},
  };
  for (const auto& [bytes, message] : cases) {
    write_bytes(path, bytes);
    const std::string e = read_error(path.string());
    EXPECT_NE(e.find(message), std::string::npos) << "expected '" << message << "', got: " << e;
  }
}

TEST(CloudIo, AsciiLineWithTooFewValues) {
  const fs::path path = scratch_dir() / "short.pcd";
  write_bytes(path, kHead + "WIDTH 3\nPOINTS 3\nDATA ascii\n1.5 2.5 3.5\n4.5 5.5\n7.5 8.5 9.5\n");
  EXPECT_NE(read_error(path.string()).find("2 values on its line"), std::string::npos);
}

TEST(CloudIo, FlippedBytesNeverCrash) {
  const fs::path dir = scratch_dir();
  const PointTable t = make_cloud(10, 8, true);
  std::mt19937_64 rng(42);
  for (const Format f : {Format::kPcdAscii, Format::kPcdBinary, Format::kPcdCompressed,
                         Format::kPlyAscii, Format::kPlyBinary}) {
    const std::string path = write_as(dir, f, t);
    const std::string full = read_file(path);
    std::uniform_int_distribution<std::size_t> at(0, full.size() - 1);
    for (int trial = 0; trial < 100; ++trial) {
      std::string bytes = full;
      for (int k = 0; k < 3; ++k) bytes[at(rng)] = static_cast<char>(rng());
      write_bytes(path, bytes);
      try {
        const PointTable back = read_cloud(path);
        EXPECT_TRUE(back.label.empty() || back.label.size() == back.size());
      } catch (const std::runtime_error&) {
      }
    }
  }
}

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  const fs::path dir = scratch_dir();
  write_file_atomically((dir / "f.txt").string(), "hello");
  write_file_atomically((dir / "f.txt").string(), "again");
  EXPECT_EQ(read_file((dir / "f.txt").string()), "again");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, FailureLeavesTargetAndNoTemporary) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "target_is_a_dir" / "inside");
  EXPECT_THROW(write_file_atomically((dir / "target_is_a_dir").string(), "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(dir / "target_is_a_dir"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(write_file_atomically((dir / "missing" / "f.txt").string(), "x"),
               std::runtime_error);
}

}  // namespace
}  // namespace bathbench
